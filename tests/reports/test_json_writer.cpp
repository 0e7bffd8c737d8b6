// results.json: golden output, exact round trip (the baseline of the next run is read from
// it), and clear errors on malformed input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/json_writer.hpp"

namespace dpcheck::reports {
namespace {

std::string error_of(std::string_view text) {
  try {
    from_results_json(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ResultsJson, Golden) {
  EXPECT_GOLDEN("results.json", to_results_json(testing::fixture_record()));
}

TEST(ResultsJson, DeterministicAndPretty) {
  const auto r = testing::fixture_record();
  const std::string a = to_results_json(r);
  EXPECT_EQ(a, to_results_json(r));
  EXPECT_EQ(a.back(), '\n');
  EXPECT_EQ(a.rfind("{\n  \"schema\": \"dpcheck-run/1\",\n  \"case_name\"", 0), 0u)
      << a.substr(0, 80);
}

TEST(ResultsJson, RoundTripIsByteIdentical) {
  const std::string a = to_results_json(testing::fixture_record());
  EXPECT_EQ(to_results_json(from_results_json(a)), a);
}

TEST(ResultsJson, DoublesRoundTripExactly) {
  RunRecord r;
  const double values[] = {0.1 + 0.2,
                           1.0 / 3.0,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -0.0,
                           2.66666026668e-9,
                           std::nextafter(1.0, 2.0)};
  int i = 0;
  for (double v : values) r.metrics["m" + std::to_string(i++)] = v;
  const auto back = from_results_json(to_results_json(r));
  i = 0;
  for (double v : values) {
    const double got = back.metrics.at("m" + std::to_string(i++));
    EXPECT_EQ(std::memcmp(&got, &v, sizeof v), 0) << v << " came back as " << got;
  }
}

TEST(ResultsJson, NonFiniteValuesSurvive) {
  RunRecord r;
  r.metrics = {{"nan", std::numeric_limits<double>::quiet_NaN()},
               {"inf", std::numeric_limits<double>::infinity()},
               {"-inf", -std::numeric_limits<double>::infinity()}};
  const std::string text = to_results_json(r);
  EXPECT_NE(text.find("\"nan\": \"NaN\""), std::string::npos);
  const auto back = from_results_json(text);
  EXPECT_TRUE(std::isnan(back.metrics.at("nan")));
  EXPECT_EQ(back.metrics.at("inf"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.metrics.at("-inf"), -std::numeric_limits<double>::infinity());
}

TEST(ResultsJson, LargeSeedAndHostileStringsSurvive) {
  RunRecord r;
  r.provenance.seed = std::numeric_limits<std::uint64_t>::max();
  r.case_name = testing::kHostile;
  const auto back = from_results_json(to_results_json(r));
  EXPECT_EQ(back.provenance.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(back.case_name, testing::kHostile);
}

TEST(ResultsJson, InvalidUtf8IsReplacedNotFatal) {
  RunRecord r;
  r.case_name = "bad \xff byte";
  std::string text;
  ASSERT_NO_THROW(text = to_results_json(r));
  EXPECT_EQ(from_results_json(text).case_name, "bad \xEF\xBF\xBD byte");
}

TEST(ResultsJson, MalformedInputNamesTheProblem) {
  EXPECT_NE(error_of("{ not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[]").find("$: expected an object"), std::string::npos);
  EXPECT_NE(error_of(R"({"schema": "other/9"})").find("$.schema: expected \"dpcheck-run/1\""),
            std::string::npos);

  const auto good = nlohmann::ordered_json::parse(to_results_json(testing::fixture_record()));
  auto missing = good;
  missing["provenance"].erase("seed");
  EXPECT_NE(error_of(missing.dump()).find("$.provenance: missing key \"seed\""), std::string::npos)
      << error_of(missing.dump());
  auto wrong = good;
  wrong["metrics"]["tiny"] = "small";
  EXPECT_NE(error_of(wrong.dump()).find("$.metrics.tiny: expected a number"), std::string::npos)
      << error_of(wrong.dump());
  auto negative = good;
  negative["provenance"]["seed"] = -1;
  EXPECT_NE(error_of(negative.dump()).find("$.provenance.seed: expected an unsigned integer"),
            std::string::npos);
  auto verdict = good;
  verdict["requirements"][1]["verdict"] = "maybe";
  EXPECT_NE(error_of(verdict.dump()).find("$.requirements[1].verdict: expected one of"),
            std::string::npos)
      << error_of(verdict.dump());
  auto point = good;
  point["figures"][0]["series"][0]["points"][2] = {1.0};
  EXPECT_NE(error_of(point.dump()).find("$.figures[0].series[0].points[2]: expected a two-element"),
            std::string::npos)
      << error_of(point.dump());
  auto overflow = good;
  overflow["provenance"]["cases"] = 1LL << 40;
  EXPECT_NE(error_of(overflow.dump()).find("$.provenance.cases: expected an integer in int range"),
            std::string::npos);
}

TEST(ResultsJson, UnknownKeysAreIgnored) {
  auto j = nlohmann::ordered_json::parse(to_results_json(testing::fixture_record()));
  j["added_by_a_newer_writer"] = 1;
  EXPECT_EQ(from_results_json(j.dump()).metrics.at("third"), 1.0 / 3.0);
}

}  // namespace
}  // namespace dpcheck::reports
