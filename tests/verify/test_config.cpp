#include <gtest/gtest.h>

#include "reports/run_record.hpp"
#include "text/json_text.hpp"
#include "text/utf8.hpp"
#include "verify/baseline.hpp"
#include "verify/config.hpp"
#include "verify/config_diff.hpp"
#include "verify/sha256.hpp"

namespace dv = dpcheck::verify;

namespace {

std::string error_of(const std::string& text) {
  try {
    dv::parse_config(text, "cfg.json");
  } catch (const dv::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sha256, MatchesFips180Vectors) {
  EXPECT_EQ(dv::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(dv::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(dv::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(dv::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(JsonText, KeepsNumbersAsWrittenAndLines) {
  const auto v = dpcheck::text::parse_json_text(
      "{\n  \"a\": 0.1000000000000000000001,\n  \"b\": [1, -2e-3]\n}");
  ASSERT_EQ(v.members.size(), 2u);
  EXPECT_EQ(v.members[0].second.text, "0.1000000000000000000001");
  EXPECT_EQ(v.member_lines[0], 2);
  EXPECT_EQ(v.member_lines[1], 3);
  EXPECT_EQ(v.members[1].second.items[1].text, "-2e-3");
}

TEST(JsonText, RejectsMalformedDocuments) {
  for (const char* bad :
       {"", "{", "{\"a\":}", "{\"a\":1,}", "[01]", "{\"a\":1} x", "{\"a\":1,\"a\":2}", "\"\\x\"",
        "[1.]", "[.5]", "[nan]", "{\"a\":\"\\ud800\"}"})
    EXPECT_THROW(dpcheck::text::parse_json_text(bad), dpcheck::text::JsonSyntaxError) << bad;
}

TEST(Config, AByteOrderMarkReadsAsNothing) {
  const std::string text = "{\n  \"cases\": 12,\n  \"case_name\": \"x\"\n}\n";
  const auto plain = dv::parse_config(text, "a.json");
  const auto marked = dv::parse_config("\xEF\xBB\xBF" + text, "b.json");
  EXPECT_EQ(dv::canonical_json(plain), dv::canonical_json(marked));
  EXPECT_EQ(error_of("\xEF\xBB\xBF{\n  \"cases\": 0\n}"),
            "cfg.json:2: cases: '0' is out of range; accepted: an integer from 1 to 10000000");
}

TEST(Config, InvalidUtf8IsNamedWhereItIs) {
  EXPECT_EQ(error_of("{\n\"note\": 1,\n\"case_name\": \"a\xe2\x82\"\n}"),
            "cfg.json:3: case_name: invalid UTF-8 (byte 0xE2 at byte 2 of the string); "
            "accepted: text in UTF-8");
  EXPECT_EQ(dpcheck::text::first_invalid_utf8("δ ε \xF0\x9F\x98\x80"), std::string::npos);
  EXPECT_EQ(dpcheck::text::first_invalid_utf8("a\xC1\x81"), 1u);           // overlong
  EXPECT_EQ(dpcheck::text::first_invalid_utf8("ab\xF4\x90\x80\x80"), 2u);  // above U+10FFFF
  EXPECT_EQ(dpcheck::text::printable_text(std::string("a\0b\n\xff", 5)), "a\\x00b\\x0A\\xFF");
}

TEST(JsonText, DecodesEscapes) {
  const auto v = dpcheck::text::parse_json_text("\"\\u03b4 \\\"q\\\" \\ud83d\\ude80\"");
  EXPECT_EQ(v.text, "\xce\xb4 \"q\" \xf0\x9f\x9a\x80");
}

TEST(Config, DefaultHasTheMemoReferenceCaseFirst) {
  const auto c = dv::default_config();
  ASSERT_EQ(c.tol_cases.size(), 3u);
  EXPECT_EQ(c.tol_cases[0].name, "STS-1");
  EXPECT_FALSE(c.tol_cases[0].assumption);
  EXPECT_TRUE(c.tol_cases[1].assumption);
  EXPECT_TRUE(c.tol_cases[2].assumption);
  EXPECT_EQ(c.interval_s, "3.2");
  EXPECT_EQ(c.candidate, "cross_product");  // the change the evidence supports (issue 20)
  EXPECT_EQ(c.plans, (std::vector<std::string>{"SCALAR", "DOUBLE", "MIXED"}));
  EXPECT_EQ(c.plan, "");
  EXPECT_EQ(c.lambda_tolerance_steps, 5);
}

TEST(Config, PlansAreReadAndCheckedWithTheirAccepted) {
  const auto c = dv::parse_config(
      R"({"plans": ["DOUBLE", "SCALAR-WIDE"], "plan": "MIXED", "lambda_tolerance_steps": 3})",
      "cfg.json");
  EXPECT_EQ(c.plans, (std::vector<std::string>{"DOUBLE", "SCALAR-WIDE"}));
  EXPECT_EQ(c.plan, "MIXED");
  EXPECT_EQ(c.lambda_tolerance_steps, 3);
  EXPECT_EQ(error_of(R"({"plan": "QUAD"})"),
            "cfg.json:1: plan: 'QUAD' is not a plan; accepted: SCALAR, DOUBLE, MIXED, "
            "SCALAR-WIDE, DOUBLE-WIDE, or empty for the candidate's own");
  EXPECT_EQ(error_of(R"({"plans": ["SCALAR", "SCALAR"]})"),
            "cfg.json:1: plans[1]: duplicate plan 'SCALAR'");
  EXPECT_EQ(error_of(R"({"plans": []})"),
            "cfg.json:1: plans: accepted: 1 to 5 of SCALAR, DOUBLE, MIXED, SCALAR-WIDE, "
            "DOUBLE-WIDE");
  EXPECT_EQ(error_of(R"({"lambda_tolerance_steps": 0})"),
            "cfg.json:1: lambda_tolerance_steps: '0' is out of range; accepted: an integer from "
            "1 to 1000");
}

TEST(Config, ParsesEveryKey) {
  const auto c = dv::parse_config(R"({
    "case_name": "CR test", "change_request": "CR-42", "change_title": "A title",
    "change_description": "Replace the test.", "candidate": "cross_product",
    "interval_s": 3.2, "delta_rad": "-0.0015", "delta_max_rad": 0.003, "delta_points": 5,
    "tol12_cases": [{"name": "A", "tol12": 0.999997378244306, "note": "n"},
                    {"name": "B", "lambda_ideal_deg_s": 0.02, "assumption": true, "test": "cross_product"}],
    "cases": 200, "seed": 18446744073709551615, "simulation_pairs": 10, "baseline_rel_tolerance": 0
  })",
                                  "cfg.json");
  EXPECT_EQ(c.change_request, "CR-42");
  EXPECT_EQ(c.change_title, "A title");
  EXPECT_EQ(c.change_description, "Replace the test.");
  EXPECT_EQ(c.delta_rad, "-0.0015");
  EXPECT_EQ(c.tol_cases[0].tol12.value(), "0.999997378244306");
  EXPECT_EQ(c.tol_cases[1].test, "cross_product");
  EXPECT_EQ(c.seed, 18446744073709551615ULL);
  EXPECT_EQ(c.cases, 200);
}

TEST(Config, ErrorsNameFileLineKeyAndWhatIsAccepted) {
  EXPECT_EQ(error_of("{\n \"cases\": 10,\n \"colour\": 1}"),
            "cfg.json:3: colour: unknown key; accepted keys: case_name, change_request, "
            "change_title, change_description, candidate, interval_s, delta_rad, delta_max_rad, "
            "delta_points, tol12_cases, cases, seed, "
            "simulation_pairs, baseline_rel_tolerance, system, plans, plan, "
            "lambda_tolerance_steps");
  EXPECT_EQ(error_of("{\"cases\": \"many\"}"),
            "cfg.json:1: cases: expected an integer from 1 to 10000000, got string");
  EXPECT_EQ(error_of("{\"delta_rad\": 0.0100000000000000000000001}"),
            "cfg.json:1: delta_rad: '0.0100000000000000000000001' is out of range; accepted: "
            "|delta_rad| <= 0.01 rad");
  EXPECT_EQ(
      error_of("{\n\"tol12_cases\": [\n{\"name\": \"x\", \"tol12\": 1}]}"),
      "cfg.json:3: tol12_cases[0].tol12: '1' is out of range; accepted: strictly between -1 and 1");
  EXPECT_EQ(error_of("{\"tol12_cases\": [{\"name\": \"x\"}]}"),
            "cfg.json:1: tol12_cases[0]: give exactly one of lambda_ideal_deg_s and tol12");
  EXPECT_EQ(error_of("{\"interval_s\": \"fast\"}"),
            "cfg.json:1: interval_s: 'fast' is not a decimal number; accepted: seconds, > 0");
  EXPECT_NE(error_of("{\"cases\": 1,,}").find("cfg.json:1: (syntax)"), std::string::npos);
  EXPECT_NE(error_of("[]").find("expected an object"), std::string::npos);
  EXPECT_EQ(error_of("{\"delta_rad\": -0.01}"), "");
}

TEST(Config, CanonicalJsonIsStableAndHashable) {
  const auto a = dv::canonical_json(dv::default_config());
  const auto b = dv::canonical_json(dv::parse_config("{}", "x"));
  EXPECT_EQ(a, b);
  EXPECT_EQ(dv::sha256_hex(a).size(), 64u);
  EXPECT_NE(a, dv::canonical_json(dv::parse_config("{\"seed\": 1}", "x")));
}

TEST(Config, UnreadableFileIsAConfigError) {
  EXPECT_THROW(dv::load_config("/nonexistent/dpcheck.json"), dv::ConfigError);
}

TEST(ConfigDifference, NamesTheFirstFieldThatDiffersWithBothValues) {
  const auto base = dv::default_config();
  const auto with = [&](auto&& change) {
    dv::Config c = base;
    change(c);
    return dv::first_config_difference(dv::canonical_json(base), dv::canonical_json(c));
  };
  EXPECT_FALSE(with([](dv::Config&) {}));
  const auto seed = with([](dv::Config& c) { c.seed = 7; });
  ASSERT_TRUE(seed);
  EXPECT_EQ(seed->field, "seed");
  EXPECT_EQ(seed->a, "19791001");
  EXPECT_EQ(seed->b, "7");
  const auto nested = with([](dv::Config& c) {
    c.system.trials = 5000;
    c.tol_cases[1].tol12 = "0.7";
  });
  ASSERT_TRUE(nested);  // in canonical order: the TOL12 cases come before the system
  EXPECT_EQ(nested->field, "tol12_cases[1].tol12");
  EXPECT_EQ(nested->b, "\"0.7\"");
  const auto shorter = with([](dv::Config& c) { c.tol_cases.pop_back(); });
  ASSERT_TRUE(shorter);
  EXPECT_EQ(shorter->field, "tol12_cases");
  EXPECT_EQ(shorter->b, std::to_string(base.tol_cases.size() - 1) + " entries");
  // A text that is not a configuration differs as a whole, cut short and printable.
  const auto garbage =
      dv::first_config_difference(dv::canonical_json(base), std::string(200, '[') + "\n");
  ASSERT_TRUE(garbage);
  EXPECT_EQ(garbage->field, "configuration");
  EXPECT_LE(garbage->b.size(), 60u);
}

TEST(Baseline, MayDifferOnlyInItsLabelsAndItsTolerance) {
  dpcheck::reports::RunRecord base;
  const auto cfg = dv::default_config();
  base.provenance.config_canonical = dv::canonical_json(cfg);
  dv::Config relabelled = cfg;
  relabelled.case_name = "STS-2";
  relabelled.change_request = "CR-7";
  relabelled.baseline_rel_tolerance = "1e-6";
  EXPECT_NO_THROW(dv::check_baseline_configuration(base, "b.json", relabelled));
  dv::Config other = relabelled;
  other.candidate = "approx_dp";
  try {
    dv::check_baseline_configuration(base, "b.json", other);
    ADD_FAILURE() << "a baseline of another candidate was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "b.json: recorded with candidate \"cross_product\", this run has candidate "
                  "\"approx_dp\"; accepted:",
                  0),
              0u)
        << e.what();
  }
}
