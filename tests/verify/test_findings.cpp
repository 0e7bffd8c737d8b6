// Finding F-6 says what it rests on: the HAL/S run-time routines as coded, with the figure
// the idealized square root and UNIT give beside it.
#include <gtest/gtest.h>

#include <algorithm>

#include "narrative/findings.hpp"
#include "reports/report_text.hpp"
#include "reports/summary_document.hpp"

namespace {

using dpcheck::reports::Finding;
using dpcheck::reports::RunRecord;

const Finding* finding_by_id(const std::vector<Finding>& fs, const std::string& id) {
  const auto it = std::find_if(fs.begin(), fs.end(), [&](const Finding& f) { return f.id == id; });
  return it == fs.end() ? nullptr : &*it;
}

RunRecord f6_record() {
  RunRecord r;
  r.flight.cosine_step_fraction = 0.0114;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.guard-digit"] = 0.01597;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.wide"] = 0.01146;
  r.metrics["lambda_excess.unitized_endpoints.double"] = 3e-11;
  return r;
}

TEST(Findings, F6StatesTheRoutinesAsCodedAndTheIdealizedFigure) {
  RunRecord r = f6_record();
  r.metrics["lambda_excess.unitized_endpoints.hfp32.guard-digit.idealized"] = 0.32309;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.wide.idealized"] = 0.32309;
  const auto fs = dpcheck::narrative::write_findings(r);
  const Finding* f6 = finding_by_id(fs, "F-6");
  ASSERT_NE(f6, nullptr);
  EXPECT_NE(f6->text.find("+1.60 % (guard digit) / +1.15 % (wide add)"), std::string::npos)
      << f6->text;
  EXPECT_NE(f6->text.find("as coded"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("RT-SQRT"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("X'41100002'"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("exact root truncated, and UNIT as V/sqrt(V.V), unitized_endpoints "
                          "accepts +32.3 % (guard digit) / +32.3 % (wide add)"),
            std::string::npos)
      << f6->text;
}

TEST(Findings, F6WithoutTheIdealizedMeasurementClaimsNoCause) {
  const auto fs = dpcheck::narrative::write_findings(f6_record());
  const Finding* f6 = finding_by_id(fs, "F-6");
  ASSERT_NE(f6, nullptr);
  EXPECT_EQ(f6->text.find("idealized"), std::string::npos) << f6->text;
  EXPECT_EQ(f6->text.find("2^-20"), std::string::npos) << f6->text;
}

}  // namespace

namespace {

dpcheck::reports::SystemAcceptance row(const std::string& v, const std::string& a, double ratio,
                                       double se, double excess, double missed) {
  dpcheck::reports::SystemAcceptance c;
  c.variant = v;
  c.arithmetic = a;
  c.rate50_deg_s = 0.041 * ratio;
  c.ratio_to_ideal = ratio;
  c.ratio_se = se;
  c.excess_fraction = excess;
  c.missed_fraction = missed;
  return c;
}

// F-7 (issue 19, item 5): a test that is a fix in double but whose 50 % rate in hfp32 lies
// more than four standard errors below the ideal test's. It says first what it rests on.
TEST(Findings, F7NamesAFixThatRejectsStarPassesInTheShortFormatAndOnlyThat) {
  RunRecord r;
  r.system.trials = 1000000;
  r.system.acceptance = {row("ideal", "oracle", 1, 0, 0, 0),
                         row("fix_a", "double", 1, 0.0012, 0, 0),
                         row("fix_a", "SCALAR", 0.8086, 0.0010, 0, 0.046),
                         row("fix_a", "MIXED", 0.9191, 0.0050, 0, 0.012),
                         row("fix_b", "double", 1, 0.0012, 0, 1e-6),
                         row("fix_b", "SCALAR", 0.997, 0.0012, 0, 1e-4),  // within 4 se
                         row("defect", "double", 1.33, 0.0023, 0.056, 0),
                         row("defect", "SCALAR", 0.90, 0.0023, 0.04, 0.008)};  // not a fix
  const auto fs = dpcheck::narrative::write_findings(r);
  const Finding* f7 = finding_by_id(fs, "F-7");
  ASSERT_NE(f7, nullptr);
  // Without a sensitivity table no alternative is known to change it: no "Holds only if"
  // (tests/verify/test_sensitivity.cpp gives one that does).
  EXPECT_EQ(f7->text.rfind("Debris Monte Carlo through the four-gimbal chain", 0), 0u) << f7->text;
  EXPECT_NE(f7->text.find("fix_a in SCALAR (hfp32)"), std::string::npos) << f7->text;
  EXPECT_NE(f7->text.find("the plan MIXED: 0.919"), std::string::npos) << f7->text;
  EXPECT_EQ(f7->text.find("fix_b"), std::string::npos) << f7->text;
  EXPECT_EQ(f7->text.find("defect"), std::string::npos) << f7->text;
  EXPECT_NE(std::find(f7->rests_on.begin(), f7->rests_on.end(), "A-TNBCL-PREC"),
            f7->rests_on.end());
  EXPECT_FALSE(f7->memo_agrees);
  // Within the rounding of the ratio nothing is said.
  r.system.acceptance[2] = row("fix_a", "SCALAR", 0.999, 0.0012, 0, 1e-4);
  EXPECT_EQ(finding_by_id(dpcheck::narrative::write_findings(r), "F-7"), nullptr);
}

// Issue 22, item 2: a fix that passes in double and fails in SCALAR. Every place that speaks
// of it says both: M-3 (which no longer says "in every scalar type"), and the first screen.
TEST(Findings, AFixThatFailsInOnePlanIsNeverSaidToWorkEverywhere) {
  RunRecord r;
  r.candidate = "cross_product";
  r.metrics["lambda_excess.exact_dp.double"] = -4.5e-11;
  r.metrics["lambda_excess.cross_product.double"] = -4e-6;
  dpcheck::reports::PlanVerdict v;
  v.variant = "exact_dp";
  v.production = true;
  v.plan = "SCALAR";
  v.failing = {"R-LOS-CHAIN"};
  r.plans.verdicts.push_back(v);
  v.plan = "DOUBLE";
  v.passed = true;
  v.failing.clear();
  r.plans.verdicts.push_back(v);
  v.variant = "cross_product";
  v.plan = "SCALAR";
  v.gating = true;
  r.plans.verdicts.push_back(v);
  r.plans.candidate_plan = "SCALAR";
  r.findings = dpcheck::narrative::write_findings(r);
  const Finding* m3 = finding_by_id(r.findings, "M-3");
  ASSERT_NE(m3, nullptr);
  EXPECT_EQ(m3->text.find("every scalar type"), std::string::npos) << m3->text;
  EXPECT_NE(m3->text.find("exact_dp fails in SCALAR (R-LOS-CHAIN), passes in DOUBLE"),
            std::string::npos)
      << m3->text;
  EXPECT_NE(m3->text.find("cross_product passes every plan (SCALAR)"), std::string::npos)
      << m3->text;
  EXPECT_NE(m3->title.find("In IEEE arithmetic"), std::string::npos) << m3->title;
  const std::string md = dpcheck::reports::to_summary_markdown(r);
  EXPECT_NE(md.find("The other variants in SCALAR:** exact\\_dp FAIL (R-LOS-CHAIN)"),
            std::string::npos)
      << md.substr(0, 3000);
}

}  // namespace

namespace findings_names_test {

using dpcheck::narrative::MemoVariants;
using dpcheck::narrative::write_findings;

// The findings ask the registry which variant is which of the memo's designs; they spell no
// variant's name. A record whose variants carry other names gets the same findings, naming
// those, once they are passed in; the production names find nothing in it.
RunRecord renamed_record() {
  RunRecord r = f6_record();
  r.metrics.clear();
  r.metrics["lambda_excess.unit_b.hfp32.guard-digit"] = 0.01597;
  r.metrics["lambda_excess.unit_b.hfp32.wide"] = 0.01146;
  r.metrics["lambda_excess.unit_b.double"] = 3e-11;
  r.metrics["accuracy.unit_b.double.max_err_arcsec"] = 0.0021;
  r.metrics["accuracy.exact_b.double.max_err_arcsec"] = 1e-9;
  return r;
}

TEST(Findings, NameTheVariantOfEachDesignAsTheRegistryGivesIt) {
  const MemoVariants production = dpcheck::narrative::memo_variants(dpcheck::variants::registry());
  EXPECT_EQ(production.approx, "approx_dp");
  EXPECT_EQ(production.exact, "exact_dp");
  EXPECT_EQ(production.unitized, "unitized_endpoints");
  EXPECT_EQ(production.cross, "cross_product");

  const RunRecord r = renamed_record();
  const auto fs = write_findings(r, MemoVariants{"approx_b", "exact_b", "unit_b", "cross_b"});
  const Finding* f5 = finding_by_id(fs, "F-5");
  const Finding* f6 = finding_by_id(fs, "F-6");
  ASSERT_NE(f5, nullptr);
  ASSERT_NE(f6, nullptr);
  EXPECT_NE(f5->text.find("unit_b' inferred LOS angle"), std::string::npos) << f5->text;
  EXPECT_NE(f5->text.find("exact_b's by"), std::string::npos) << f5->text;
  EXPECT_NE(f6->text.find("unit_b accepts LOS rates +1.60 %"), std::string::npos) << f6->text;
  for (const Finding& f : fs)
    for (const char* name : {"approx_dp", "exact_dp", "unitized_endpoints", "cross_product"})
      EXPECT_EQ(f.text.find(name), std::string::npos) << f.id << " names " << name;

  // The production names find none of these numbers.
  const auto none = write_findings(r);
  EXPECT_EQ(finding_by_id(none, "F-5"), nullptr);
  EXPECT_EQ(finding_by_id(none, "F-6"), nullptr);
}

}  // namespace findings_names_test
