#include <gtest/gtest.h>

#include <set>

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
    {"id":"R-V","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"candidate","checks":["P-1"]},
    {"id":"R-F","statement":"s","source":"m","method":"property test","applies_to":"variants","gate":"none","on_fail":"finding","checks":["P-2"]},
    {"id":"R-NONE","statement":"s","source":"m","method":"analysis","applies_to":"variants","gate":"candidate","checks":["P-9"]}]})");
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
  EXPECT_EQ(t.rows[3].verdict, Verdict::finding);
  EXPECT_FALSE(t.rows[3].gating);
  // The candidate has no result for R-F or R-NONE: both are listed as unevidenced.
  EXPECT_EQ(t.requirements_without_check, (std::vector<std::string>{"R-F (bad)", "R-NONE (bad)"}));
  EXPECT_EQ(t.checks_without_requirement, std::vector<std::string>{"P-ORPHAN"});
}
