// The candidate gate on the two lists of mutants/: every benign candidate (a correct
// re-implementation) passes it, every mutant fails it. Running `dpcheck verify --candidate`
// end to end for each of 40 candidates would cost ~40 min of CPU, so each is gated by
// verify::gate_candidate: the checks behind the candidate-gated requirements alone, for
// that candidate alone, through the functions run_verify uses, on the same domains. The
// first tests pin that this is the gate of a full run: equal rows for the same
// configuration, and the CLI path for one candidate of each list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mutants/registry.hpp"
#include "narrative/figure_style.hpp"
#include "reports/json_writer.hpp"
#include "tests/verify/whole_run.hpp"
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/requirements.hpp"
#include "verify/run_plans.hpp"
#include "verify/run_verify.hpp"

namespace dv = dpcheck::verify;
namespace dm = dpcheck::mutants;
using Verdict = dpcheck::reports::RequirementResult::Verdict;

namespace {

// 200 cases per (property, scalar) and comparison pairs, the mutant self-check's count:
// every catch of the mutant table needs at most 8 (tests/mutants). The evidence run is
// DPCHECK_GATE_CASES=1000 (the gate's default) or more.
int gate_cases() {
  if (const char* n = std::getenv("DPCHECK_GATE_CASES")) return std::atoi(n);
  return 200;
}

dv::Config config() {
  dv::Config c = dv::default_config();
  c.cases = gate_cases();
  return c;
}

// Benign rewrites and mutants are gated in DOUBLE, the plan in which every production fix
// they copy passes: in SCALAR a rewrite of exact_dp fails as exact_dp does (R-LOS-CHAIN), and
// a mutant of it would fail whether or not its mutation were seen.
dv::CandidateGate gate(const std::string& name, const std::string& plan = "DOUBLE") {
  const dpcheck::variants::Entry* e = dv::find_candidate(name);
  EXPECT_NE(e, nullptr) << name;
  std::ostringstream sink;
  dv::Progress quiet(sink, dv::Progress::Mode::quiet);
  dv::Config c = config();
  c.plan = plan;
  return dv::gate_candidate(c, *e, quiet);
}

std::string failures(const dv::CandidateGate& g) {
  std::string s;
  for (const auto& r : g.rows)
    if (r.verdict != Verdict::pass) s += r.requirement_id + ": " + r.detail + "\n";
  return s;
}

std::vector<std::string> names(const dpcheck::variants::Registry& reg) {
  std::vector<std::string> out;
  for (const auto& e : reg.entries()) out.emplace_back(e.name);
  return out;
}

/// Whether the catalogue judges the candidate in hfp64 (the DOUBLE plan's scalar).
bool judged_in_hfp64(const std::string& name) {
  const auto& s = dm::judged_in(name).scalars;
  return std::find(s.begin(), s.end(), dpcheck::properties::Scalar::h64) != s.end();
}

/// The benign candidates gated in DOUBLE: those the catalogue judges in hfp64.
std::vector<std::string> benign_in_double() {
  std::vector<std::string> out;
  for (const auto& n : names(dm::benign_registry()))
    if (judged_in_hfp64(n)) out.push_back(n);
  return out;
}

}  // namespace

// The fixture and its record type stand outside the anonymous namespace: the TEST_F classes
// derive from the fixture, and in the unity batch (where this file is an included one) GCC
// warns of a base or member type with internal linkage.
struct CliRun {
  int status;
  std::string out;
  std::string results_json;
};

namespace {

// `dpcheck verify --candidate NAME` at 40 cases, as tests/verify/test_verify_run.cpp runs it.
constexpr int kCliCases = 40;

// The report directory goes with the scratch directory once results.json is read back.
CliRun verify_cli(const std::string& candidate) {
  const dpcheck::testing_support::Scratch s("gate-" + candidate);
  const auto r = dpcheck::testing_support::run_verify(
      {"--candidate", candidate, "--out", (s.dir / "out").string()}, std::to_string(kCliCases));
  return {r.status, r.out + r.err, dpcheck::testing_support::slurp(s.dir / "out" / "results.json")};
}

}  // namespace

class CandidateCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    // A benign rewrite of the change that passes in its plan (SCALAR): the cross product.
    ok_ = new CliRun(verify_cli("ok_cross_by_hand"));
    bad_ = new CliRun(verify_cli("mut_guard_cos_0_9"));
  }
  static void TearDownTestSuite() {
    delete ok_;
    delete bad_;
  }
  static CliRun* ok_;
  static CliRun* bad_;
};
CliRun* CandidateCli::ok_ = nullptr;
CliRun* CandidateCli::bad_ = nullptr;

TEST_F(CandidateCli, SelectsTestCandidatesAndNamesTheDomainOfAFailure) {
  EXPECT_EQ(ok_->status, 0) << ok_->out;
  EXPECT_NE(ok_->out.find("PASS   candidate: ok_cross_by_hand"), std::string::npos) << ok_->out;
  EXPECT_EQ(bad_->status, 1) << bad_->out;
  EXPECT_NE(bad_->out.find("R-LOS-DECIDE (judged on TOL12 in [0.5, 1); separation in [0, pi] "
                           "rad; |delta| <= 0.01 rad; scalars float, double, long-double, mp50)"),
            std::string::npos)
      << bad_->out;
  EXPECT_NE(bad_->out.find("PASS   self-check"), std::string::npos) << bad_->out;
}

TEST_F(CandidateCli, GateCandidateEqualsTheGateOfTheFullRun) {
  for (const CliRun* run : {ok_, bad_}) {
    const auto record = dpcheck::reports::from_results_json(run->results_json);
    dv::Config c = config();
    c.cases = kCliCases;
    std::ostringstream sink;
    dv::Progress quiet(sink, dv::Progress::Mode::quiet);
    const auto alone = dv::gate_candidate(c, *dv::find_candidate(record.candidate), quiet);
    std::vector<dpcheck::reports::RequirementResult> full;
    for (const auto& r : record.requirements)
      if (r.variant == record.candidate && r.gating) full.push_back(r);
    ASSERT_EQ(full.size(), alone.rows.size()) << record.candidate;
    for (std::size_t i = 0; i < full.size(); ++i) {
      EXPECT_EQ(full[i].requirement_id, alone.rows[i].requirement_id);
      EXPECT_EQ(full[i].verdict, alone.rows[i].verdict) << full[i].requirement_id;
      EXPECT_EQ(full[i].measured, alone.rows[i].measured) << full[i].requirement_id;
      EXPECT_EQ(full[i].detail, alone.rows[i].detail) << full[i].requirement_id;
    }
    ASSERT_EQ(record.gates.size(), 2u);
    EXPECT_EQ(record.gates[1].passed, alone.gate.passed) << record.candidate;
    EXPECT_EQ(record.gates[1].detail, alone.gate.detail) << record.candidate;
  }
}

TEST(CandidateGate, ATestCandidateJoinsOnlyTheRunThatGatesIt) {
  const auto names_of = [](const dpcheck::variants::Registry& reg) {
    std::vector<std::string> out;
    for (const auto& e : reg.entries()) out.emplace_back(e.name);
    return out;
  };
  const auto production = names_of(dpcheck::variants::registry());
  EXPECT_EQ(names_of(dv::run_registry("exact_dp")), production);
  auto with = production;
  with.push_back("ok_exact_versine");
  EXPECT_EQ(names_of(dv::run_registry("ok_exact_versine")), with);
  EXPECT_EQ(dpcheck::variants::registry().find("ok_exact_versine"), nullptr);
  EXPECT_EQ(dv::find_candidate("no_such_variant"), nullptr);
}

class BenignPassesTheGate : public testing::TestWithParam<std::string> {};

TEST_P(BenignPassesTheGate, EveryCandidateRequirementMet) {
  const auto g = gate(GetParam());
  EXPECT_TRUE(g.gate.passed) << g.gate.detail << "\n" << failures(g);
  EXPECT_FALSE(g.rows.empty());
}

INSTANTIATE_TEST_SUITE_P(Benign, BenignPassesTheGate, testing::ValuesIn(benign_in_double()),
                         [](const auto& info) { return info.param; });

// A rewrite benign in every arithmetic but hfp64 (ok_exact_cos_from_sin: CDP from the square
// root, which in DOUBLE is DSQRT as coded, 34 fraction bits: RT-DSQRT) fails the DOUBLE gate,
// and every failing row names hfp64: the catalogue's reason, seen by the gate.
TEST(CandidateGate, BenignButNotInHfp64FailsTheDoubleGateInHfp64Only) {
  int seen = 0;
  for (const auto& n : names(dm::benign_registry())) {
    if (judged_in_hfp64(n)) continue;
    ++seen;
    const auto g = gate(n);
    EXPECT_FALSE(g.gate.passed) << n;
    for (const auto& r : g.rows) {
      if (r.verdict != Verdict::pass) {
        EXPECT_NE(r.detail.find("hfp64: "), std::string::npos) << n << " " << r.requirement_id;
      }
    }
  }
  EXPECT_EQ(seen, 1);
}

class MutantFailsTheGate : public testing::TestWithParam<std::string> {};

// Whether some candidate-gated requirement judges in an arithmetic the mutant is meant to be
// harmful in: a scalar its domain gates in, or the scalar of the plan the gate runs in
// (DOUBLE: hfp64), where every candidate-gated property gates when it resolves its effect
// (issue 20, item 2). The flight-only mutants (mutants/flight_mutants.hpp) are the
// production code in IEEE and mp50 and wrong in hfp32 and hfp64: the plan is where the gate
// sees them.
bool gate_judges_where_harmful(const std::string& name, const std::string& plan = "DOUBLE") {
  const dv::Plan* p = dv::find_plan(plan);
  for (const auto s : dm::judged_in(name).scalars) {
    if (p != nullptr && s == p->los) return true;
    for (const auto& r : dv::requirements())
      if (r.gate == "candidate" && r.domain && r.domain->gates_in(s)) return true;
  }
  return false;
}

TEST_P(MutantFailsTheGate, SomeCandidateRequirementFails) {
  if (!gate_judges_where_harmful(GetParam()))
    GTEST_SKIP() << GetParam() << " is wrong only in arithmetics neither the candidate "
                 << "requirements nor the plan DOUBLE judge in";
  const auto g = gate(GetParam());
  EXPECT_FALSE(g.gate.passed) << GetParam() << " passes the candidate gate";
  EXPECT_NE(g.gate.detail.find("judged on TOL12 in ["), std::string::npos) << g.gate.detail;
}

INSTANTIATE_TEST_SUITE_P(Mutants, MutantFailsTheGate, testing::ValuesIn(names(dm::registry())),
                         [](const auto& info) { return info.param; });

// The flight-only mutants pass every IEEE type (they are the production code there): before
// the properties gated in the plan's scalar, the candidate gate passed them. In DOUBLE they
// fail a property-based requirement in hfp64, and in SCALAR in hfp32 (where their effect is
// resolvable), with the plan named on the gate line.
TEST(CandidateGate, AFlightOnlyMutantFailsAPropertyRequirementInThePlanScalar) {
  for (const std::string plan : {"DOUBLE", "SCALAR"}) {
    const auto g = gate("mut_flight_root_estimate", plan);
    EXPECT_FALSE(g.gate.passed) << plan << ": " << g.gate.detail;
    const std::string scalar = plan == "DOUBLE" ? "hfp64" : "hfp32";
    bool property_row = false;
    for (const auto& r : g.rows)
      if (r.requirement_id == "R-ALIGN-UNIT" && r.verdict != Verdict::pass) {
        property_row = true;
        EXPECT_NE(r.measured.find(scalar + ": failed"), std::string::npos) << r.measured;
        EXPECT_NE(r.measured.find("(gated: the plan " + plan + "'s scalar)"), std::string::npos)
            << r.measured;
      }
    EXPECT_TRUE(property_row) << plan << "\n" << failures(g);
    EXPECT_NE(g.gate.detail.find("in the plan " + plan + ": "), std::string::npos) << g.gate.detail;
    EXPECT_NE(g.gate.detail.find("P-NORM-UNIT fails in " + scalar), std::string::npos)
        << g.gate.detail;
  }
}

// ---- a candidate whose measurements are not finite (issue 18, item 5) ----------------
// Its λ cannot be measured: the gate fails on that, with the evidence in every report, and
// the run exits 1. Exit 2 is bad usage, bad input or a harness fault, never the candidate.

namespace {

namespace vb = dpcheck::variants::blocks;

/// A cross-product test with its comparison turned round and no U·V > 0 guard: a parallel
/// pair is rejected and a perpendicular one accepted, so no λ exists anywhere (Figure 3,
/// Figure 4, LAMBDA-MEASURED). It joins the production registry only inside one test.
struct InvertedCrossTest : vb::CrossProductTest {
  template <class T>
  static bool accepts(const dpcheck::variants::Vec3<T>& u, const dpcheck::variants::Vec3<T>& v,
                      const dpcheck::variants::Thresholds<T>& th) {
    return los_value(u, v) > th.sin_tol;
  }
};
struct LambdaNotMeasurable
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, InvertedCrossTest> {
  static constexpr std::string_view name = "test_lambda_nan";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary = "cross_product accepting |UxV| > sin_tol";
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The evidence LAMBDA-MEASURABLE gives for a variant not measurable at outer roll 0.
constexpr const char* kNotMeasurable =
    "not measurable: lambda is NaN at outer roll 0 deg, tracker -Y";

}  // namespace

TEST(CandidateNotMeasurable, FailsTheGateWithTheEvidenceInEveryReport) {
  const dpcheck::testing_support::Scratch s("gate-not-measurable");
  const auto out = s.dir / "out";
  const auto r = dpcheck::testing_support::run_verify(
      {"--candidate", "mut_cross_no_guard", "--jobs", "1", "--out", out.string()}, "20");
  ASSERT_EQ(r.status, 1) << r.out << r.err;
  // The gate's line names the reason first: a CI log shows it without opening the report.
  EXPECT_TRUE(contains(r.out,
                       "FAIL   candidate: mut_cross_no_guard: failed: R-LOS-SENS (not "
                       "measurable; judged on TOL12 in [0.5, 1);"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "PASS   self-check")) << r.out;

  // results.json is JSON (no bare NaN: the writer spells non-finite numbers as strings) and
  // loads back; the candidate's R-LOS-SENS row fails and names why.
  const std::string json = dpcheck::testing_support::slurp(out / "results.json");
  ASSERT_TRUE(nlohmann::json::accept(json));
  const auto record = dpcheck::reports::from_results_json(json);
  bool found = false;
  for (const auto& q : record.requirements) {
    if (q.variant != "mut_cross_no_guard" || q.requirement_id != "R-LOS-SENS") continue;
    found = true;
    EXPECT_EQ(q.verdict, Verdict::fail);
    EXPECT_TRUE(q.gating);
    EXPECT_TRUE(contains(q.detail, std::string("LAMBDA-MEASURABLE: ") + kNotMeasurable))
        << q.detail;
    EXPECT_TRUE(contains(q.measured, "not measurable at 73 of 73 points of tracker -Y"))
        << q.measured;
  }
  EXPECT_TRUE(found);
  for (const char* file : {"report.md", "report.html", "junit.xml"})
    EXPECT_TRUE(contains(dpcheck::testing_support::slurp(out / file), kNotMeasurable)) << file;
  EXPECT_TRUE(contains(dpcheck::testing_support::slurp(out / "summary.md"),
                       "R-LOS-SENS (not measurable; judged on"));
  // Figure 4 omits the points and says so; the other variants' curves are all there.
  const std::string fig4 = dpcheck::testing_support::slurp(out / "figures" / "figure-4.svg");
  EXPECT_TRUE(contains(fig4, "mut_cross_no_guard -Y (not measurable at 73 of 73 points,")) << fig4;
  EXPECT_TRUE(contains(dpcheck::testing_support::slurp(out / "report.md"),
                       "146 points omitted where a variant's lambda is not measurable"));
  EXPECT_FALSE(contains(fig4, "approx_dp -Y (not measurable")) << fig4;
}

TEST(CandidateNotMeasurable, AVariantWithoutLambdaInTheRegistryDoesNotBreakOtherRuns) {
  // Figures 3 and 4 plot every registered variant: one whose λ is NaN must leave a run that
  // gates another candidate to its verdict (here: pass), not exit 2.
  const dpcheck::variants::Registry saved = dpcheck::variants::registry();
  dpcheck::variants::registry().add(990, dpcheck::variants::make_entry<LambdaNotMeasurable>());
  const dpcheck::testing_support::Scratch s("registry-not-measurable");
  const auto out = s.dir / "out";
  const auto r = dpcheck::testing_support::run_verify(
      {"--candidate", "cross_product", "--jobs", "1", "--out", out.string()}, "20");
  dpcheck::variants::registry() = saved;
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const auto record =
      dpcheck::reports::from_results_json(dpcheck::testing_support::slurp(out / "results.json"));
  bool measured = false, measurable = false;
  for (const auto& q : record.requirements)
    if (q.variant == "test_lambda_nan" && q.requirement_id == "R-LOS-SENS") {
      EXPECT_FALSE(q.gating);  // reported, not gated: it is not the candidate
      measured = contains(q.detail, "LAMBDA-MEASURED: float: not measurable: bracket does not");
      measurable = contains(q.detail, kNotMeasurable);
    }
  EXPECT_TRUE(measured && measurable);
  const std::string fig3 = dpcheck::testing_support::slurp(out / "figures" / "figure-3.svg");
  EXPECT_TRUE(contains(fig3, "test_lambda_nan (not measurable at")) << fig3;
  const std::string fig4 = dpcheck::testing_support::slurp(out / "figures" / "figure-4.svg");
  EXPECT_TRUE(contains(fig4, "test_lambda_nan -Y (not measurable at 73 of 73 points,")) << fig4;
}

TEST(CandidateNotMeasurable, FiguresOmitNonFinitePointsAndSaySo) {
  dpcheck::reports::Series s{"v -Y", false, {{0, 1}, {5, std::nan("")}, {10, 2}, {15, INFINITY}}};
  EXPECT_EQ(dpcheck::narrative::omit_unmeasurable(s), 2u);
  EXPECT_EQ(s.points, (std::vector<std::pair<double, double>>{{0, 1}, {10, 2}}));
  EXPECT_EQ(s.label, "v -Y (not measurable at 2 of 4 points, omitted)");
  dpcheck::reports::Series all{"w", false, {{0, 1}}};
  EXPECT_EQ(dpcheck::narrative::omit_unmeasurable(all), 0u);
  EXPECT_EQ(all.label, "w");
}

// ---- a candidate whose flight arithmetic traps (issue 18) -----------------------------
// The AP-101 signals an exponent overflow as a program interrupt (flight::ExponentOverflow):
// a change request that scales its test by 10^40 twice overflows in hfp32 and hfp64 on every
// pair. That is the candidate's defect: the gate fails it (exit 1) with the interrupt named,
// never exit 2 ("internal error"), and the self-check is not touched.
namespace {

struct OverflowingTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const dpcheck::variants::Vec3<T>& u, const dpcheck::variants::Vec3<T>& v,
                      const dpcheck::variants::Thresholds<T>& th) {
    const T big(1e40);
    return los_value(u, v) * big * big > th.tol12 * big * big;
  }
};
struct OverflowsInFlight : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, OverflowingTest> {
  static constexpr std::string_view name = "test_hfp_overflow";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp scaling its test by 10^80";
};

}  // namespace

TEST(CandidateTraps, AnOverflowInTheFlightArithmeticFailsTheGateNotTheHarness) {
  const dpcheck::variants::Registry saved = dpcheck::variants::registry();
  dpcheck::variants::registry().add(991, dpcheck::variants::make_entry<OverflowsInFlight>());
  const dpcheck::testing_support::Scratch s("gate-hfp-overflow");
  const auto out = s.dir / "out";
  const auto r = dpcheck::testing_support::run_verify(
      {"--candidate", "test_hfp_overflow", "--jobs", "1", "--out", out.string()}, "20");
  dpcheck::variants::registry() = saved;
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_FALSE(contains(r.err, "internal error")) << r.err;
  EXPECT_TRUE(contains(r.out, "FAIL   candidate: test_hfp_overflow")) << r.out;
  EXPECT_TRUE(contains(r.out, "PASS   self-check")) << r.out;
  EXPECT_TRUE(contains(r.out, "R-LOS-SENS (not measurable")) << r.out;
  // The evidence names the interrupt where λ could not be measured.
  EXPECT_TRUE(contains(dpcheck::testing_support::slurp(out / "results.json"),
                       "the AP-101 takes a program interrupt: Hfp: exponent overflow"));
  // The variant comparison says how many of its pairs were interrupted, and judges the rest.
  const auto record =
      dpcheck::reports::from_results_json(dpcheck::testing_support::slurp(out / "results.json"));
  int interrupted = 0, in_ieee = 0;
  for (const auto& a : record.accuracy) {
    if (a.variant != "test_hfp_overflow") continue;
    if (a.scalar == "hfp32" || a.scalar == "hfp64")
      interrupted += a.interrupted;
    else
      in_ieee += a.interrupted;
  }
  EXPECT_GT(interrupted, 0);
  EXPECT_EQ(in_ieee, 0);  // IEEE arithmetic takes no program interrupt
  const std::string md = dpcheck::testing_support::slurp(out / "report.md");
  EXPECT_TRUE(contains(md, " interrupted)"));
  // The debris Monte Carlo counts the trials its test was interrupted on, in the flight
  // arithmetic only, among the rejects; the plan verdict fails R-LOS-CHAIN on them.
  std::uint64_t mc_flight = 0, mc_ieee = 0, mc_trials = record.system.trials;
  for (const auto& a : record.system.acceptance) {
    if (a.variant != "test_hfp_overflow") continue;
    (a.arithmetic == "double" ? mc_ieee : mc_flight) += a.interrupted_trials;
    if (a.arithmetic != "double") {
      EXPECT_EQ(a.interrupted_trials, mc_trials) << a.arithmetic;  // it overflows on every pair
      EXPECT_EQ(a.debris_fraction, 0) << a.arithmetic;
    }
  }
  EXPECT_GT(mc_trials, 0u);
  EXPECT_GT(mc_flight, 0u);
  EXPECT_EQ(mc_ieee, 0u);
  std::uint64_t counted = 0;
  for (const auto n : record.system.counts.interrupted) counted += n;
  EXPECT_EQ(counted, mc_flight);  // the raw counts a shard carries hold them too
  bool plan_says = false;
  for (const auto& v : record.plans.verdicts)
    if (v.variant == "test_hfp_overflow" && v.interrupted_trials > 0)
      plan_says = !v.passed && contains(v.why, "program interrupt in the LOS test");
  EXPECT_TRUE(plan_says);
  EXPECT_TRUE(contains(md, "trials interrupted)")) << "the debris table names them";
}
