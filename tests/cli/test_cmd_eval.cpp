#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <streambuf>

#include "cli_run.hpp"
#include "oracle/oracle.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"

namespace {

using dpcheck::cli::testing::certified_shape;
using dpcheck::cli::testing::json_lines;
using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;
using nlohmann::json;
namespace oracle = dpcheck::oracle;
namespace dv = dpcheck::variants;

oracle::Exact exact(const std::string& s) { return *oracle::Exact::parse_decimal(s); }

oracle::MemoAnswer sts1_memo(int digits = 30) {
  return oracle::memo(
      oracle::MemoQuery{exact("0.002"), {std::nullopt, exact("0.041")}, exact("3.2"), digits});
}

/// v at angle theta (rad) from u = (1,0,0) in the x-y plane, the memo's worst case
/// (U3 = V3 = 0). The components need not be unit length: the oracle measures the angle
/// of the vectors as written, so rounding cos and sin only moves theta by ~1e-19.
std::string v_at(long double theta) {
  return fmt::format("{},{},0", std::cos(theta), std::sin(theta));
}

json eval_json(const std::string& v, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"eval",  "--delta", "0.002", "--lambda-ideal", "0.041", "--u",
                                   "1,0,0", "--v",     v,       "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto docs = json_lines(r.out);
  EXPECT_EQ(docs.size(), 1u);
  return docs.empty() ? json() : docs[0];
}

const json& variant(const json& pair, std::string_view name) {
  for (const json& v : pair["variants"])
    if (v["name"] == name) return v;
  ADD_FAILURE() << "no variant " << name;
  static const json none;
  return none;
}

/// Limit angles of the STS-1 case from the oracle: rho_ideal = lambda_ideal * interval and
/// rho_approx = lambda * interval, in rad.
struct Limits {
  long double ideal;
  long double approx;
};
Limits sts1_limits() {
  const oracle::MemoAnswer a = sts1_memo();
  const long double deg = std::acos(-1.0L) / 180;
  return {static_cast<long double>(a.lambda_ideal_deg_s.value) * 3.2L * deg,
          static_cast<long double>(a.lambda_approx_deg_s.value) * 3.2L * deg};
}

TEST(EvalCommand, JsonHasEveryVariantAndTheOracle) {
  const json j = eval_json(v_at(1e-3L));
  const auto entries = dv::registry().entries();
  ASSERT_EQ(j["variants"].size(), entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const json& v = j["variants"][i];
    SCOPED_TRACE(std::string(entries[i].name));
    EXPECT_EQ(v["name"], entries[i].name);
    EXPECT_EQ(v["scalar"], "double");  // the default
    EXPECT_EQ(v["los_quantity"], dv::to_string(entries[i].kind()));
    EXPECT_TRUE(v["los_value"].is_number());
    EXPECT_TRUE(v["angle_rad"].is_number());
    EXPECT_TRUE(v["accepted"].is_boolean());
  }
  EXPECT_TRUE(certified_shape(j["oracle"]["true_angle_rad"]));
  EXPECT_TRUE(certified_shape(j["oracle"]["true_rate_deg_s"]));
  EXPECT_TRUE(j["oracle"]["accepted"].is_boolean());
}

TEST(EvalCommand, OracleFieldsAreTheOracleLibrarys) {
  const std::string v = v_at(2e-3L);
  const json j = eval_json(v);
  const auto comma1 = v.find(','), comma2 = v.find(',', comma1 + 1);
  const oracle::PairAnswer a = oracle::pair(oracle::PairQuery{
      exact("0.002"),
      {std::nullopt, exact("0.041")},
      exact("3.2"),
      {exact("1"), exact("0"), exact("0")},
      {exact(v.substr(0, comma1)), exact(v.substr(comma1 + 1, comma2 - comma1 - 1)), exact("0")},
      30});
  EXPECT_EQ(j["oracle"]["true_angle_rad"]["decimal"], a.true_angle_rad.decimal);
  EXPECT_EQ(j["oracle"]["true_angle_rad"]["value"].get<double>(), a.true_angle_rad.value);
  EXPECT_EQ(j["oracle"]["true_rate_deg_s"]["decimal"], a.true_rate_deg_s.decimal);
  ASSERT_TRUE(a.accepted.has_value());
  EXPECT_EQ(j["oracle"]["accepted"], *a.accepted);
}

TEST(EvalCommand, WorstCaseGeometryJustAboveTheIdealLimitFoolsOnlyTheFlightSoftware) {
  const Limits lim = sts1_limits();
  // Halfway (in angle) between the ideal limit (2.29e-3 rad) and the limit the approximate
  // DP matrix imposes (3.64e-3 rad): the margin on either side, ~6.7e-4 rad, dwarfs the
  // float angle resolution near this angle (6e-8 / sin(3e-3) ~ 2e-5 rad), so the verdicts
  // cannot depend on the scalar type. The short hexadecimal format's angle resolution there,
  // 2^-20 / sin(3e-3) ~ 3e-4 rad, is inside the margin too.
  const long double theta = (lim.ideal + lim.approx) / 2;
  for (const char* scalar : {"float", "double", "long-double", "mp50", "hfp32", "hfp64"}) {
    SCOPED_TRACE(scalar);
    const json j = eval_json(v_at(theta), {"--scalar", scalar});
    EXPECT_EQ(j["oracle"]["accepted"], false);
    EXPECT_EQ(variant(j, "approx_dp")["accepted"], true);
    for (const char* fixed : {"exact_dp", "unitized_endpoints", "cross_product"})
      EXPECT_EQ(variant(j, fixed)["accepted"], false) << fixed;
  }
}

TEST(EvalCommand, WellInsideAndWellOutsideEveryoneAgrees) {
  const Limits lim = sts1_limits();
  const json inside = eval_json(v_at(lim.ideal / 2));
  EXPECT_EQ(inside["oracle"]["accepted"], true);
  for (const json& v : inside["variants"]) EXPECT_EQ(v["accepted"], true) << v["name"];
  // Below eq. (3)'s angle acos(1/(1+delta^2)) = 2.83e-3 rad the stretched end points give
  // the memo's anomaly, a cosine above 1 (by ~3e-6, far above double resolution).
  EXPECT_GT(variant(inside, "approx_dp")["los_value"].get<double>(), 1.0);
  const json outside = eval_json(v_at(lim.approx * 2));
  EXPECT_EQ(outside["oracle"]["accepted"], false);
  for (const json& v : outside["variants"]) EXPECT_EQ(v["accepted"], false) << v["name"];
}

TEST(EvalCommand, OracleVerdictIsNullWhenTheAngleSitsOnTheLimit) {
  // TOL12 = 0 puts the limit at exactly pi/2, the exact angle between x and y: no number
  // of digits can tell the side, so the oracle must abstain rather than guess.
  const auto r =
      run({"eval", "--delta", "0.002", "--tol12", "0", "--u", "1,0,0", "--v", "0,1,0", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["oracle"]["accepted"].is_null()) << j["oracle"];
  EXPECT_TRUE(j["oracle"]["true_angle_rad"]["certified"].get<bool>());
}

TEST(EvalCommand, VectorsAreUsedAsGivenNotUnitized) {
  const auto r = run(
      {"eval", "--delta", "0.002", "--tol12", "0.9", "--u", "2,0,0", "--v", "0,3,0.5", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const dv::Entry& e = *dv::registry().find("approx_dp");
  const auto direct =
      dv::run_pair<double>(e, 0.002, dv::Vec3<double>(2, 0, 0), dv::Vec3<double>(0, 3, 0.5),
                           dv::make_thresholds<double>("0.9"));
  EXPECT_EQ(variant(j, "approx_dp")["los_value"].get<double>(), direct.los_value);
  EXPECT_EQ(variant(j, "approx_dp")["angle_rad"].get<double>(), direct.angle);
}

TEST(EvalCommand, VariantsGetTheOraclesTol12WhenGivenLambdaIdeal) {
  const json j = eval_json(v_at(1e-3L));
  // cmd_eval asks the oracle for at least 40 digits of TOL12.
  EXPECT_EQ(j["variant_tol12"], sts1_memo(40).tol12.decimal);
  const auto r = run({"eval", "--delta", "0.002", "--tol12", "0.9999973782443064", "--u", "1,0,0",
                      "--v", "1,0.001,0", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["variant_tol12"], "0.9999973782443064");
}

TEST(EvalCommand, ScalarFlagSelectsTheArithmetic) {
  const auto f = eval_json(v_at(1e-3L), {"--scalar", "float"});
  const auto d = eval_json(v_at(1e-3L));
  for (const json& v : f["variants"]) EXPECT_EQ(v["scalar"], "float");
  // mp50 (the properties' fifty-digit type) is the same --scalar name as everywhere else.
  const auto m = eval_json(v_at(1e-3L), {"--scalar", "mp50"});
  for (const json& v : m["variants"]) EXPECT_EQ(v["scalar"], "mp50");
  // A float result is a float: widening it to double and back loses nothing.
  const double lf = variant(f, "approx_dp")["los_value"].get<double>();
  EXPECT_EQ(static_cast<double>(static_cast<float>(lf)), lf);
  EXPECT_NE(lf, variant(d, "approx_dp")["los_value"].get<double>());
}

TEST(EvalCommand, TextShowsEveryVariantAndTheOracleVerdict) {
  const Limits lim = sts1_limits();
  const auto r = run({"eval", "--delta", "0.002", "--lambda-ideal", "0.041", "--u", "1,0,0", "--v",
                      v_at((lim.ideal + lim.approx) / 2)});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const dv::Entry& e : dv::registry().entries())
    EXPECT_NE(r.out.find(std::string(e.name)), std::string::npos) << e.name;
  EXPECT_NE(r.out.find("oracle verdict:    reject"), std::string::npos) << r.out;
  EXPECT_EQ(r.out, run({"eval", "--delta", "0.002", "--lambda-ideal", "0.041", "--u", "1,0,0",
                        "--v", v_at((lim.ideal + lim.approx) / 2)})
                       .out);
}

const std::string kCsv =
    "# STS-1 pairs\n"
    "delta,ux,uy,uz,vx,vy,vz\n"
    "\n"
    "0.002,1,0,0,0.999999,0.001,0\n"
    " 0.001 , 0, 1, 0, 0, 1, 0.01 \r\n"
    "# trailing comment\n"
    "-0.002,1,1,1,1,1,1.001\n";

TEST(EvalCommand, CsvFromStdinGivesOneJsonLinePerDataLine) {
  const auto r = run({"eval", "--lambda-ideal", "0.041", "--input", "-", "--json"}, kCsv);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto docs = json_lines(r.out);
  ASSERT_EQ(docs.size(), 3u);
  EXPECT_EQ(docs[0]["input"]["line"], 4);
  EXPECT_EQ(docs[1]["input"]["line"], 5);
  EXPECT_EQ(docs[2]["input"]["line"], 7);
  EXPECT_EQ(docs[1]["input"]["delta_rad"]["decimal"], "0.001");
  EXPECT_EQ(docs[1]["input"]["v"], json::array({"0", "1", "0.01"}));
  for (const json& d : docs) EXPECT_EQ(d["variants"].size(), dv::registry().entries().size());
}

TEST(EvalCommand, CsvFromFileMatchesStdin) {
  const std::string path = ::testing::TempDir() + "dpcheck_eval_pairs.csv";
  {
    std::ofstream f(path, std::ios::binary);
    f << kCsv;
  }
  const auto file = run({"eval", "--lambda-ideal", "0.041", "--input", path, "--json"});
  const auto in = run({"eval", "--lambda-ideal", "0.041", "--input", "-", "--json"}, kCsv);
  ASSERT_EQ(file.status, 0) << file.err;
  EXPECT_EQ(file.out, in.out);
  const auto text = run({"eval", "--lambda-ideal", "0.041", "--input", path});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("pair 3 (line 7)"), std::string::npos) << text.out;
  std::remove(path.c_str());
}

struct CsvCase {
  std::string csv;
  std::string mentions;
};

void PrintTo(const CsvCase& c, std::ostream* os) { *os << "csv expecting '" << c.mentions << "'"; }

class CsvErrors : public ::testing::TestWithParam<CsvCase> {};

TEST_P(CsvErrors, NameTheLineAndPrintNothing) {
  const auto r = run({"eval", "--tol12", "0.9", "--input", "-", "--json"}, GetParam().csv);
  EXPECT_TRUE(usage_error(r, GetParam().mentions));
}

// Valid lines precede each bad one: nothing may be printed for them either.
const std::string kGood = "0.002,1,0,0,1,0.001,0\n0.001,0,1,0,0,1,0\n";
INSTANTIATE_TEST_SUITE_P(
    Eval, CsvErrors,
    ::testing::Values(CsvCase{kGood + "0.002,1,0,abc,1,0,0\n", "line 3 field uz 'abc'"},
                      CsvCase{kGood + "0.002,1,0,0,1,0\n", "line 3"},
                      CsvCase{kGood + "0.002,1,0,0,1,0,0,0\n", "line 3"},
                      CsvCase{kGood + "0.5,1,0,0,1,0,0\n", "line 3 field delta '0.5'"},
                      CsvCase{kGood + "nan,1,0,0,1,0,0\n", "line 3 field delta"},
                      CsvCase{kGood + "\n# c\n0.002,0,0,0,1,0,0\n", "line 5 fields ux,uy,uz"},
                      CsvCase{kGood + "0.002,1,0,0,0,0,0\n", "line 3 fields vx,vy,vz"},
                      CsvCase{kGood + "0.002,1,0,0,1,0,0x1\n", "line 3 field vz"},
                      CsvCase{kGood + "delta,ux,uy,uz,vx,vy,vz\n", "line 3 field delta"},
                      CsvCase{"# only comments\n\n", "no data lines"},
                      CsvCase{"delta,ux,uy,uz,vx,vy,vz\n", "no data lines"}));

TEST(EvalCommand, MissingInputFileIsAUsageError) {
  EXPECT_TRUE(usage_error(
      run({"eval", "--tol12", "0.9", "--input", ::testing::TempDir() + "no/such/file.csv"}),
      "--input"));
}

// Issue 18: the first content line is a header only when its first field is a column
// name; a line starting with a hex word is data (it used to be taken for a header).
TEST(EvalCommand, AFirstLineStartingWithAHexWordIsData) {
  const auto r = run({"eval", "--lambda-ideal", "0.041", "--input", "-", "--json"},
                     "X'3E83126F',1,0,0,0.999999,0.001,0\n0.001,0,1,0,0,1,0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto docs = json_lines(r.out);
  ASSERT_EQ(docs.size(), 2u) << r.out;
  EXPECT_EQ(docs[0]["input"]["line"], 1);
  EXPECT_EQ(docs[1]["input"]["line"], 2);
}

TEST(EvalCommand, AHeaderIsAFirstLineWhoseFirstFieldIsAColumnName) {
  const auto header = run({"eval", "--tol12", "0.9", "--input", "-", "--json"},
                          "Delta , UX,uy,uz,vx,vy,vz\n0.001,0,1,0,0,1,0\n");
  ASSERT_EQ(header.status, 0) << header.err;
  EXPECT_EQ(json_lines(header.out).size(), 1u);
  // Any other first line is data, and a line that is no pair is named.
  EXPECT_TRUE(usage_error(run({"eval", "--tol12", "0.9", "--input", "-"},
                              "angle,ux,uy,uz,vx,vy,vz\n0.001,0,1,0,0,1,0\n"),
                          "line 1 field delta 'angle'"));
}

TEST(EvalCommand, ABadHexWordNamesTheLineTheFieldAndTheAcceptedForms) {
  const auto r = run({"eval", "--tol12", "0.9", "--input", "-"}, "X'3E83126G',1,0,0,1,0,0\n");
  EXPECT_TRUE(usage_error(r, "line 1 field delta 'X'3E83126G''")) << r.err;
  EXPECT_NE(r.err.find("not an AP-101 hex word"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("accepted: X'hhhhhhhh' (short) or X'hhhhhhhhhhhhhhhh' (long)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(usage_error(run({"eval", "--tol12", "0.9", "--input", "-"},
                              "0.001,0,1,0,0,1,0\n0.001,X'4110',0,0,1,0,0\n"),
                          "line 2 field ux 'X'4110''"));
}

// Limits (README, "The other commands"): a line over 4096 bytes is refused even when it is
// a valid pair (here 0.001 written with 5000 trailing zeros), quoted by an excerpt only.
TEST(EvalCommand, ALineOverTheLimitIsRefusedWithAnExcerpt) {
  const std::string line = "0.001" + std::string(5000, '0') + ",0,1,0,0,1,0\n";
  const auto r = run({"eval", "--tol12", "0.9", "--input", "-"}, "0.001,0,1,0,0,1,0\n" + line);
  EXPECT_TRUE(usage_error(r, "line 2 '0.001000")) << r.err;
  EXPECT_NE(r.err.find("longer than 4096 bytes"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
}

// A regular file over 1 GiB is refused from its size, before a byte is read (the file is
// sparse: it takes no disk space).
TEST(EvalCommand, AFileOverTheSizeLimitIsRefusedUnread) {
  const std::string path = ::testing::TempDir() + "dpcheck_eval_huge.csv";
  {
    std::ofstream f(path, std::ios::binary);
    f << "0.001,0,1,0,0,1,0\n";
  }
  std::filesystem::resize_file(path, (std::uintmax_t{1} << 30) + 1);
  const auto r = run({"eval", "--tol12", "0.9", "--input", path});
  std::filesystem::remove(path);
  EXPECT_TRUE(usage_error(r, "is 1073741825 bytes, over the limit of 1073741824")) << r.err;
}

/// A stdin that cannot seek (a pipe's behaviour) and that, before handing out each line
/// after the first, records what stdout holds by then.
class PipeLikeBuffer : public std::streambuf {
 public:
  PipeLikeBuffer(std::vector<std::string> lines, const std::ostringstream& out)
      : lines_(std::move(lines)), out_(out) {}
  std::vector<std::string> seen;  ///< stdout before line k + 1 (k >= 1) was read

 protected:
  int_type underflow() override {
    if (next_ == lines_.size()) return traits_type::eof();
    if (next_ > 0) seen.push_back(out_.str());
    current_ = lines_[next_++];
    setg(current_.data(), current_.data(), current_.data() + current_.size());
    return traits_type::to_int_type(current_[0]);
  }

 private:
  std::vector<std::string> lines_;
  const std::ostringstream& out_;
  std::string current_;
  std::size_t next_ = 0;
};

// From a pipe, each pair is printed as soon as it is evaluated: the first answer is out
// before the second line is read (it used to wait for the end of the input).
TEST(EvalCommand, FromAPipeEachPairIsPrintedBeforeTheNextLineIsRead) {
  std::ostringstream out, err;
  PipeLikeBuffer buffer(
      {"delta,ux,uy,uz,vx,vy,vz\n", "0.002,1,0,0,0.999999,0.001,0\n", "0.001,0,1,0,0,1,0\n"}, out);
  std::istream in(&buffer);
  const int status = dpcheck::cli::run_cli(
      {"eval", "--lambda-ideal", "0.041", "--input", "-", "--json"}, in, out, err);
  ASSERT_EQ(status, 0) << err.str();
  ASSERT_EQ(buffer.seen.size(), 2u);
  EXPECT_EQ(buffer.seen[0], "");                     // before line 2: the header only
  EXPECT_EQ(json_lines(buffer.seen[1]).size(), 1u);  // before line 3: line 2's answer
  EXPECT_EQ(json_lines(out.str()).size(), 2u);
  // A bad line from a pipe stops the run there: the pairs above it stay printed.
  std::ostringstream out2, err2;
  PipeLikeBuffer bad({"0.001,0,1,0,0,1,0\n", "0.001,0,1,0,0,1\n"}, out2);
  std::istream in2(&bad);
  EXPECT_EQ(
      dpcheck::cli::run_cli({"eval", "--tol12", "0.9", "--input", "-", "--json"}, in2, out2, err2),
      2);
  EXPECT_EQ(json_lines(out2.str()).size(), 1u);
  EXPECT_NE(err2.str().find("line 2"), std::string::npos) << err2.str();
}

}  // namespace
