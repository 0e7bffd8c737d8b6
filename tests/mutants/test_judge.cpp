// The catching rule and the row records the table is assembled from.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "mutants/judge.hpp"

namespace dm = dpcheck::mutants;
namespace dp = dpcheck::properties;

namespace {

dp::Outcome outcome(dp::Expectation e, dp::Outcome::Status s) {
  dp::Outcome o;
  o.expectation = e;
  o.status = s;
  return o;
}

}  // namespace

TEST(Judge, CatchesOnlyDefiniteVerdictsAgainstTheRolesExpectation) {
  using E = dp::Expectation;
  using S = dp::Outcome::Status;
  using J = dm::Judgement;
  EXPECT_EQ(dm::judge(outcome(E::holds, S::failed)).judgement, J::caught);
  EXPECT_EQ(dm::judge(outcome(E::holds, S::passed)).judgement, J::not_caught);
  EXPECT_EQ(dm::judge(outcome(E::anomaly_expected, S::passed)).judgement, J::caught);
  EXPECT_EQ(dm::judge(outcome(E::anomaly_expected, S::failed)).judgement, J::not_caught);
  EXPECT_EQ(dm::judge(outcome(E::finding, S::passed)).judgement, J::caught);
  EXPECT_EQ(dm::judge(outcome(E::finding, S::failed)).judgement, J::not_caught);
  for (E e : {E::holds, E::anomaly_expected, E::finding}) {
    EXPECT_EQ(dm::judge(outcome(e, S::gave_up)).judgement, J::inconclusive);
    EXPECT_EQ(dm::judge(outcome(e, S::error)).judgement, J::inconclusive);
  }
}

TEST(Judge, RowsSurviveTheirTextRecord) {
  dm::Row r{"mut_x", "exact_dp",          "tabs\tand\nnewlines flattened",
            {},      {"double", "hfp32"}, "float:\tthe production code there"};
  dm::Cell a;
  a.property_id = "P-A";
  a.applies = true;
  a.caught_in = {"float", "mp50"};
  a.cases_to_catch = 3;
  a.detail = "fails; case `P-A mut_x float delta=0x1p-9`";
  dm::Cell b;
  b.property_id = "P-B";
  b.inconclusive_in = {"double"};
  r.cells = {a, b};
  const auto back = dm::deserialize(dm::serialize(r));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].variant, "mut_x");
  EXPECT_EQ(back[0].summary, "tabs and newlines flattened");
  EXPECT_EQ(back[0].judged_in, r.judged_in);
  EXPECT_EQ(back[0].not_judged_why, "float: the production code there");
  ASSERT_EQ(back[0].cells.size(), 2u);
  EXPECT_EQ(back[0].cells[0].caught_in, a.caught_in);
  EXPECT_EQ(back[0].cells[0].cases_to_catch, 3);
  EXPECT_EQ(back[0].cells[0].detail, a.detail);
  EXPECT_FALSE(back[0].cells[1].applies);
  EXPECT_EQ(back[0].cells[1].inconclusive_in, b.inconclusive_in);
  EXPECT_TRUE(back[0].caught());
  EXPECT_TRUE(back[0].caught_in("mp50"));
  EXPECT_FALSE(back[0].caught_in("double"));
}

TEST(Judge, MutantCasesComeFromTheEnvironmentOrTheDefault) {
  // Restored at the end: later tests in this process run with the caller's setting.
  const char* caller = std::getenv("DPCHECK_MUTANT_CASES");
  const std::optional<std::string> saved =
      caller ? std::optional<std::string>(caller) : std::nullopt;
  ::unsetenv("DPCHECK_MUTANT_CASES");
  EXPECT_EQ(dm::mutant_settings().cases, dm::kMutantCases);
  ::setenv("DPCHECK_MUTANT_CASES", "37", 1);
  EXPECT_EQ(dm::mutant_settings().cases, 37);
  for (const char* bad : {"0", "-5", "12x", "", "99999999999"}) {
    ::setenv("DPCHECK_MUTANT_CASES", bad, 1);
    EXPECT_THROW(dm::mutant_settings(), std::invalid_argument) << "'" << bad << "'";
  }
  if (saved)
    ::setenv("DPCHECK_MUTANT_CASES", saved->c_str(), 1);
  else
    ::unsetenv("DPCHECK_MUTANT_CASES");
}

TEST(Judge, SelfCheckCasesHaveAFloorAndAFixedFlightCount) {
  EXPECT_EQ(dm::self_check_cases(dp::Scalar::f32, 20), dm::kMinMutantCases);
  EXPECT_EQ(dm::self_check_cases(dp::Scalar::mp, 200), 200);
  EXPECT_EQ(dm::self_check_cases(dp::Scalar::h32, 200), dm::kFlightMutantCases);
  EXPECT_EQ(dm::self_check_cases(dp::Scalar::h64, 1), dm::kFlightMutantCases);
  EXPECT_EQ(dm::most_self_check_cases(20), dm::kMinMutantCases);
  EXPECT_EQ(dm::most_self_check_cases(200), 200);
}
