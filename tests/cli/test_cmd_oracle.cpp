#include <cmath>

#include "cli_run.hpp"
#include "oracle/oracle.hpp"

namespace {

using dpcheck::cli::testing::certified_shape;
using dpcheck::cli::testing::run;
using dpcheck::cli::testing::significant_digits;
using nlohmann::json;
namespace oracle = dpcheck::oracle;

const std::vector<std::string> kSts1 = {"oracle", "--delta", "0.002", "--lambda-ideal", "0.041"};

oracle::MemoAnswer sts1_oracle_memo(int digits = 30) {
  return oracle::memo(oracle::MemoQuery{*oracle::Exact::parse_decimal("0.002"),
                                        {std::nullopt, oracle::Exact::parse_decimal("0.041")},
                                        *oracle::Exact::parse_decimal("3.2"),
                                        digits});
}

json sts1_json(std::vector<std::string> extra = {}) {
  std::vector<std::string> args = kSts1;
  args.push_back("--json");
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);
}

TEST(OracleCommand, JsonHasEveryMemoKeyInTheCertifiedShape) {
  const json j = sts1_json();
  for (const char* key :
       {"delta_rad", "tol12", "interval_s", "eps_direction_max_rad", "eps_los_max_rad",
        "lambda_ideal_deg_s", "lambda_approx_deg_s", "degradation"}) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(j.contains(key));
    EXPECT_TRUE(certified_shape(j[key]));
    EXPECT_EQ(j[key]["certified_digits"], 30);  // default --digits
  }
}

TEST(OracleCommand, JsonValuesAreTheOracleLibrarysToTheLastBit) {
  const json j = sts1_json();
  const oracle::MemoAnswer a = sts1_oracle_memo();
  const std::vector<std::pair<const char*, const oracle::Certified*>> results{
      {"tol12", &a.tol12},
      {"eps_direction_max_rad", &a.eps_direction_max_rad},
      {"eps_los_max_rad", &a.eps_los_max_rad},
      {"lambda_ideal_deg_s", &a.lambda_ideal_deg_s},
      {"lambda_approx_deg_s", &a.lambda_approx_deg_s},
      {"degradation", &a.degradation}};
  for (const auto& [key, c] : results) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(c->certified) << c->note;
    // Exact equality: the JSON number must parse back to the very double the oracle gave.
    EXPECT_EQ(j[key]["value"].get<double>(), c->value);
    EXPECT_EQ(j[key]["decimal"], c->decimal);
    EXPECT_EQ(j[key]["certified_digits"], c->certified_digits);
    EXPECT_GE(significant_digits(j[key]["decimal"]), 30);
  }
}

TEST(OracleCommand, ReproducesTheFactsTable) {
  const json j = sts1_json();
  // FACTS.md literals; each tolerance is half a unit in the last digit FACTS prints, and
  // the oracle's 30 certified digits make its own error negligible beside that.
  EXPECT_NEAR(j["degradation"]["value"].get<double>(), 0.58924, 0.5e-5);  // "58.924%"
  EXPECT_NEAR(j["lambda_approx_deg_s"]["value"].get<double>(), 0.0651589, 0.5e-7);
  EXPECT_NEAR(j["eps_los_max_rad"]["value"].get<double>(), 2.82842241071e-3, 0.5e-14);
  EXPECT_NEAR(j["eps_direction_max_rad"]["value"].get<double>(), 2.66666026668e-9, 0.5e-20);
  EXPECT_NEAR(j["tol12"]["value"].get<double>(), 0.999997378244306, 0.5e-15);
}

TEST(OracleCommand, InputsAreReportedExactlyAsGiven) {
  const json j = sts1_json({"--interval", "3.20", "--digits", "45"});
  EXPECT_EQ(j["delta_rad"]["decimal"], "0.002");
  EXPECT_EQ(j["delta_rad"]["value"].get<double>(), 0.002);
  EXPECT_EQ(j["delta_rad"]["certified_digits"], 45);
  EXPECT_EQ(j["interval_s"]["decimal"], "3.20");
  EXPECT_EQ(j["interval_s"]["value"].get<double>(), 3.2);
  EXPECT_EQ(j["degradation"]["certified_digits"], 45);
  EXPECT_GE(significant_digits(j["degradation"]["decimal"]), 45);
}

TEST(OracleCommand, JsonListsTheCrossChecks) {
  const json j = sts1_json();
  const oracle::MemoAnswer a = sts1_oracle_memo();
  ASSERT_TRUE(j["cross_checks"].is_array());
  ASSERT_EQ(j["cross_checks"].size(), a.cross_checks.size());
  for (std::size_t i = 0; i < a.cross_checks.size(); ++i) {
    EXPECT_EQ(j["cross_checks"][i]["quantity"], a.cross_checks[i].quantity);
    EXPECT_EQ(j["cross_checks"][i]["agree"], a.cross_checks[i].agree);
    EXPECT_TRUE(certified_shape(j["cross_checks"][i]["memo_form"]));
  }
}

TEST(OracleCommand, TableShowsEachEquationWithItsValue) {
  const auto r = run(kSts1);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
  const oracle::MemoAnswer a = sts1_oracle_memo();
  for (const char* label : {"TOL12", "eq. (1)", "eq. (3)", "eq. (4)", "eq. (5)", "degradation"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label;
  for (const oracle::Certified* c : {&a.tol12, &a.eps_direction_max_rad, &a.eps_los_max_rad,
                                     &a.lambda_ideal_deg_s, &a.lambda_approx_deg_s, &a.degradation})
    EXPECT_NE(r.out.find(c->decimal), std::string::npos) << c->decimal;
  for (const oracle::CrossCheck& x : a.cross_checks)
    EXPECT_NE(r.out.find(x.quantity), std::string::npos) << x.quantity;
  EXPECT_NE(r.out.find("30/30"), std::string::npos);
}

TEST(OracleCommand, TolTwelveGivenDirectlyReachesTheOracleExactly) {
  const auto r = run({"oracle", "--delta", "0.002", "--tol12", "0.999997378244306", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const oracle::MemoAnswer a = oracle::memo(
      oracle::MemoQuery{*oracle::Exact::parse_decimal("0.002"),
                        {oracle::Exact::parse_decimal("0.999997378244306"), std::nullopt},
                        *oracle::Exact::parse_decimal("3.2"),
                        30});
  EXPECT_EQ(j["tol12"]["decimal"], a.tol12.decimal);
  EXPECT_EQ(j["lambda_ideal_deg_s"]["decimal"], a.lambda_ideal_deg_s.decimal);
  // FACTS.md: this TOL12 is cos(0.041 deg/s * 3.2 s) to its 15 printed digits, so
  // lambda_ideal comes back as 0.041 to about 1e-15 / sin(0.1312 deg) / (3.2 s) relative
  // error, i.e. within 0.041 * 1e-10 with a wide margin.
  EXPECT_NEAR(j["lambda_ideal_deg_s"]["value"].get<double>(), 0.041, 0.041e-10);
}

TEST(OracleCommand, OutputIsDeterministic) {
  EXPECT_EQ(run(kSts1).out, run(kSts1).out);
  const auto json_args = [] {
    auto a = kSts1;
    a.push_back("--json");
    return a;
  }();
  EXPECT_EQ(run(json_args).out, run(json_args).out);
}

TEST(OracleCommand, AcceptsValuesJustInsideTheLimits) {
  // Exactly representable only as decimals: a lossy comparison would round them onto the limit.
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"oracle", "--delta", "0.49999999999999999999999999999", "--tol12", "0.9"},
           {"oracle", "--delta", "-0.49999999999999999999999999999", "--tol12", "0.9"},
           {"oracle", "--delta", "0.002", "--tol12", "0.99999999999999999999999999999"},
           {"oracle", "--delta", "0.002", "--lambda-ideal", "56.2499999", "--interval", "3.2"},
           {"oracle", "--delta", "0", "--tol12", "0", "--digits", "10"},
           {"oracle", "--delta", "0.002", "--tol12", "0.9", "--digits", "200"}}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 0) << args[2] << " " << args[4] << ": " << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

}  // namespace
