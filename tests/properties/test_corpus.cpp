// The regression corpus (tests/properties/corpus.txt), one test per line: a case whose
// property holds for its variant must still hold (a regression guard); an anomaly or a
// finding must still fail (the evidence still reproduces). Plus the parser itself.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "properties/corpus.hpp"
#include "properties/replay.hpp"
#include "properties/driver.hpp"

namespace dp = dpcheck::properties;

namespace dpcheck::properties {
// gtest prints parameters through PrintTo found by argument-dependent lookup.
void PrintTo(const CorpusLine& c, std::ostream* os) {
  *os << "line " << c.line_number << ": " << c.property_id << " " << c.variant << " "
      << name(c.scalar);
}
}  // namespace dpcheck::properties

namespace {

std::string corpus_text() {
  std::ifstream in(DPCHECK_CORPUS_FILE);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<dp::CorpusLine> corpus() {
  std::vector<std::string> errors;
  return dp::parse_corpus(corpus_text(), &errors);
}

class Corpus : public testing::TestWithParam<dp::CorpusLine> {};

TEST_P(Corpus, Replays) {
  const dp::CorpusLine& c = GetParam();
  SCOPED_TRACE("corpus.txt line " + std::to_string(c.line_number) + ": " + c.comment);
  std::string error;
  const auto verdict = dp::replay(c, dpcheck::variants::registry(), &error);
  ASSERT_TRUE(verdict.has_value()) << error;
  const dp::PropertyDef* def = dp::find_property(c.property_id);
  const auto expectation = def->expectation(*dpcheck::variants::registry().find(c.variant));
  ASSERT_NE(verdict->kind, dp::Verdict::Kind::discard) << verdict->message;
  if (expectation == dp::Expectation::holds)
    EXPECT_EQ(verdict->kind, dp::Verdict::Kind::holds) << verdict->message;
  else
    EXPECT_EQ(verdict->kind, dp::Verdict::Kind::fails)
        << "the recorded " << dp::name(expectation) << " no longer reproduces";
  std::cout << c.property_id << " " << c.variant << " " << dp::name(c.scalar) << ": "
            << (verdict->kind == dp::Verdict::Kind::holds ? "holds" : verdict->message) << "\n";
}

std::string line_name(const testing::TestParamInfo<dp::CorpusLine>& info) {
  std::string s = "line" + std::to_string(info.param.line_number) + "_" + info.param.property_id +
                  "_" + info.param.variant + "_" + std::string(dp::name(info.param.scalar));
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Lines, Corpus, testing::ValuesIn(corpus()), line_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Corpus);

TEST(CorpusFile, EveryLineParses) {
  std::vector<std::string> errors;
  const auto lines = dp::parse_corpus(corpus_text(), &errors);
  for (const auto& e : errors) ADD_FAILURE() << e;
  EXPECT_FALSE(lines.empty()) << "corpus.txt is empty or missing: " << DPCHECK_CORPUS_FILE;
}

TEST(CorpusParser, ReadsTheDriversCorpusLinePlusAComment) {
  dp::PassCase c;
  c.delta = 0.002;
  c.tol12 = 0.999997378244306;
  c.u = {1, 0, 0};
  c.v = {0.9999, 0.001, -0x1p-60};
  const std::string line = "P-COS-LE-1 approx_dp double " + dp::to_fields(c) + ";  # the anomaly";
  std::string error;
  const auto parsed = dp::parse_corpus_line(line, &error);
  ASSERT_TRUE(parsed.has_value()) << error;
  EXPECT_EQ(parsed->property_id, "P-COS-LE-1");
  EXPECT_EQ(parsed->variant, "approx_dp");
  EXPECT_EQ(parsed->scalar, dp::Scalar::f64);
  EXPECT_EQ(parsed->comment, "the anomaly");
  EXPECT_EQ(parsed->input.delta, c.delta);
  EXPECT_EQ(parsed->input.tol12, c.tol12);
  EXPECT_EQ(parsed->input.u, c.u);
  EXPECT_EQ(parsed->input.v, c.v);
}

TEST(CorpusParser, SkipsBlankAndCommentLines) {
  std::string error = "x";
  EXPECT_FALSE(dp::parse_corpus_line("   ", &error).has_value());
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(dp::parse_corpus_line("# only a comment", &error).has_value());
  EXPECT_TRUE(error.empty());
}

TEST(CorpusParser, RejectsMalformedLinesWithAReason) {
  std::string error;
  EXPECT_FALSE(dp::parse_corpus_line("P-COS-LE-1 approx_dp", &error).has_value());
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(
      dp::parse_corpus_line("P-COS-LE-1 approx_dp quad delta=0 tol12=1 u=1,0,0 v=1,0,0;", &error));
  EXPECT_NE(error.find("unknown scalar"), std::string::npos) << error;
  EXPECT_FALSE(
      dp::parse_corpus_line("P-COS-LE-1 approx_dp double delta=0 tol12=1 u=1,0 v=1,0,0;", &error));
  EXPECT_NE(error.find("malformed fields"), std::string::npos) << error;
  std::vector<std::string> errors;
  dp::parse_corpus("\nP-X a b\n", &errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("line 2: ", 0), 0u) << errors[0];
}

TEST(CorpusReplay, NamesWhatIsUnknown) {
  const auto& reg = dpcheck::variants::registry();
  const std::string fields =
      " delta=0x1.0624dd2f1a9fcp-9 tol12=0x1p+0 u=0x1p+0,0x0p+0,0x0p+0 v=0x1p+0,0x0p+0,0x0p+0;";
  std::string error;
  EXPECT_FALSE(dp::replay_line("P-NOPE approx_dp double" + fields, reg, &error));
  EXPECT_NE(error.find("unknown property"), std::string::npos) << error;
  EXPECT_FALSE(dp::replay_line("P-COS-LE-1 nope double" + fields, reg, &error));
  EXPECT_NE(error.find("unknown variant"), std::string::npos) << error;
  EXPECT_FALSE(dp::replay_line("P-IDENTITY-DOT approx_dp float" + fields, reg, &error));
  EXPECT_NE(error.find("does not run in float"), std::string::npos) << error;
  EXPECT_FALSE(dp::replay_line("P-COS-LE-1 cross_product double" + fields, reg, &error));
  EXPECT_NE(error.find("does not apply"), std::string::npos) << error;
  // Parallel unit end points at δ = 0.002: cos = 1 + δ² > 1, the anomaly.
  const auto v = dp::replay_line("P-COS-LE-1 approx_dp double" + fields, reg, &error);
  ASSERT_TRUE(v.has_value()) << error;
  EXPECT_EQ(v->kind, dp::Verdict::Kind::fails);
}

}  // namespace

namespace {

// Issue 18: a line cut short used to replay as another case (16 of the 183 prefixes of an
// IEEE hex-float line were accepted: cut inside the last number's digits or exponent, or
// before its exponent). A record now ends in ';', its only one, so no proper prefix of a
// record is a record; checked here over every prefix of lines of each kind of number.
TEST(CorpusParser, NoProperPrefixOfARecordIsAccepted) {
  const std::vector<std::string> lines = {
      "P-COS-LE-1 approx_dp double delta=0x1.0624dd2f1a9fcp-9 tol12=0x1.ffffa8074a426p-1 "
      "u=0x1.fff813397d757p-1,0x1.68547a45e3915p-7,0x0p+0 "
      "v=0x1.fffba0a3b5e46p-1,0x1.0ba70c48934e5p-7,-0x1.816a2bc7c29fcp-13;",
      "P-COS-LE-1 approx_dp hfp64 delta=X'3E83126E978D4FE0' tol12=X'40FFFFD403A52130' "
      "u=X'4110000000000000',X'0000000000000000',X'0000000000000000' "
      "v=X'4110000000000000',X'0000000000000000',X'0000000000000000';",
      "P-GEO-STRETCH approx_dp double delta=0x1p-9 tol12=0x1.ffffap-1 "
      "u=0x0p+0,-0x1p+0,0x0p+0 v=0x0p+0,-0x1p+0,0x0p+0 "
      "gimbals=0x1.921fb54442d18p+0,0x0p+0,-0x1.8p-10,0x1.0c152382d7366p+1;",
      "P-COS-LE-1 exact_dp double delta=0.002 tol12=0.99999737824430 u=1,0,0 "
      "v=0.99999,0.0044721,1.5e-10;"};
  for (const std::string& line : lines) {
    std::string error;
    ASSERT_TRUE(dp::parse_corpus_line(line, &error)) << line << ": " << error;
    int accepted = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const std::string prefix = line.substr(0, k);
      if (dp::parse_corpus_line(prefix, &error)) {
        ++accepted;
        ADD_FAILURE() << "accepted the prefix [" << prefix << "]";
      } else if (k > 0) {
        EXPECT_FALSE(error.empty()) << "no reason given for [" << prefix << "]";
      }
    }
    EXPECT_EQ(accepted, 0) << "of " << line.size() << " prefixes of " << line;
  }
}

TEST(CorpusParser, HexFloatsMustBeCompleteTokens) {
  const std::string head = "P-COS-LE-1 approx_dp double delta=0x1p-9 tol12=0x1.ffffap-1 u=1,0,0 ";
  std::string error;
  EXPECT_TRUE(dp::parse_corpus_line(head + "v=1,0,0x1.8p+0;", &error)) << error;
  for (const char* bad : {"0x1.8", "0x1.8p", "0x1.8p-", "0x.8p0", "0x", "1.", ".5", "1e", " 1",
                          "inf", "nan", "0x1.8p+0x"}) {
    EXPECT_FALSE(dp::parse_corpus_line(head + "v=1,0," + bad + ";", &error)) << bad;
    EXPECT_NE(error.find("malformed fields"), std::string::npos) << bad << ": " << error;
  }
}

TEST(CorpusParser, MessagesListEveryScalarAndQuoteOnlyAnExcerpt) {
  std::string error;
  EXPECT_FALSE(
      dp::parse_corpus_line("P-COS-LE-1 approx_dp quad delta=0 tol12=0 u=1,0,0 v=1,0,0;", &error));
  for (dp::Scalar s : dp::kAllScalars)
    EXPECT_NE(error.find(std::string(dp::name(s))), std::string::npos) << error;
  const std::string long_fields = "delta=" + std::string(3000, '1') + ";";
  EXPECT_FALSE(dp::parse_corpus_line("P-COS-LE-1 approx_dp double " + long_fields, &error));
  EXPECT_LT(error.size(), 400u) << error;
  EXPECT_FALSE(dp::parse_corpus_line(std::string(5000, 'P'), &error));
  EXPECT_NE(error.find("at most 4096 bytes"), std::string::npos) << error;
  EXPECT_LT(error.size(), 300u);
}

}  // namespace
