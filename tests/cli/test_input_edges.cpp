// The input edges found by trying dpcheck as a new user would: a configuration with invalid
// UTF-8, one that starts with a byte-order mark, control characters from a configuration
// in the error line, and `dpcheck eval` given end points that are not unit vectors.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;

class ConfigEdges : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dpcheck-edges-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // verify with a config holding `bytes`; must fail before any work, writing nothing.
  dpcheck::cli::testing::Run verify_with(const std::string& name, const std::string& bytes) {
    const fs::path cfg = dir_ / name;
    std::ofstream(cfg, std::ios::binary) << bytes;
    auto r = run({"verify", "-q", "--config", cfg.string(), "--out", (dir_ / "out").string()});
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "a rejected config wrote a report";
    return r;
  }
  fs::path dir_;
};

TEST_F(ConfigEdges, InvalidUtf8InAStringNamesTheFileLineAndKey) {
  const auto r =
      verify_with("bad.json", "{\n  \"cases\": 10,\n  \"case_name\": \"STS\xff\xfe-1\"\n}\n");
  EXPECT_TRUE(usage_error(r, "bad.json:3: case_name: invalid UTF-8 (byte 0xFF")) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

TEST_F(ConfigEdges, InvalidUtf8InANestedStringAndInAKey) {
  auto r = verify_with("nested.json",
                       "{\n  \"tol12_cases\": [\n    {\"name\": \"ok\", \"tol12\": \"0.9\"},\n"
                       "    {\"name\": \"\xc0\xaf\", \"tol12\": \"0.8\"}\n  ]\n}\n");
  EXPECT_TRUE(usage_error(r, "nested.json:4: tol12_cases[1].name: invalid UTF-8 (byte 0xC0"))
      << r.err;
  r = verify_with("key.json", "{\n  \"ca\xed\xa0\x80se\": 1\n}\n");  // a surrogate
  EXPECT_TRUE(usage_error(r, "key.json:2: ca\\xED\\xA0\\x80se: invalid UTF-8")) << r.err;
}

TEST_F(ConfigEdges, AByteOrderMarkIsAccepted) {
  // The error is the one after the mark, on its line: the mark itself was read as nothing.
  const auto r = verify_with("bom.json", "\xEF\xBB\xBF{\n  \"cases\": 0\n}\n");
  EXPECT_TRUE(usage_error(r, "bom.json:2: cases: '0' is out of range")) << r.err;
  // A mark anywhere else is still not JSON.
  const auto late = verify_with("late.json", "{\n  \xEF\xBB\xBF\"cases\": 10\n}\n");
  EXPECT_TRUE(usage_error(late, "late.json:2: (syntax)")) << late.err;
}

TEST_F(ConfigEdges, ControlCharactersAreEscapedInTheErrorLine) {
  for (const auto& [file, text, shown] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"nul.json", "{\n  \"interval_s\": \"1\\u0000\"\n}\n", "'1\\x00' is not a decimal"},
           {"esc.json", "{\n  \"candidate\": \"x\\u001b[31my\"\n}\n",
            "'x\\x1B[31my' is not a variant name"},
           {"nl.json", "{\n  \"colour\\nred\": 1\n}\n", "colour\\x0Ared: unknown key"}}) {
    const auto r = verify_with(file, text);
    EXPECT_TRUE(usage_error(r, file + ":2: ")) << r.err;
    EXPECT_NE(r.err.find(shown), std::string::npos) << r.err;
    for (char c : r.err.substr(0, r.err.size() - 1))
      EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          << file << ": raw control byte";
  }
}

TEST_F(ConfigEdges, InvalidUtf8OutsideAStringIsEscapedToo) {
  const auto r = verify_with("raw.json", "{\n  \"cases\": \xff\n}\n");
  EXPECT_TRUE(usage_error(r, "raw.json:2: (syntax): ")) << r.err;
  EXPECT_NE(r.err.find("\\xFF"), std::string::npos) << r.err;
}

std::vector<std::string> eval(std::string u, std::string v) {
  return {"eval", "--delta", "0.002", "--lambda-ideal", "0.041", "--u", u, "--v", v};
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(EvalUnitVectors, ANonUnitEndPointIsWarnedAboutOnceOnStderr) {
  const auto r = run(eval("1,0,0", "2,0,0"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("warning: pair 1: | |v| - 1 | = 1 exceeds 5.24e-08 = 0.02 (1 - TOL12)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("the variants use u and v as given; the oracle normalizes them"),
            std::string::npos)
      << r.out;
}

TEST(EvalUnitVectors, UnitVectorsWithinTheToleranceAreNotWarnedAbout) {
  // 0.6, 0.8 is exactly unit; 8 significant digits of (1, 1, 0)/√2 lie within 5.24e-8.
  EXPECT_EQ(run(eval("0.6,0.8,0", "1,0,0")).err, "");
  EXPECT_EQ(run(eval("0.70710678,0.70710678,0", "1,0,0")).err, "");
  // 6 digits do not: 3.4e-7 would move approx_dp's limit by about 6 % of λ.
  EXPECT_EQ(lines(run(eval("0.707107,0.707107,0", "1,0,0")).err), 1u);
}

TEST(EvalUnitVectors, OneLinePerPairWhateverIsWrongWithIt) {
  const std::string csv =
      "0.002,1,0,0,1,0,0\n"  // fine
      "0.002,2,0,0,0,3,0\n"  // both end points: one line
      "0.002,1,0,0,0,0,0.5\n";
  const auto r = run({"eval", "--lambda-ideal", "0.041", "--input", "-"}, csv);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 2u) << r.err;
  EXPECT_NE(r.err.find("pair 2 (line 2): | |u| - 1 | = 1, | |v| - 1 | = 2"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("pair 3 (line 3): | |v| - 1 | = 0.5"), std::string::npos) << r.err;
}

}  // namespace
