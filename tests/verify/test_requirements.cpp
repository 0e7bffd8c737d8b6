#include <gtest/gtest.h>

#include <iostream>
#include <set>

#include "variants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/requirements.hpp"

namespace dv = dpcheck::verify;
using Verdict = dpcheck::reports::RequirementResult::Verdict;

TEST(Requirements, CompiledCatalogueIsWellFormed) {
  const auto& reqs = dv::requirements();
  ASSERT_GE(reqs.size(), 10u);
  std::set<std::string> ids;
  for (const auto& r : reqs) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_FALSE(r.statement.empty()) << r.id;
    EXPECT_FALSE(r.source.empty()) << r.id;
    // A requirement that names a metric must give the criterion in full.
    if (r.metric) {
      EXPECT_FALSE(r.metric->expected.empty()) << r.id;
      EXPECT_FALSE(r.metric->tolerance.empty()) << r.id;
    }
  }
  // The issue's named gate: the LOS-rate sensitivity requirement exists and gates.
  const auto sens =
      std::find_if(reqs.begin(), reqs.end(), [](const auto& r) { return r.id == "R-LOS-SENS"; });
  ASSERT_NE(sens, reqs.end());
  EXPECT_EQ(sens->gate, "candidate");
}

TEST(Requirements, RejectsMalformedCatalogues) {
  EXPECT_THROW(dv::parse_requirements("{}"), std::exception);
  EXPECT_THROW(dv::parse_requirements(R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"A","statement":"s","source":"s","method":"guess","applies_to":"harness","gate":"none","checks":["X"]}]})"),
               std::runtime_error);
  EXPECT_THROW(dv::parse_requirements(R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"A","statement":"s","source":"s","method":"oracle","applies_to":"harness","gate":"none","checks":["X"]},
    {"id":"A","statement":"s","source":"s","method":"oracle","applies_to":"harness","gate":"none","checks":["X"]}]})"),
               std::runtime_error);
}

TEST(Requirements, TraceGatesTheCandidateAndMarksFindings) {
  const auto reqs = dv::parse_requirements(R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"R-SELF","statement":"s","source":"m","method":"oracle","applies_to":"harness","gate":"self-check","checks":["C-SELF"]},
    {"id":"R-V","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"candidate","checks":["P-1"],
     "domain":{"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},"delta_rad":{"max_abs":"0.01"},"scalars":["float","double"]}},
    {"id":"R-F","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"none","on_fail":"finding","checks":["P-2"],
     "domain":{"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},"delta_rad":{"max_abs":"0.01"},"scalars":["float","double"]}},
    {"id":"R-NONE","statement":"s","source":"m","method":"analysis","applies_to":"variants","gate":"candidate","checks":["P-9"],
     "domain":{"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},"delta_rad":{"max_abs":"0.01"},"scalars":["float","double"]}}]})");
  const std::vector<dv::CheckResult> results{
      {"C-SELF", "harness", true, "1", "1", "0", "0", ""},
      {"P-1", "good", true, "", "", "", "", ""},
      {"P-1", "bad", false, "holds", "fails", "", "", "counterexample"},
      {"P-2", "good", false, "", "", "", "", "memo bound exceeded"},
      {"P-ORPHAN", "good", true, "", "", "", "", ""}};
  const auto t = dv::trace(reqs, results, {"good", "bad"}, "bad");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].verdict, Verdict::pass);
  EXPECT_TRUE(t.rows[0].gating);
  EXPECT_EQ(t.rows[1].variant, "good");
  EXPECT_FALSE(t.rows[1].gating);
  EXPECT_EQ(t.rows[2].variant, "bad");
  EXPECT_EQ(t.rows[2].verdict, Verdict::fail);
  EXPECT_TRUE(t.rows[2].gating);
  EXPECT_NE(t.rows[2].detail.find("counterexample"), std::string::npos);
  // A failing row names the domain it was judged on.
  EXPECT_EQ(t.rows[2].detail.rfind("judged on TOL12 in [0.5, 1); separation in [0, pi] rad; "
                                   "|delta| <= 0.01 rad; scalars float, double",
                                   0),
            0u)
      << t.rows[2].detail;
  EXPECT_EQ(t.rows[3].verdict, Verdict::finding);
  EXPECT_FALSE(t.rows[3].gating);
  // The candidate has no result for R-F or R-NONE: both are listed as unevidenced.
  EXPECT_EQ(t.requirements_without_check, (std::vector<std::string>{"R-F (bad)", "R-NONE (bad)"}));
  EXPECT_EQ(t.checks_without_requirement, std::vector<std::string>{"P-ORPHAN"});
}

namespace {

std::string one_variant_requirement(const std::string& domain) {
  return R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"R-V","statement":"s","source":"m","method":"property test","applies_to":"variants",
     "gate":"candidate","checks":["P-1"])" +
         (domain.empty() ? std::string() : ",\"domain\":" + domain) + "}]}";
}

const char* kGoodDomain =
    R"({"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
    R"("delta_rad":{"max_abs":"0.01"},"scalars":["float","double","long-double","mp50"]})";

}  // namespace

TEST(Requirements, EveryVariantRequirementStatesItsDomain) {
  for (const auto& r : dv::requirements()) {
    if (r.applies_to != "variants") continue;
    ASSERT_TRUE(r.domain.has_value()) << r.id;
    // Where the LOS rate test operates: every limit a mission could configure.
    EXPECT_EQ(r.domain->tol12_min, 0.5) << r.id;
    EXPECT_EQ(r.domain->tol12_max, 1.0) << r.id;
    EXPECT_EQ(r.domain->delta_max_rad, 0.01) << r.id;
    EXPECT_FALSE(r.domain->scalars.empty()) << r.id;
    EXPECT_FALSE(r.domain_note.empty()) << r.id;
  }
  EXPECT_EQ(dv::domain_of_check(dv::requirements(), "P-DECIDE-RULE").text,
            "TOL12 in [0.5, 1); separation in [0, pi] rad; |delta| <= 0.01 rad; scalars float, "
            "double, long-double, mp50");
  EXPECT_EQ(dv::domain_of_check(dv::requirements(), "NO-SUCH-CHECK").text, "unrestricted");
}

TEST(Requirements, ParsesADomainAndRejectsBadOnes) {
  const auto reqs = dv::parse_requirements(one_variant_requirement(kGoodDomain));
  ASSERT_TRUE(reqs[0].domain);
  EXPECT_TRUE(reqs[0].domain->tol12_in(0.5));
  EXPECT_FALSE(reqs[0].domain->tol12_in(0.49999999999999994));
  EXPECT_FALSE(reqs[0].domain->tol12_in(1.0));
  auto bad = [](const std::string& domain) {
    EXPECT_THROW(dv::parse_requirements(one_variant_requirement(domain)), std::runtime_error)
        << domain;
  };
  bad("");  // a variant requirement must state its domain
  bad(R"({"tol12":{"min":"1","max":"0.5"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":["double"]})");
  bad(R"({"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"4"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":["double"]})");
  bad(R"({"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"-1"},"scalars":["double"]})");
  bad(R"({"tol12":{"min":"half","max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":["double"]})");
  bad(R"({"tol12":{"min":0.5,"max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":["double"]})");
  bad(R"({"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":["quad"]})");
  bad(R"({"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},)"
      R"("delta_rad":{"max_abs":"0.01"},"scalars":[]})");
}

// Issue 20: a row whose only evidence in a gated scalar is "not resolvable" is not met: it is
// "not shown" (Verdict::not_evaluated, detail "not shown in <scalar>: ..."). Evidence that
// resolved in that scalar, or a failure, decides as before.
TEST(Requirements, ARowWhoseOnlyEvidenceInAGatedScalarIsNotResolvableIsNotShown) {
  const auto reqs = dv::parse_requirements(R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"R-V","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"candidate","checks":["P-1","P-2"],
     "domain":{"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},"delta_rad":{"max_abs":"0.01"},"scalars":["double","hfp32"]}}]})");
  const std::string why = "not resolvable in hfp32: allowance at least the effect sought";
  dv::CheckResult p1{"P-1", "v", true, "holds", "hfp32: not-resolvable", "", "", ""};
  p1.resolved_in = {"double"};
  p1.unresolved_in = {{"hfp32", why}};
  dv::CheckResult p2{"P-2", "v", true, "holds", "hfp32: passed", "", "", ""};
  // P-2 did not run in hfp32: P-1's run is the row's only evidence there.
  p2.resolved_in = {"double"};
  auto row = [&](const std::vector<dv::CheckResult>& results) {
    const auto t = dv::trace(reqs, results, {"v"}, "v");
    EXPECT_EQ(t.rows.size(), 1u);
    return t.rows.at(0);
  };
  const auto shown = row({p1, p2});
  EXPECT_EQ(shown.verdict, Verdict::not_evaluated);
  EXPECT_TRUE(shown.gating);
  EXPECT_EQ(shown.detail, "not shown in hfp32: P-1 " + why);
  // Another check that resolved in hfp32 is evidence there: the row is met.
  p2.resolved_in.insert("hfp32");
  EXPECT_EQ(row({p1, p2}).verdict, Verdict::pass);
  // A failure is a failure, whatever else showed nothing.
  p2.passed = false;
  EXPECT_EQ(row({p1, p2}).verdict, Verdict::fail);
}

namespace {

/// P-GEO-STRETCH for exact_dp, 30 cases, judged on a domain gating `scalars`, traced.
dpcheck::reports::RequirementResult stretch_row(const std::string& scalars) {
  const auto reqs = dv::parse_requirements(
      R"({"schema":"dpcheck-requirements/1","requirements":[
    {"id":"R-GEO","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"candidate","checks":["P-GEO-STRETCH"],
     "domain":{"tol12":{"min":"0.5","max":"1"},"separation_rad":{"min":"0","max":"pi"},"delta_rad":{"max_abs":"0.01"},"scalars":[)" +
      scalars + "]}}]}");
  dpcheck::variants::Registry reg;
  reg.add(0, *dpcheck::variants::registry().find("exact_dp"));
  dv::Progress quiet(std::cerr, dv::Progress::Mode::quiet);
  const std::set<std::string> only{"P-GEO-STRETCH"};
  const auto results =
      dv::check_properties(dpcheck::properties::RunSettings{19791001, 30}, reqs, reg, quiet, &only)
          .checks;
  const auto t = dv::trace(reqs, results, {"exact_dp"}, "exact_dp");
  EXPECT_EQ(t.rows.size(), 1u);
  return t.rows.at(0);
}

}  // namespace

// Through check_properties: P-GEO-STRETCH cannot resolve the delta^2 stretch in float or
// hfp32. Gated there, the candidate's row is not shown (and so fails its gate); gated only
// in double, those runs are information and the row is met.
TEST(Requirements, NotResolvableRunsMakeARowNotShownOnlyInGatedScalars) {
  const auto gated = stretch_row(R"("double","hfp32")");
  EXPECT_EQ(gated.verdict, Verdict::not_evaluated);
  EXPECT_TRUE(gated.gating);
  EXPECT_EQ(gated.detail.rfind("not shown in hfp32: P-GEO-STRETCH not resolvable in hfp32: ", 0),
            0u)
      << gated.detail;
  EXPECT_NE(gated.measured.find("hfp32: not-resolvable (30 cases)"), std::string::npos)
      << gated.measured;
  const auto information = stretch_row(R"("double")");
  EXPECT_EQ(information.verdict, Verdict::pass) << information.detail;
  EXPECT_NE(information.measured.find("hfp32: not-resolvable (30 cases) (not gated: information)"),
            std::string::npos)
      << information.measured;
}
