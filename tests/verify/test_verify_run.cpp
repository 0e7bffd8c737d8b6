// `dpcheck verify` end to end, driven in-process: the gate's exit codes, the report
// directory, byte-identical reruns, bad input writing nothing, and baseline regression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "reports/json_writer.hpp"
#include "reports/text_escape.hpp"
#include "tests/reports/figure_check.hpp"
#include "tests/reports/token_check.hpp"
#include "tests/reports/xml_check.hpp"
#include "tests/verify/whole_run.hpp"
#include "verify/requirements.hpp"

namespace fs = std::filesystem;

namespace {

using VerifyOutput = dpcheck::testing_support::CliOutput;
using dpcheck::testing_support::Scratch;
using dpcheck::testing_support::slurp;

// Few cases keep the suite fast; the gate logic does not depend on the count.
VerifyOutput verify_40(std::vector<std::string> extra) {
  return dpcheck::testing_support::run_verify(std::move(extra), "40");
}

// Issue 22, item 2: every statement of a verdict, wherever the reader meets it, says what
// the plan verdicts in results.json say. Compared for one run directory: the summary's plan
// table (verdict and failing ids per variant and plan), the first screen's decision, "The
// other variants in ..." and "in the other plans", the overall verdict line, and the prose
// of M-3 (per fix: the plans it fails in with their ids, the plans it passes in). Returns
// one line per disagreement.
std::string verdict_disagreements(const fs::path& out) {
  const auto record = dpcheck::reports::from_results_json(slurp(out / "results.json"));
  std::string summary = slurp(out / "summary.md");
  for (std::size_t at = 0; (at = summary.find("\\_", at)) != std::string::npos;)
    summary.erase(at, 1);  // Markdown's escaped underscores: approx\_dp -> approx_dp
  std::string bad;
  const auto ids = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  // The plan table: "| `variant` | PLAN[ (gated)] | **FAIL** or PASS | ids or none | ...".
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> table;
  const std::regex row(
      "^\\| `([^`]+)` \\| ([A-Z-]+)(?: \\(gated\\))? \\| (\\*\\*FAIL\\*\\*|PASS) \\| ([^|]+) \\|");
  std::istringstream in(summary);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row))
      table[{m[1], m[2]}] = {m[3] == "PASS" ? "PASS" : "FAIL", m[4]};
  }
  for (const auto& v : record.plans.verdicts) {
    const auto it = table.find({v.variant, v.plan});
    const std::string want_ids = v.failing.empty() ? "none" : ids(v.failing);
    if (it == table.end())
      bad += "plan table: no row for " + v.variant + " in " + v.plan + "\n";
    else if (it->second.first != (v.passed ? "PASS" : "FAIL") || it->second.second != want_ids)
      bad += "plan table: " + v.variant + " in " + v.plan + " says " + it->second.first + " " +
             it->second.second + ", results.json " + (v.passed ? "PASS " : "FAIL ") + want_ids +
             "\n";
  }
  if (table.size() != record.plans.verdicts.size())
    bad += "plan table: " + std::to_string(table.size()) + " rows, results.json " +
           std::to_string(record.plans.verdicts.size()) + " verdicts\n";
  // The first screen's decision and the overall verdict line.
  const std::string decision = record.passed ? "PASS" : "FAIL";
  if (summary.find("**Decision: " + decision + "**") == std::string::npos)
    bad += "first screen: no 'Decision: " + decision + "'\n";
  if (summary.find("Overall verdict: **" + decision + "**") == std::string::npos)
    bad += "summary: no 'Overall verdict: " + decision + "'\n";
  // "The other variants in PLAN: v VERDICT (ids); ..." and "in the other plans: P VERDICT".
  std::string others, other_plans;
  for (const auto& v : record.plans.verdicts) {
    if (v.variant == record.candidate) {
      if (!v.gating)
        other_plans +=
            (other_plans.empty() ? "" : ", ") + v.plan + " " + (v.passed ? "PASS" : "FAIL");
      continue;
    }
    if (v.plan != record.plans.candidate_plan || !v.production) continue;
    others += (others.empty() ? "" : "; ") + v.variant + (v.passed ? " PASS" : " FAIL") +
              (v.failing.empty() ? "" : " (" + ids(v.failing) + ")");
  }
  if (!others.empty() && summary.find("**The other variants in " + record.plans.candidate_plan +
                                      ":** " + others + ".") == std::string::npos)
    bad += "first screen: 'The other variants' is not '" + others + "'\n";
  if (!other_plans.empty() &&
      summary.find("in the other plans: " + other_plans + ".") == std::string::npos)
    bad += "first screen: 'in the other plans' is not '" + other_plans + "'\n";
  // M-3: "v fails in P (ids), Q (ids), passes in R" or "v passes every plan (P, Q, R)".
  const auto m3 = std::find_if(record.findings.begin(), record.findings.end(),
                               [](const auto& f) { return f.id == "M-3"; });
  if (m3 == record.findings.end()) return bad + "no M-3\n";
  for (const std::string fix : {"exact_dp", "unitized_endpoints", "cross_product"}) {
    std::string failed, passed;
    for (const auto& v : record.plans.verdicts) {
      if (v.variant != fix) continue;
      if (v.passed)
        passed += (passed.empty() ? "" : ", ") + v.plan;
      else
        failed += (failed.empty() ? "" : ", ") + v.plan + " (" + ids(v.failing) + ")";
    }
    const std::string want = failed.empty() ? fix + " passes every plan (" + passed + ")"
                                            : fix + " fails in " + failed +
                                                  (passed.empty() ? "" : ", passes in " + passed);
    if (m3->text.find(want) == std::string::npos)
      bad += "M-3 does not say '" + want + "': " + m3->text + "\n";
  }
  return bad;
}

}  // namespace

// Outside the anonymous namespace: the TEST_F classes derive from it, and in the unity
// batch (where this file is an included one) GCC warns of a base with internal linkage.
class VerifyRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch("verify-test");
    first_ = new VerifyOutput(verify_40({"--out", (dir() / "out").string()}));
    results_ = new std::string(slurp(dir() / "out" / "results.json"));
    report_ = new std::string(slurp(dir() / "out" / "report.md"));
  }
  static void TearDownTestSuite() {
    delete scratch_;
    delete first_;
    delete results_;
    delete report_;
  }
  static const fs::path& dir() { return scratch_->dir; }
  static Scratch* scratch_;
  static VerifyOutput* first_;
  static std::string* results_;
  static std::string* report_;
};

Scratch* VerifyRun::scratch_ = nullptr;
VerifyOutput* VerifyRun::first_ = nullptr;
std::string* VerifyRun::results_ = nullptr;
std::string* VerifyRun::report_ = nullptr;

// The default candidate is the change the evidence supports (issue 20, item 4): the
// cross-product test meets every requirement in every plan; its gate line names where.
TEST_F(VerifyRun, TheChangeTheEvidenceSupportsPassesEveryGate) {
  EXPECT_EQ(first_->status, 0) << first_->out << first_->err;
  EXPECT_NE(first_->out.find("PASS   self-check"), std::string::npos) << first_->out;
  EXPECT_NE(first_->out.find("PASS   candidate: cross_product: every requirement met, judged in "
                             "float, double, long double, mp50 and the plan SCALAR (tolerance "
                             "+-5 steps = 5.68 % of lambda_ideal)"),
            std::string::npos)
      << first_->out;
  for (const char* f : {"summary.md", "report.md", "report.html", "results.json", "junit.xml",
                        "figures/figure-1.svg", "figures/figure-2.svg", "figures/figure-3.svg",
                        "figures/figure-4.svg", "figures/figure-5.svg"})
    EXPECT_TRUE(fs::exists(dir() / "out" / f)) << f;
  const auto record = dpcheck::reports::from_results_json(*results_);
  EXPECT_TRUE(record.passed);
  EXPECT_EQ(record.candidate, "cross_product");
  // Every production variant in every default plan, the candidate's row the gated one.
  EXPECT_EQ(record.plans.verdicts.size(), 4u * 3u);
  for (const auto& v : record.plans.verdicts)
    EXPECT_EQ(v.gating, v.variant == "cross_product" && v.plan == "SCALAR") << v.variant << v.plan;
  EXPECT_EQ(record.provenance.date_utc, "1979-10-01T00:00:00");
  EXPECT_FALSE(record.mutants.empty());
}

TEST_F(VerifyRun, SameInputsAndSeedGiveByteIdenticalReports) {
  const VerifyOutput again = verify_40({"--out", (dir() / "out").string()});
  ASSERT_EQ(again.status, first_->status);
  EXPECT_EQ(slurp(dir() / "out" / "results.json"), *results_);
  EXPECT_EQ(slurp(dir() / "out" / "report.md"), *report_);
}

// The memo's recommendation rejects real star passes through TNB_CL in SCALAR (its 50 %
// rate 0.81 of the ideal test's): exit 1 naming the requirement and the plan; in DOUBLE it
// passes, and the verdict line says it was judged there.
TEST_F(VerifyRun, TheExactMatrixFailsInScalarAndPassesInDouble) {
  const VerifyOutput scalar =
      verify_40({"--candidate", "exact_dp", "--out", (dir() / "exact").string()});
  EXPECT_EQ(scalar.status, 1) << scalar.out << scalar.err;
  EXPECT_NE(scalar.out.find("FAIL   candidate: exact_dp: failed: R-LOS-CHAIN"), std::string::npos)
      << scalar.out;
  EXPECT_NE(scalar.out.find("in the plan SCALAR: 50 % rate 0.8"), std::string::npos) << scalar.out;
  EXPECT_NE(scalar.out.find("PASS   self-check"), std::string::npos) << scalar.out;
  const VerifyOutput dbl = verify_40(
      {"--candidate", "exact_dp", "--plan", "DOUBLE", "--out", (dir() / "exact-d").string()});
  EXPECT_EQ(dbl.status, 0) << dbl.out << dbl.err;
  EXPECT_NE(dbl.out.find("PASS   candidate: exact_dp: every requirement met, judged in float, "
                         "double, long double, mp50 and the plan DOUBLE"),
            std::string::npos)
      << dbl.out;
}

TEST_F(VerifyRun, AnUnknownPlanIsBadUsage) {
  const VerifyOutput r = verify_40({"--plan", "QUAD", "--out", (dir() / "quad").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--plan: 'QUAD' is not a plan; accepted: SCALAR, DOUBLE, MIXED, "
                       "SCALAR-WIDE, DOUBLE-WIDE"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir() / "quad"));
}

TEST_F(VerifyRun, FlightSoftwareAsBuiltFailsTheSensitivityRequirement) {
  const VerifyOutput r =
      verify_40({"--candidate", "approx_dp", "--out", (dir() / "approx").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL   candidate: approx_dp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("R-LOS-SENS"), std::string::npos) << r.out;
  // The harness itself stays trustworthy whatever the candidate.
  EXPECT_NE(r.out.find("PASS   self-check"), std::string::npos) << r.out;
  // Every statement of a verdict agrees with the plan verdicts (issue 22, item 2).
  EXPECT_EQ(verdict_disagreements(dir() / "approx"), "");
}

TEST_F(VerifyRun, NoTwoStatementsOfAVerdictDisagree) {
  EXPECT_EQ(verdict_disagreements(dir() / "out"), "");
  // The comparison can fail: a summary whose plan table says PASS where results.json says
  // FAIL, and whose first screen names another decision.
  const fs::path copy = dir() / "disagreeing";
  fs::create_directories(copy);
  fs::copy_file(dir() / "out" / "results.json", copy / "results.json",
                fs::copy_options::overwrite_existing);
  std::string summary = slurp(dir() / "out" / "summary.md");
  const std::string row = "| `exact_dp` | SCALAR | **FAIL** |";
  ASSERT_NE(summary.find(row), std::string::npos);
  summary.replace(summary.find(row), row.size(), "| `exact_dp` | SCALAR | PASS |");
  summary.replace(summary.find("**Decision: PASS**"), 18, "**Decision: FAIL**");
  std::ofstream(copy / "summary.md") << summary;
  const std::string bad = verdict_disagreements(copy);
  EXPECT_NE(bad.find("plan table: exact_dp in SCALAR says PASS"), std::string::npos) << bad;
  EXPECT_NE(bad.find("first screen: no 'Decision: PASS'"), std::string::npos) << bad;
}

TEST_F(VerifyRun, BaselineRegressionFailsTheGate) {
  // A baseline whose measured lambda differs from this run's by far more than 1e-9.
  auto base = dpcheck::reports::from_results_json(*results_);
  base.metrics["lambda.exact_dp.double"] *= 1.001;
  const fs::path b = dir() / "baseline.json";
  std::ofstream(b) << dpcheck::reports::to_results_json(base);
  const VerifyOutput r =
      verify_40({"--baseline", b.string(), "--out", (dir() / "regressed").string()});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("lambda.exact_dp.double"), std::string::npos) << r.out;
  // Its own results as a baseline: no regression.
  const VerifyOutput same = verify_40({"--baseline", (dir() / "out" / "results.json").string(),
                                       "--out", (dir() / "same").string()});
  EXPECT_EQ(same.status, 0) << same.out << same.err;
}

TEST_F(VerifyRun, ABaselineWithoutMetricsOrOfAnotherConfigurationIsRefused) {
  const fs::path results = dir() / "out" / "results.json";
  auto base = dpcheck::reports::from_results_json(*results_);
  base.metrics.clear();
  const fs::path empty = dir() / "no-metrics.json";
  std::ofstream(empty) << dpcheck::reports::to_results_json(base);
  const fs::path trials = dir() / "trials.json";
  std::ofstream(trials) << R"({"system": {"trials": 5000}})";
  const fs::path out = dir() / "never";
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      // It would compare nothing, and so pass any run.
      {{"--baseline", empty.string()}, empty.string() + ": holds no metrics"},
      // The suite's run is seed 19791001, 40 cases: this one differs in one field each.
      {{"--baseline", results.string(), "--seed", "7"},
       results.string() + ": recorded with seed 19791001, this run has seed 7"},
      {{"--baseline", results.string(), "--cases", "41"},
       results.string() + ": recorded with cases 40, this run has cases 41"},
      {{"--baseline", results.string(), "--config", trials.string()},
       results.string() + ": recorded with system.trials 40000, this run has system.trials 5000"},
      {{"--baseline", (dir() / "out").string()},
       (dir() / "out").string() + ": is a directory; accepted: a results.json"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--out", out.string()});
    std::vector<std::string> cli{"verify", "-q"};
    if (std::find(args.begin(), args.end(), "--cases") == args.end())
      cli.insert(cli.end(), {"--cases", "40"});
    cli.insert(cli.end(), args.begin(), args.end());
    const VerifyOutput r = dpcheck::testing_support::run_dpcheck(cli);
    EXPECT_EQ(r.status, 2) << c.says << ": " << r.out;
    EXPECT_NE(r.err.find("--baseline: " + c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.says;
  }
}

TEST_F(VerifyRun, BadInputExitsTwoAndWritesNothing) {
  const fs::path cfg = dir() / "bad.json";
  std::ofstream(cfg) << "{\n  \"cases\": 10,\n  \"colour\": \"red\"\n}\n";
  const fs::path out = dir() / "never";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--config", cfg.string(), "--out", out.string()},
           {"--config", (dir() / "missing.json").string(), "--out", out.string()},
           {"--candidate", "nonexistent", "--out", out.string()},
           {"--seed", "-1", "--out", out.string()},
           {"--baseline", cfg.string(), "--out", out.string()}}) {
    const VerifyOutput r = verify_40(args);
    EXPECT_EQ(r.status, 2) << args[1] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args[1];
  }
  const VerifyOutput r = verify_40({"--config", cfg.string(), "--out", out.string()});
  EXPECT_NE(r.err.find("bad.json:3: colour: unknown key"), std::string::npos) << r.err;
}

// Each TEST_F runs as its own ctest process with its own SetUpTestSuite run: the checks on
// the suite's run go into the tests above, and what needs a run of its own or none is a TEST.

TEST(VerifyOutputs, SummaryToAppendsAndPdfPrintsThePages) {
  const Scratch s("verify-scratch");
  const fs::path step = s.dir / "step-summary.md";
  std::ofstream(step) << "# earlier step\n";
  std::vector<std::string> args{"--summary-to", step.string(), "--out", (s.dir / "pdf").string()};
  const bool chromium = std::system("command -v chromium >/dev/null 2>&1") == 0;
  if (chromium) args.push_back("--pdf");
  const VerifyOutput r = verify_40(args);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string summary = slurp(s.dir / "pdf" / "summary.md");
  EXPECT_EQ(slurp(step), "# earlier step\n\n" + summary);
  EXPECT_NE(r.out.find("summary appended to " + step.string()), std::string::npos) << r.out;
  // GitHub takes 65,536 characters in a comment; a reader takes a report that is not a
  // megabyte of tables. (The default run, 1000 cases: summary.md 13 kB, report.md 161 kB;
  // it was 147 kB before issue 19 added the assumption register, 8 kB, and the "rests on"
  // columns of the flight and debris tables. The bound moved from 150 to 175 kB with them:
  // it guards against the 1.07 MB report of issue 11, not against stating assumptions.
  // Issue 20 added the variant x plan table, in the summary and the report, and the mutant
  // self-check's rates per arithmetic: 181 kB at 1000 cases; the bound is now 200 kB.)
  EXPECT_LE(summary.size(), 60000u);
  EXPECT_EQ(summary.rfind("# dpcheck summary: ", 0), 0u) << summary.substr(0, 80);
  EXPECT_LT(slurp(s.dir / "pdf" / "report.md").size(), 200000u);
  // The full per-run detail is still in results.json: every run, with its distribution.
  const auto record = dpcheck::reports::from_results_json(slurp(s.dir / "pdf" / "results.json"));
  ASSERT_FALSE(record.properties.empty());
  for (const auto& p : record.properties) EXPECT_FALSE(p.distribution.empty()) << p.property_id;
  if (!chromium) GTEST_SKIP() << "chromium not installed: --pdf NOT checked";
  const std::string pdf = slurp(s.dir / "pdf" / "report.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  const auto at = r.out.find("report.pdf: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const int pages = std::stoi(r.out.substr(at + 12));
  EXPECT_GT(pages, 5);
  // The target for the default run (measured there: 37 before issue 20's two plan tables,
  // 41 with them; 45 with the long run-time routines' six register entries in place of one,
  // or with issue 19's sensitivity table, 16 rows x 8 columns, and its three paragraphs).
  EXPECT_LT(pages, 48);
}

TEST(VerifyOutputs, PdfWithoutChromiumAndAnUnwritableSummaryExitTwoBeforeAnyWork) {
  const Scratch s("verify-scratch");
  const fs::path out = s.dir / "never";
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (s.dir / "no-such-bin").c_str(), 1);
  const VerifyOutput r = verify_40({"--pdf", "--out", out.string()});
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "dpcheck verify: --pdf: chromium not found on PATH; accepted: --pdf with "
            "headless Chromium installed (Debian: apt-get install chromium), or no --pdf\n");
  EXPECT_FALSE(fs::exists(out));
  const VerifyOutput u =
      verify_40({"--summary-to", (s.dir / "no-dir" / "s.md").string(), "--out", out.string()});
  EXPECT_EQ(u.status, 2) << u.err;
  EXPECT_NE(u.err.find("--summary-to: "), std::string::npos) << u.err;
  EXPECT_EQ(std::count(u.err.begin(), u.err.end(), '\n'), 1) << u.err;
  EXPECT_FALSE(fs::exists(out));
}

// Issue 10's bad input for the flight-geometry analyses: NaN or infinite values, σ < 0, a
// rate <= 0 or an empty rate range, a grid without 90°, and a malformed --mc-trials.
TEST_F(VerifyRun, SystemBadInputExitsTwoAndWritesNothing) {
  const fs::path out = dir() / "never-system";
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"system": {"noise_arcsec": "-1"}})", "system.noise_arcsec"},
      {R"({"system": {"noise_arcsec": "nan"}})", "system.noise_arcsec"},
      {R"({"system": {"noise_arcsec": "inf"}})", "system.noise_arcsec"},
      {R"({"system": {"debris_rate_min_deg_s": 0}})", "system.debris_rate_min_deg_s"},
      {R"({"system": {"debris_rate_max_deg_s": "-0.5"}})", "system.debris_rate_max_deg_s"},
      {R"({"system": {"debris_rate_min_deg_s": 1, "debris_rate_max_deg_s": 0.5}})",
       "must be below"},
      {R"({"system": {"inner_roll_max_deg": "Infinity"}})", "system.inner_roll_max_deg"},
      {R"({"system": {"outer_roll_steps": 90}})", "multiple of 4"},
      {R"({"system": {"trials": 0}})", "system.trials"},
      {R"({"system": {"colour": 1}})", "unknown key"},
  };
  int i = 0;
  for (const auto& [text, mentions] : cases) {
    const fs::path cfg = dir() / ("system-" + std::to_string(i++) + ".json");
    std::ofstream(cfg) << text << "\n";
    const VerifyOutput r = verify_40({"--config", cfg.string(), "--out", out.string()});
    EXPECT_EQ(r.status, 2) << text << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << text << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << text;
  }
  // The message is the option's own refusal, not CLI11's "arguments were not expected"
  // (which also names the flag, and let an unregistered --mc-trials pass this test).
  for (const std::string bad : {"0", "-5", "1e6", "abc", "100000001"}) {
    const VerifyOutput r = verify_40({"--mc-trials", bad, "--out", out.string()});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err, "dpcheck verify: --mc-trials: '" + bad +
                         "' is not accepted; accepted: an integer from 1 to 100000000\n");
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

// A valid --mc-trials is accepted and is the trial count of the record (one case: the
// Monte Carlo does not depend on it; the self-check then fails, exit 1).
TEST_F(VerifyRun, McTrialsIsTheRecordsTrialCount) {
  const fs::path out = dir() / "mc-trials";
  const VerifyOutput r =
      dpcheck::testing_support::run_verify({"--mc-trials", "1234", "--out", out.string()}, "1");
  ASSERT_NE(r.status, 2) << r.err;
  const auto record = dpcheck::reports::from_results_json(slurp(out / "results.json"));
  EXPECT_EQ(record.system.trials, 1234u);
  EXPECT_NE(record.provenance.command_line.find("--mc-trials 1234"), std::string::npos)
      << record.provenance.command_line;
}

// The flight-geometry results reach the record and the report: λ per tracker, the
// acceptance curves (the ideal first) and the two figures.
TEST_F(VerifyRun, FlightGeometryIsInTheRecordAndTheReport) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  ASSERT_TRUE(record.system.ran);
  EXPECT_EQ(record.system.lambdas.size(), 8u);  // 4 variants x 2 trackers
  ASSERT_FALSE(record.system.acceptance.empty());
  EXPECT_EQ(record.system.acceptance.front().variant, "ideal");
  // ideal + variants x {double, SCALAR, DOUBLE, MIXED}
  EXPECT_EQ(record.system.acceptance.size(), 1u + 4u * 4u);
  EXPECT_EQ(record.system.trials, 40000u);
  EXPECT_NE(report_->find("## Flight geometry"), std::string::npos);
  EXPECT_NE(report_->find("figures/figure-4.svg"), std::string::npos);
  EXPECT_NE(report_->find("figures/figure-5.svg"), std::string::npos);
  for (const auto& l : record.system.lambdas) {
    if (l.checked) {
      EXPECT_TRUE(l.within_window) << l.variant << " " << l.tracker;
    }
  }
}

// Issue 22, item 3: in every figure of the default report each curve can be told apart and
// seen (tests/reports/figure_check.hpp reads them back from the SVG files), every title is
// numbered as the report numbers it, and no caption says its number twice.
TEST_F(VerifyRun, EveryFigureOfTheReportCanBeRead) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  ASSERT_EQ(record.figures.size(), 5u);
  for (std::size_t i = 0; i < record.figures.size(); ++i) {
    const auto& f = record.figures[i];
    const std::string svg = slurp(dir() / "out" / "figures" / (f.id + ".svg"));
    ASSERT_FALSE(svg.empty()) << f.id;
    EXPECT_GE(dpcheck::reports::testing::drawn_lines(svg).size(), 2u) << f.id;
    std::string problems;
    for (const auto& p : dpcheck::reports::testing::legibility_problems(svg)) problems += p + "\n";
    EXPECT_EQ(problems, "") << f.id;
    const std::string number = "Figure " + std::to_string(i + 1) + ". ";
    EXPECT_EQ(f.title.rfind(number, 0), 0u) << f.title;
    EXPECT_EQ(report_->find("**" + number.substr(0, number.size() - 1) + "** " + number),
              std::string::npos)
        << number;
  }
  // Figure 4 ends at a whole turn, Figure 5 where its curves change, with lambda_ideal marked.
  const auto& f4 = record.figures[3];
  EXPECT_EQ(f4.x_range, (std::vector<double>{0, 360}));
  const std::string svg4 = slurp(dir() / "out" / "figures" / "figure-4.svg");
  EXPECT_NE(svg4.find(">360</text>"), std::string::npos);
  EXPECT_EQ(svg4.find(">400</text>"), std::string::npos);
  const auto& f5 = record.figures[4];
  ASSERT_EQ(f5.x_range.size(), 2u);
  EXPECT_GT(f5.x_range[0], 0.02);
  EXPECT_LT(f5.x_range[1], 0.1);
  ASSERT_EQ(f5.x_markers.size(), 1u);
  EXPECT_NEAR(f5.x_markers[0].x, 0.041, 1e-9);
  const std::string svg5 = slurp(dir() / "out" / "figures" / "figure-5.svg");
  EXPECT_NE(svg5.find("class=\"x-marker\""), std::string::npos);
}

// Issue 22, item 4: no table of the default report breaks a word, a number or an id, in
// GitHub's 1000-px width, a 1200-px window and an A4 page's width (794 px).
TEST_F(VerifyRun, NoTableOfTheReportBreaksAWordOrNumber) {
  if (!dpcheck::reports::testing::have_program("chromium"))
    GTEST_SKIP() << "chromium not installed: tables NOT checked";
  const std::string html = slurp(dir() / "out" / "report.html");
  for (int width : {1200, 1000, 794}) {
    const auto t = dpcheck::reports::testing::check_tokens(html, width, dir());
    EXPECT_GT(t.tokens, 10000) << width << " px: the script did not measure the tables";
    std::string broken;
    for (const auto& b : t.broken) broken += b + "\n";
    EXPECT_EQ(broken, "") << width << " px";
  }
}

// Issue 22, item 4: one convention per quantity over every table of the default report.md
// and summary.md: a percentage is a number, a space and "%" (never "+57.56%" beside
// "+57.6 %"); a degradation (lambda against lambda_ideal) always in percent; a deviation
// always in scientific notation. The memo's own words ("59% greater": its Memo column and
// its "59%" quoted elsewhere) stay as printed.
TEST_F(VerifyRun, EveryTableWritesAQuantityOneWay) {
  const std::regex tight_percent("[0-9]%");
  const std::regex percent("[0-9] %");
  const std::regex scientific("^[+−-]?[0-9](\\.[0-9]+)?e[+-][0-9]+$");
  std::string bad;
  long cells = 0;
  for (const std::string& name : {std::string("report.md"), std::string("summary.md")}) {
    std::istringstream in(slurp(dir() / "out" / name));
    std::vector<std::string> header;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("| ", 0) != 0) {
        header.clear();
        continue;
      }
      std::vector<std::string> row;
      for (std::size_t at = 2; at < line.size();) {
        const std::size_t end = line.find(" | ", at);
        row.push_back(line.substr(at, (end == std::string::npos ? line.size() - 2 : end) - at));
        at = end == std::string::npos ? line.size() : end + 3;
      }
      if (header.empty()) {
        header = row;
        continue;
      }
      if (row.front() == "---") continue;
      for (std::size_t c = 0; c < row.size() && c < header.size(); ++c) {
        const std::string& h = header[c];
        std::string v = row[c];
        ++cells;
        // Code (case text, hex words) is not prose; the memo's column quotes the memo.
        if (v.find('`') != std::string::npos || h == "Memo") continue;
        const std::string where = name + ", column '" + h + "': '" + v.substr(0, 80) + "'\n";
        // The memo's printed "59%" (JSC-16238 sec. 2.2, "59% greater"), quoted in statements.
        for (auto at = v.find("59%"); at != std::string::npos; at = v.find("59%", at))
          v.replace(at, 3, "59 %");
        if (std::regex_search(v, tight_percent)) bad += "no space before %: " + where;
        const bool degradation =
            h.find("vs ideal") != std::string::npos || h.find("\\_ideal − 1") != std::string::npos;
        if (degradation && v != "—" && !std::regex_search(v, percent))
          bad += "a degradation not in %: " + where;
        if (h.find("deviation") != std::string::npos && v != "0" && v != "—" &&
            !std::regex_match(v, scientific))
          bad += "a deviation not in scientific notation: " + where;
      }
    }
  }
  EXPECT_GT(cells, 2000);
  EXPECT_EQ(bad, "");
}

// The same convention in the findings' prose (issue 22, item 4): "+1.60 %", never "+1.6%";
// the memo's own "59%" stays as the memo prints it.
TEST_F(VerifyRun, EveryFindingWritesAPercentageWithASpace) {
  const std::regex tight_percent("[0-9]%");
  const auto record = dpcheck::reports::from_results_json(*results_);
  std::string bad;
  for (const auto& f : record.findings) {
    std::string text = f.text;
    for (auto at = text.find("59%"); at != std::string::npos; at = text.find("59%", at))
      text.replace(at, 3, "59 %");
    if (std::regex_search(text, tight_percent)) bad += f.id + ": " + f.text.substr(0, 120) + "\n";
  }
  EXPECT_GE(record.findings.size(), 9u);
  EXPECT_EQ(bad, "");
}

// No gated check passes with a window as wide as the error it judges (issue 20, "done
// when"): for every candidate-gated requirement, the known defect approx_dp fails it in the
// default run, or the requirement does not bear on approx_dp's defect (the stretched end
// points of the LOS test) and a mutant of the catalogue is caught by one of its checks.
TEST_F(VerifyRun, TheKnownDefectFailsEveryGatedRequirementThatBearsOnIt) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  // Requirements approx_dp's defect does not touch, and why.
  const std::map<std::string, std::string> not_its_defect{
      {"R-ALIGN-UNIT",
       "the alignment vector is unitized in approx_dp too: its defect is in "
       "the LOS test's end points, not the aberration correction"},
      {"R-ALIGN-DIR",
       "as R-ALIGN-UNIT: approx_dp's alignment direction error is the "
       "small-angle matrix's own, delta^2/4, which the bound is"},
      {"R-LOS-ERR",
       "judged against each role's own true worst-case bound (approx_dp's is "
       "finding F-2's), so it tests the LOS angle's rounding, not the defect"},
  };
  const auto& reqs = dpcheck::verify::requirements();
  int judged = 0;
  for (const auto& q : reqs) {
    if (q.gate != "candidate") continue;
    const auto row = std::find_if(
        record.requirements.begin(), record.requirements.end(),
        [&](const auto& r) { return r.requirement_id == q.id && r.variant == "approx_dp"; });
    ASSERT_NE(row, record.requirements.end()) << q.id;
    if (not_its_defect.count(q.id) != 0) {
      // Not approx_dp's defect: then a mutant must be caught by one of its checks.
      bool caught = false;
      for (const auto& m : record.mutants)
        for (const auto& p : m.caught_by)
          caught = caught ||
                   (!m.benign && std::find(q.checks.begin(), q.checks.end(), p) != q.checks.end());
      EXPECT_TRUE(caught) << q.id << ": no mutant is caught by its checks ("
                          << not_its_defect.at(q.id) << ")";
      continue;
    }
    ++judged;
    EXPECT_EQ(row->verdict, dpcheck::reports::RequirementResult::Verdict::fail)
        << q.id << ": approx_dp, the known defect, passes it: " << row->measured;
  }
  EXPECT_GE(judged, 6);  // R-LOS-NORM, -COS, -SENS, -CHAIN, -DECIDE, R-SYS-GEOMETRY
}

// Issue 20, item 2: the candidate-gated properties judge each plan in its scalar where they
// resolve their effect. approx_dp in DOUBLE fails them in hfp64 (its delta^2 stretch is far
// above hfp64's rounding); in SCALAR the flight-geometry ones are not resolvable in hfp32 and
// fail nothing; MIXED forms TNB_CL and the test in two scalars, which they do not judge.
TEST_F(VerifyRun, PlanVerdictsCarryThePropertiesJudgedInThePlanScalar) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  auto verdict = [&](const std::string& variant, const std::string& plan) {
    for (const auto& v : record.plans.verdicts)
      if (v.variant == variant && v.plan == plan) return v;
    ADD_FAILURE() << variant << " " << plan << " has no verdict";
    return dpcheck::reports::PlanVerdict{};
  };
  auto names = [](const dpcheck::reports::PlanVerdict& v, const std::string& id) {
    return std::find(v.failing.begin(), v.failing.end(), id) != v.failing.end();
  };
  const auto dbl = verdict("approx_dp", "DOUBLE");
  EXPECT_TRUE(names(dbl, "R-SYS-GEOMETRY")) << dbl.why;
  EXPECT_NE(dbl.why.find("P-GEO-DECIDE-ORACLE fails in hfp64"), std::string::npos) << dbl.why;
  EXPECT_TRUE(names(dbl, "R-LOS-COS")) << dbl.why;
  for (const char* plan : {"SCALAR", "MIXED"}) {
    const auto v = verdict("approx_dp", plan);
    EXPECT_FALSE(names(v, "R-SYS-GEOMETRY")) << plan << ": " << v.why;
  }
  // The fixes pass the same properties in hfp64: the plan's scalar fails no correct variant.
  for (const char* fix : {"exact_dp", "unitized_endpoints", "cross_product"})
    EXPECT_TRUE(verdict(fix, "DOUBLE").passed) << fix << ": " << verdict(fix, "DOUBLE").why;
  // In approx_dp's own plan (SCALAR) the geometry rows say why hfp32 gated nothing.
  for (const auto& r : record.requirements) {
    if (r.requirement_id != "R-SYS-GEOMETRY" || r.variant != "approx_dp") continue;
    EXPECT_NE(r.measured.find("hfp32: not-resolvable"), std::string::npos) << r.measured;
  }
}

// F-7 reads the Monte Carlo's curve in the plan SCALAR: when the curves were relabelled by
// plan (issue 20) it silently fell out of every report. The default run must carry it.
TEST_F(VerifyRun, TheDefaultRunCarriesF7FromThePlanScalar) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  const auto f7 = std::find_if(record.findings.begin(), record.findings.end(),
                               [](const auto& f) { return f.id == "F-7"; });
  ASSERT_NE(f7, record.findings.end());
  EXPECT_NE(f7->text.find("exact_dp in SCALAR (hfp32)"), std::string::npos) << f7->text;
  EXPECT_NE(f7->text.find("the plan MIXED"), std::string::npos) << f7->text;
}

// Issue 20, item 5: the self-check runs in the flight arithmetics too, and its catch and
// false-positive rates are in results.json and the report per arithmetic.
TEST_F(VerifyRun, MutantRatesPerArithmeticAreInTheRecordAndTheReport) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  const std::vector<std::string> arithmetics{"float", "double", "long-double",
                                             "mp50",  "hfp32",  "hfp64"};
  ASSERT_EQ(record.mutant_rates.size(), arithmetics.size());
  for (std::size_t i = 0; i < arithmetics.size(); ++i) {
    const auto& r = record.mutant_rates[i];
    SCOPED_TRACE(r.arithmetic);
    EXPECT_EQ(r.arithmetic, arithmetics[i]);
    EXPECT_GT(r.mutants, 0);
    EXPECT_GT(r.benign, 0);
    EXPECT_EQ(r.mutants_caught, r.mutants);
    EXPECT_EQ(r.benign_caught, 0);
    EXPECT_EQ(r.catch_rate, 1.0);
    EXPECT_EQ(r.false_positive_rate, 0.0);
  }
  auto find = [&](const std::string& name) -> const dpcheck::reports::MutantRun* {
    for (const auto& m : record.mutants)
      if (m.mutant == name) return &m;
    return nullptr;
  };
  const std::vector<std::string> flight{"hfp32", "hfp64"};
  const auto* root = find("mut_flight_root_estimate");
  ASSERT_NE(root, nullptr);
  EXPECT_EQ(root->judged_in, flight);
  EXPECT_EQ(root->caught_in, flight);
  EXPECT_FALSE(root->not_judged_why.empty());
  const auto* ge = find("ok_exact_threshold_ge");
  ASSERT_NE(ge, nullptr);
  EXPECT_TRUE(ge->benign);
  EXPECT_TRUE(ge->caught_in.empty());
  EXPECT_EQ(ge->judged_in, arithmetics);
  EXPECT_NE(results_->find("\"mutant_rates\""), std::string::npos);
  EXPECT_NE(report_->find("| Arithmetic | Mutants caught | Catch rate | Benign caught | "
                          "False-positive rate | Verdict |"),
            std::string::npos);
  EXPECT_NE(report_->find("| hfp32 |"), std::string::npos);
}

// Issue 19, item 4: the sensitivity table has every alternative for every headline number,
// its baseline cells are the numbers the record states elsewhere, and the report shows it
// next to the assumption register.
TEST_F(VerifyRun, TheSensitivityTableHasEveryAlternativeForEveryHeadlineNumber) {
  const auto record = dpcheck::reports::from_results_json(*results_);
  const auto& s = record.sensitivity;
  ASSERT_TRUE(s.ran);
  std::vector<std::string> columns;
  for (const auto& a : s.alternatives)  // the header: the label up to its parenthesis
    columns.push_back(a.assumption + ": " + a.label.substr(0, a.label.find(" (")));
  const std::vector<std::string> ids{
      "A-ADD", "RT-SQRT/RT-UNIT/RT-CROSS", "A-CONST", "A-TNBCL-PREC", "A-NOISE", "A-NOISE"};
  ASSERT_EQ(s.alternatives.size(), ids.size());
  for (std::size_t j = 0; j < ids.size(); ++j) EXPECT_EQ(s.alternatives[j].assumption, ids[j]);
  const std::vector<std::string> production{"approx_dp", "exact_dp", "unitized_endpoints",
                                            "cross_product"};
  std::map<std::string, int> per_quantity;
  for (const auto& row : s.rows) {
    SCOPED_TRACE(row.quantity + " " + row.variant + " " + row.arithmetic);
    ++per_quantity[row.quantity + " " + row.arithmetic];
    EXPECT_NE(std::find(production.begin(), production.end(), row.variant), production.end());
    ASSERT_EQ(row.alternatives.size(), ids.size());
    const bool lambda = row.quantity == "lambda_excess";
    for (std::size_t j = 0; j < ids.size(); ++j) {
      const auto& c = row.alternatives[j];
      // λ at the memo's point has no chain and no noise; hfp64 no emulated long routines.
      const bool applies =
          lambda ? (j == 0 || j == 2 || (j == 1 && row.arithmetic == "hfp32")) : true;
      EXPECT_EQ(c.applicable, applies) << j;
      EXPECT_EQ(c.changes, c.applicable && c.holds != row.baseline.holds) << j;
      if (!lambda) {
        EXPECT_TRUE(c.measured) << j;
      }
    }
    // The baseline is the number stated elsewhere in the record.
    if (lambda) {
      for (const auto& l : record.flight.lambdas)
        if (l.variant == row.variant && l.scalar == row.arithmetic &&
            l.add_policy == "guard-digit") {
          EXPECT_EQ(row.baseline.value, l.excess);
        }
    } else {
      for (const auto& c : record.system.acceptance)
        if (c.variant == row.variant && c.arithmetic == "SCALAR") {
          if (row.quantity == "ratio") {
            EXPECT_EQ(row.baseline.value, c.ratio_to_ideal);
          }
          if (row.quantity == "far") {
            EXPECT_EQ(row.baseline.far_accepted, c.far_excess_trials);
            EXPECT_EQ(row.baseline.far_rejected, c.far_missed_trials);
          }
        }
      // TNB_CL in DOUBLE is the plan MIXED's row, reused.
      for (const auto& c : record.system.acceptance)
        if (c.variant == row.variant && c.arithmetic == "MIXED" && row.quantity == "ratio") {
          EXPECT_EQ(row.alternatives[3].value, c.ratio_to_ideal);
        }
    }
  }
  const std::map<std::string, int> expected{{"lambda_excess hfp32", 4},
                                            {"lambda_excess hfp64", 4},
                                            {"ratio SCALAR", 4},
                                            {"far SCALAR", 4}};
  EXPECT_EQ(per_quantity, expected);
  // The report: the table after the register, one column per alternative.
  const auto reg = report_->find("Assumption register");
  const auto table = report_->find("### Sensitivity");
  ASSERT_NE(reg, std::string::npos);
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(reg, table);
  const auto header = report_->find("| Number | Baseline |", table);
  ASSERT_NE(header, std::string::npos);
  const std::string line = report_->substr(header, report_->find('\n', header) - header);
  for (const auto& c : columns)
    EXPECT_NE(line.find(dpcheck::reports::md_cell(c)), std::string::npos) << c << " in " << line;
}
