// The sensitivity table (issue 19, item 4): the verdicts of its cells, a flipped verdict's
// mark in the report and the summary, the findings' "Holds only if" computed from its rows,
// and the Monte Carlo under an alternative differing from the baseline where it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "analysis/monte_carlo.hpp"
#include "flight/hfp.hpp"
#include "narrative/findings.hpp"
#include "properties/sensitivity.hpp"
#include "reports/report_text.hpp"
#include "reports/sensitivity_text.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/evidence.hpp"
#include "verify/run_plans.hpp"
#include "verify/sensitivity.hpp"
#include "verify/system.hpp"

namespace sensitivity_test {

using dpcheck::reports::Finding;
using dpcheck::reports::RunRecord;
using dpcheck::reports::SensitivityCell;
using dpcheck::reports::SensitivityRow;
using dpcheck::reports::SensitivitySection;

SensitivityCell s_cell(double value, double se, bool holds, bool changes = false) {
  SensitivityCell c;
  c.applicable = c.measured = true;
  c.value = value;
  c.se = se;
  c.holds = holds;
  c.changes = changes;
  return c;
}

/// The register's two alternatives a finding can hinge on, and one row per finding: the
/// wide add brings fix_u's lambda in hfp32 within one step (F-6's claim) and the tolerance,
/// TNB_CL in DOUBLE fix_a's ratio within 4 se (F-7's claim) and the tolerance.
SensitivitySection flipped() {
  SensitivitySection s;
  s.ran = true;
  s.baseline = "guard-digit add, TNB_CL in SCALAR";
  s.tolerance = 0.057;
  s.ratio_sigmas = 2;
  s.alternatives = {{"A-ADD", "wide add", "the add keeps a guard digit (A-ADD)"},
                    {"A-TNBCL-PREC", "TNB_CL formed in DOUBLE (the plan MIXED)",
                     "TNB_CL is formed in SCALAR (A-TNBCL-PREC)"}};
  s.rows = {SensitivityRow{"lambda_excess",
                           "fix_u",
                           "hfp32",
                           {},
                           s_cell(0.09, 0, false),
                           {s_cell(0.005, 0, true, true), SensitivityCell{}}},
            SensitivityRow{"ratio",
                           "fix_a",
                           "SCALAR",
                           {},
                           s_cell(0.8086, 0.001, false),
                           {s_cell(0.81, 0.001, false), s_cell(0.99, 0.005, true, true)}}};
  return s;
}

const Finding* finding_named(const std::vector<Finding>& fs, const std::string& id) {
  const auto it = std::find_if(fs.begin(), fs.end(), [&](const Finding& f) { return f.id == id; });
  return it == fs.end() ? nullptr : &*it;
}

dpcheck::reports::SystemAcceptance s_row(const std::string& v, const std::string& a, double ratio,
                                         double se, double missed) {
  dpcheck::reports::SystemAcceptance c;
  c.variant = v;
  c.arithmetic = a;
  c.rate50_deg_s = 0.04 * ratio;
  c.ratio_to_ideal = ratio;
  c.ratio_se = se;
  c.missed_fraction = missed;
  return c;
}

/// A record with F-6 (fix_u's lambda in hfp32 beyond one step) and F-7 (fix_a rejecting
/// star passes in SCALAR) and the given sensitivity section.
RunRecord with_findings(const SensitivitySection& s) {
  RunRecord r;
  r.flight.cosine_step_fraction = 0.0114;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.guard-digit"] = 0.09;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.wide"] = 0.005;
  r.system.trials = 1000000;
  r.system.acceptance = {s_row("ideal", "oracle", 1, 0, 0), s_row("fix_a", "double", 1, 0.0012, 0),
                         s_row("fix_a", "SCALAR", 0.8086, 0.001, 0.046)};
  r.sensitivity = s;
  // The F-6 row is about unitized_endpoints (the variant F-6 names).
  for (auto& q : r.sensitivity.rows)
    if (q.variant == "fix_u") q.variant = "unitized_endpoints";
  return r;
}

}  // namespace sensitivity_test

using namespace sensitivity_test;

// Each verdict against a known-bad input: a number just outside its tolerance fails.
TEST(Sensitivity, VerdictsFailJustOutsideTheirTolerances) {
  using dpcheck::verify::far_holds;
  using dpcheck::verify::lambda_holds;
  using dpcheck::verify::ratio_holds;
  EXPECT_TRUE(lambda_holds(s_cell(-0.05, 0, false), 0.057));
  EXPECT_FALSE(lambda_holds(s_cell(0.0571, 0, false), 0.057));
  SensitivityCell nan = s_cell(0, 0, false);
  nan.measured = false;
  EXPECT_FALSE(lambda_holds(nan, 0.057));
  // 2 se beyond the tolerance: 1 - 0.057 - 2 * 0.01 = 0.923.
  EXPECT_TRUE(ratio_holds(s_cell(0.9231, 0.01, false), 0.057));
  EXPECT_FALSE(ratio_holds(s_cell(0.9229, 0.01, false), 0.057));
  EXPECT_FALSE(ratio_holds(nan, 0.057));
  SensitivityCell far = s_cell(0, 0, false);
  EXPECT_TRUE(far_holds(far));
  far.far_rejected = 1;
  EXPECT_FALSE(far_holds(far));
}

// "Holds only if" comes from the rows: the flipped alternative's condition, nothing when no
// alternative flips the finding's rows.
TEST(Sensitivity, AFlippedVerdictGivesTheFindingsHoldsOnlyIfAndTheReportsMark) {
  const RunRecord r = with_findings(flipped());
  const auto fs = dpcheck::narrative::write_findings(r);
  const Finding* f6 = finding_named(fs, "F-6");
  const Finding* f7 = finding_named(fs, "F-7");
  ASSERT_NE(f6, nullptr);
  ASSERT_NE(f7, nullptr);
  EXPECT_EQ(f6->text.rfind("Holds only if the add keeps a guard digit (A-ADD)", 0), 0u) << f6->text;
  EXPECT_NE(f6->text.find("with wide add: unitized_endpoints lambda +0.5 %)"), std::string::npos)
      << f6->text;
  EXPECT_EQ(f7->text.rfind("Holds only if TNB_CL is formed in SCALAR (A-TNBCL-PREC)", 0), 0u)
      << f7->text;
  EXPECT_EQ(f7->text.find("A-ADD)"), std::string::npos) << f7->text;  // fix_a's ratio: no flip

  const std::string md = dpcheck::reports::to_markdown(r);
  EXPECT_NE(md.find("### Sensitivity"), std::string::npos);
  EXPECT_NE(md.find("changes: 0.9900 ± 0.005 holds"), std::string::npos);
  EXPECT_NE(md.find("changes: +0.500 % holds"), std::string::npos);
  const std::string summary = dpcheck::reports::to_summary_markdown(r);
  EXPECT_NE(summary.find("Some conclusions change under an alternative"), std::string::npos);
  const std::string sentence = dpcheck::reports::sensitivity_changes(r.sensitivity);
  EXPECT_NE(sentence.find("TNB_CL formed in DOUBLE (the plan MIXED) (A-TNBCL-PREC): 50 % rate / "
                          "ideal test's, fix_a, SCALAR fails → holds"),
            std::string::npos)
      << sentence;
  EXPECT_NE(sentence.find("wide add (A-ADD)"), std::string::npos) << sentence;

  // No flip: no "Holds only if" but "holds under every alternative", no mark, no sentence.
  SensitivitySection none = flipped();
  for (auto& q : none.rows)
    for (auto& c : q.alternatives)
      if (c.applicable) c = q.baseline;
  const RunRecord n = with_findings(none);
  const auto nf = dpcheck::narrative::write_findings(n);
  for (const auto& f : nf)
    EXPECT_EQ(f.text.find("Holds only if"), std::string::npos) << f.id << ": " << f.text;
  EXPECT_NE(finding_named(nf, "F-6")->text.find("It holds under every alternative the "
                                                "Sensitivity table computes for these numbers "
                                                "(A-ADD wide add: unitized_endpoints lambda +9 %)"),
            std::string::npos)
      << finding_named(nf, "F-6")->text;
  EXPECT_NE(finding_named(nf, "F-7")->text.find(
                "A-TNBCL-PREC TNB_CL formed in DOUBLE (the plan MIXED): fix_a 50 % rate ratio "
                "0.8086 ± 0.001)"),
            std::string::npos)
      << finding_named(nf, "F-7")->text;
  // A verdict that flips against the finding's claim (the ratio even lower) is no "only if".
  SensitivitySection lower = none;
  lower.rows[1].alternatives[1] = s_cell(0.5, 0.01, false);
  for (const auto& f : dpcheck::narrative::write_findings(with_findings(lower)))
    EXPECT_EQ(f.text.find("Holds only if"), std::string::npos) << f.id << ": " << f.text;
  EXPECT_EQ(dpcheck::reports::to_markdown(n).find("changes: "), std::string::npos);
  EXPECT_EQ(dpcheck::reports::to_summary_markdown(n).find("Some conclusions change"),
            std::string::npos);
}

// The Monte Carlo runs each alternative as data: on the same trials, the routines idealized,
// the wide add and the constants rounded each change some production variant's decisions in
// SCALAR; constants rounded also moves lambda in hfp32 at the memo's point.
TEST(Sensitivity, TheMonteCarloUnderAnAlternativeDiffersFromTheBaselineWhereItShould) {
  dpcheck::verify::Config config = dpcheck::verify::default_config();
  config.system.trials = 20000;
  const auto& reg = dpcheck::variants::registry();
  const auto runs = dpcheck::verify::sensitivity_monte_carlo(config, reg);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1].mc.sigma_arcsec, runs[0].mc.sigma_arcsec / 2);
  EXPECT_EQ(runs[2].mc.sigma_arcsec, runs[0].mc.sigma_arcsec * 2);
  const auto base_mc = dpcheck::verify::monte_carlo_config(config, reg);
  const auto base = dpcheck::analysis::run_trials(base_mc, 0, config.system.trials);
  const auto alt = dpcheck::analysis::run_trials(runs[0].mc, 0, config.system.trials);
  // The same draws: the same ideal decisions.
  EXPECT_EQ(base.ideal, alt.ideal);
  int scalar = -1;
  for (std::size_t a = 0; a < base_mc.arithmetics.size(); ++a)
    if (base_mc.arithmetics[a].label == "SCALAR") scalar = static_cast<int>(a);
  ASSERT_GE(scalar, 0);
  auto accepted = [](const dpcheck::analysis::McCounts& c, int a, int v) {
    std::int64_t n = 0;
    for (int k = 0; k < c.cells(); ++k) n += c.accepted[c.cell_at(a, v, k)];
    return n;
  };
  std::map<std::string, int> differing;
  for (std::size_t a = 0; a < runs[0].mc.arithmetics.size(); ++a)
    for (int v = 0; v < alt.variants; ++v)
      if (accepted(alt, static_cast<int>(a), v) != accepted(base, scalar, v))
        ++differing[runs[0].mc.arithmetics[a].label];
  EXPECT_GT(differing["SCALAR-RT-IDEALIZED"], 0);
  EXPECT_GT(differing["SCALAR-WIDE"], 0);
  // TOL12 rounded is one step above truncated: the default run's exact_dp ratio moves from
  // 0.81 to 0.88 with it.
  EXPECT_GT(differing["SCALAR-CONST-ROUNDED"], 0);
  // The baseline policy run as an alternative's arithmetic would give SCALAR's counts exactly
  // (the policy is the arithmetic's data, not the thread's).
  {
    auto same = base_mc;
    same.arithmetics = {base_mc.arithmetics[static_cast<std::size_t>(scalar)]};
    dpcheck::flight::Policy odd;
    odd.add = dpcheck::flight::AddPolicy::wide;
    odd.sqrt = dpcheck::flight::SqrtModel::exact_truncated;
    const dpcheck::flight::PolicyScope scope(odd);
    const auto c = dpcheck::analysis::run_trials(same, 0, config.system.trials);
    for (int v = 0; v < c.variants; ++v) EXPECT_EQ(accepted(c, 0, v), accepted(base, scalar, v));
  }

  // Constants rounded: λ in hfp32 at the memo's point moves.
  const dpcheck::verify::TolCaseConfig sts1{
      "STS-1", dpcheck::verify::kMemoLambdaIdeal, std::nullopt, false, "", "inner_product"};
  const auto memo =
      dpcheck::verify::memo_at(dpcheck::verify::kMemoDelta, sts1, dpcheck::verify::kMemoInterval);
  int moved = 0;
  for (const auto& e : reg.entries()) {
    auto lambda = [&](dpcheck::flight::ConstantPolicy c) {
      const dpcheck::flight::PolicyScope scope({dpcheck::flight::AddPolicy::guard_digit, c});
      return dpcheck::properties::measure_lambda<dpcheck::variants::hfp32>(
                 e, dpcheck::verify::kMemoDelta, memo.tol12.decimal, dpcheck::verify::kMemoInterval)
          .lambda_deg_s_value;
    };
    if (lambda(dpcheck::flight::ConstantPolicy::round) !=
        lambda(dpcheck::flight::ConstantPolicy::truncate))
      ++moved;
  }
  EXPECT_GT(moved, 0);
}
