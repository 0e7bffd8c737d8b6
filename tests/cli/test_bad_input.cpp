// Every class of bad input: status 2, exactly one stderr line naming the flag, nothing on
// stdout.
#include "cli/version.hpp"
#include "cli_run.hpp"

namespace {

using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;

struct BadCase {
  std::vector<std::string> args;
  std::string mentions;  ///< what the one stderr line must contain
};

// Names each case by its arguments in test listings.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << "dpcheck";
  for (const std::string& a : c.args) *os << ' ' << a;
}

std::vector<std::string> oracle_args(std::vector<std::string> extra) {
  std::vector<std::string> a = {"oracle"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<std::string> eval_args(std::vector<std::string> extra) {
  std::vector<std::string> a = {"eval", "--delta", "0.002", "--tol12", "0.9"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsTwoWithOneLineAndNoOutput) {
  EXPECT_TRUE(usage_error(run(GetParam().args), GetParam().mentions));
}

// δ: not a decimal, or |δ| >= 0.5 in any spelling, including ones a double would round
// below 0.5.
INSTANTIATE_TEST_SUITE_P(
    Delta, BadInput,
    ::testing::Values(
        BadCase{oracle_args({"--delta", "nan", "--tol12", "0.9"}), "--delta 'nan'"},
        BadCase{oracle_args({"--delta", "NaN", "--tol12", "0.9"}), "--delta 'NaN'"},
        BadCase{oracle_args({"--delta", "inf", "--tol12", "0.9"}), "--delta 'inf'"},
        BadCase{oracle_args({"--delta", "-infinity", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", "0.5", "--tol12", "0.9"}), "--delta '0.5'"},
        BadCase{oracle_args({"--delta", "-0.5", "--tol12", "0.9"}), "--delta '-0.5'"},
        BadCase{oracle_args({"--delta", "5e-1", "--tol12", "0.9"}), "--delta '5e-1'"},
        BadCase{oracle_args({"--delta", "0.50000000000000000000000000001", "--tol12", "0.9"}),
                "|delta| is not < 0.5"},
        BadCase{oracle_args({"--delta", "7", "--tol12", "0.9"}), "--delta '7'"},
        BadCase{oracle_args({"--delta", "0x1p-9", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", "0.002abc", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", " 0.002", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", "", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", "1e-400", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta", "0.002\nx", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--tol12", "0.9"}), "--delta: not given"},
        BadCase{eval_args({"--delta", "0.5", "--u", "1,0,0", "--v", "1,0,0"}), "--delta"}));

INSTANTIATE_TEST_SUITE_P(
    Tolerance, BadInput,
    ::testing::Values(
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "1"}), "--tol12 '1'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "1.0e0"}), "--tol12 '1.0e0'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "-1"}), "--tol12 '-1'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "1.00000000000000000000000000001"}),
                "--tol12"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "nan"}), "--tol12 'nan'"},
        BadCase{oracle_args({"--delta", "0.002", "--lambda-ideal", "0"}), "--lambda-ideal '0'"},
        BadCase{oracle_args({"--delta", "0.002", "--lambda-ideal", "-0.041"}), "--lambda-ideal"},
        // 56.25 deg/s * 3.2 s = 180 deg exactly: cos = -1 is outside (-1, 1).
        BadCase{oracle_args({"--delta", "0.002", "--lambda-ideal", "56.25"}),
                "--lambda-ideal '56.25'"},
        BadCase{oracle_args({"--delta", "0.002", "--lambda-ideal", "1", "--interval", "180"}),
                "--lambda-ideal '1'"},
        BadCase{oracle_args({"--delta", "0.002", "--lambda-ideal", "inf"}), "--lambda-ideal"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--lambda-ideal", "0.041"}),
                "both given"},
        BadCase{oracle_args({"--delta", "0.002"}), "neither given"},
        BadCase{eval_args({"--lambda-ideal", "0.041", "--u", "1,0,0", "--v", "1,0,0"}),
                "both given"}));

INSTANTIATE_TEST_SUITE_P(
    IntervalAndDigits, BadInput,
    ::testing::Values(
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--interval", "0"}),
                "--interval '0'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--interval", "-3.2"}),
                "--interval '-3.2'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--interval", "3.2s"}),
                "--interval"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--digits", "9"}),
                "--digits '9'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--digits", "201"}),
                "--digits '201'"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--digits", "-30"}), "--digits"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--digits", "30.5"}),
                "--digits"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--digits", "99999999999"}),
                "--digits"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1,0,0", "--interval", "0"}), "--interval"}));

INSTANTIATE_TEST_SUITE_P(
    Vectors, BadInput,
    ::testing::Values(
        BadCase{eval_args({"--u", "0,0,0", "--v", "1,0,0"}), "--u '0,0,0'"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "0,-0,0e5"}), "zero vector"},
        BadCase{eval_args({"--u", "1,0", "--v", "1,0,0"}), "--u '1,0'"},
        BadCase{eval_args({"--u", "1,0,0,0", "--v", "1,0,0"}), "--u"},
        BadCase{eval_args({"--u", "1,nan,0", "--v", "1,0,0"}), "--u component 2"},
        BadCase{eval_args({"--u", "1,,0", "--v", "1,0,0"}), "--u component 2"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1e16,0,0"}), "--v"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1e-16,0,0"}), "--v"},
        BadCase{eval_args({"--v", "1,0,0"}), "--u: not given"},
        BadCase{eval_args({"--u", "1,0,0"}), "--v: not given"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1,0,0", "--scalar", "half"}), "--scalar 'half'"},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1,0,0", "--scalar", "hfp32", "--add-policy",
                           "round"}),
                "--add-policy 'round'"},
        BadCase{{"replay",
                 "P-COS-LE-1 approx_dp hfp32 delta=X'3E83126F' tol12=X'40FFFFD4' "
                 "u=X'41100000',0x0p+0,0x0p+0 v=X'4110000G',0x0p+0,0x0p+0;"},
                "line"},
        BadCase{{"replay",
                 "P-COS-LE-1 approx_dp hfp32 delta=X'3E83126F' tol12=X'40FFFFD4' "
                 "u=X'41010000',0x0p+0,0x0p+0 v=X'41100000',0x0p+0,0x0p+0;"},
                "line"},
        // Flight-geometry cases (issue 10): gimbal angles may wrap, but must be finite.
        BadCase{{"replay",
                 "P-GEO-STRETCH approx_dp double delta=0x1p-9 tol12=0x1.ffffap-1 "
                 "u=0x0p+0,-0x1p+0,0x0p+0 v=0x0p+0,-0x1p+0,0x0p+0 "
                 "gimbals=nan,0x0p+0,0x0p+0,0x0p+0;"},
                "gimbals="},
        BadCase{{"replay",
                 "P-GEO-STRETCH approx_dp double delta=0x1p-9 tol12=0x1.ffffap-1 "
                 "u=0x0p+0,-0x1p+0,0x0p+0 v=0x0p+0,-0x1p+0,0x0p+0 "
                 "gimbals=0x0p+0,inf,0x0p+0,0x0p+0;"},
                "gimbals="},
        BadCase{{"replay",
                 "P-GEO-STRETCH approx_dp double delta=0x1p-9 tol12=0x1.ffffap-1 "
                 "u=0x0p+0,-0x1p+0,0x0p+0 v=0x0p+0,-0x1p+0,0x0p+0 gimbals=0x0p+0;"},
                "gimbals="},
        BadCase{eval_args({"--u", "1,0,0", "--v", "1,0,0", "--input", "-"}), "--input"}));

// CLI11's own parse errors, turned into the same one-line form.
INSTANTIATE_TEST_SUITE_P(
    Parser, BadInput,
    ::testing::Values(
        BadCase{{}, "no subcommand"}, BadCase{{"--bogus"}, "--bogus"},
        BadCase{{"frobnicate"}, "frobnicate"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "--bogus"}), "--bogus"},
        BadCase{oracle_args({"--delta", "0.002", "--tol12", "0.9", "stray"}), "stray"},
        BadCase{oracle_args({"--delta", "0.002", "--delta", "0.001", "--tol12", "0.9"}), "--delta"},
        BadCase{oracle_args({"--delta"}), "--delta"},
        BadCase{{"variants", "--json=maybe"}, "--json"}));

TEST(HelpAndVersion, GoToStdoutWithStatusZero) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"oracle", "--help"}, {"eval", "--help"}, {"variants", "--help"}}) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 0) << args[0];
    EXPECT_TRUE(r.err.empty());
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  EXPECT_NE(run({"oracle", "--help"}).out.find("--lambda-ideal"), std::string::npos);
  EXPECT_NE(run({"eval", "--help"}).out.find("--scalar"), std::string::npos);
  const auto v = run({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, std::string("dpcheck ") + DPCHECK_VERSION + "\n");
}

}  // namespace
