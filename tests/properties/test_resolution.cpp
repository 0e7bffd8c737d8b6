// Issue 20: a property run that cannot resolve what it tests in a scalar says so ("not
// resolvable in hfp32: <why>") and is never reported as passed; one that can still passes
// or fails as before.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <string>

#include "properties/budgets.hpp"
#include "properties/driver.hpp"
#include "properties/outcome.hpp"
#include "properties/outcome_codec.hpp"
#include "properties/property.hpp"
#include "variants/registry.hpp"

namespace dp = dpcheck::properties;
using Status = dp::Outcome::Status;

namespace {

const dp::PropertyDef& resolution_def(std::string_view id) {
  const dp::PropertyDef* p = dp::find_property(id);
  if (p == nullptr) throw std::runtime_error("no property " + std::string(id));
  return *p;
}

const dpcheck::variants::Entry& resolution_variant(std::string_view name) {
  const auto* e = dpcheck::variants::registry().find(name);
  if (e == nullptr) throw std::runtime_error("no variant " + std::string(name));
  return *e;
}

bool resolution_lists(const dp::PropertyDef& d, dp::Scalar s) {
  return std::find(d.unresolved_in.begin(), d.unresolved_in.end(), s) != d.unresolved_in.end();
}

/// A property whose check discards two of every three cases (delta 1 or 2) and holds on
/// the rest: it states no effect, so rule (b) alone decides.
dp::PropertyDef resolution_discarding(std::string why = "") {
  dp::PropertyDef d;
  d.id = "P-TEST-DISCARDS";
  d.title = "discards two cases of three";
  d.scalars = {dp::Scalar::f64};
  d.applies = [](const dpcheck::variants::Entry&) { return true; };
  d.gen = [] {
    return rc::gen::map(rc::gen::inRange(0, 3), [](int k) {
      dp::PassCase c;
      c.delta = k, c.tol12 = 0.9, c.u = {1, 0, 0}, c.v = {0, 1, 0};
      return c;
    });
  };
  d.check = [](const dpcheck::variants::Entry&, dp::Scalar, const dp::PassCase& c) {
    return c.delta == 0 ? dp::Verdict::ok() : dp::Verdict::discard("not this case");
  };
  d.unresolved_why = std::move(why);
  return d;
}

}  // namespace

// A hfp32 flight-geometry run whose discards exceed its judged cases (the chain's rounding
// margin swallows the pairs near the limit) reports not resolvable, never passed.
TEST(Resolution, Hfp32FlightGeometryRunMostlyDiscardedIsNotResolvable) {
  const dp::Outcome o =
      dp::run_property(resolution_def("P-GEO-DECIDE-ORACLE"), resolution_variant("exact_dp"),
                       dp::Scalar::h32, dp::RunSettings{19791001, 200});
  EXPECT_GT(o.discards, o.cases_run);
  ASSERT_EQ(o.status, Status::not_resolvable) << dp::name(o.status);
  EXPECT_TRUE(o.as_expected);
  EXPECT_EQ(dp::unresolved_text(o).rfind("not resolvable in hfp32: ", 0), 0u)
      << dp::unresolved_text(o);
  EXPECT_NE(o.unresolved.find("2.77e-04 in hfp32"), std::string::npos) << o.unresolved;
  // The status survives a worker's or shard's encoding.
  const dp::Outcome back = dp::decode_outcome(dp::encode(o));
  EXPECT_EQ(back.status, Status::not_resolvable);
  EXPECT_EQ(back.unresolved, o.unresolved);
}

// P-GEO-STRETCH: its allowance (chain_vector) is derived in every scalar and compared with
// the delta^2 stretch it checks; where the allowance is at least the stretch, a run that
// fails nothing is not resolvable, even with no case discarded.
TEST(Resolution, AllowanceAtLeastTheEffectIsNotResolvable) {
  const dp::PropertyDef& stretch = resolution_def("P-GEO-STRETCH");
  namespace b = dp::budget;
  const dp::truth::Hi d = 0.002, effect = sqrt(1 + d * d) - 1;
  // float: (3(160 + 23)u + 5.2u) ~ 554u = 3.3e-5 > 2e-6; hfp32: ~134u = 1.4e-4; double: 6e-14.
  EXPECT_GE(b::chain_vector<float>(d), effect);
  EXPECT_GE(b::chain_vector<dpcheck::variants::hfp32>(d), effect);
  EXPECT_LT(b::chain_vector<double>(d), effect);
  EXPECT_LT(b::chain_vector<dpcheck::variants::hfp64>(d), effect);
  for (dp::Scalar s : stretch.scalars) {
    const bool swamped = s == dp::Scalar::f32 || s == dp::Scalar::h32;
    EXPECT_EQ(resolution_lists(stretch, s), swamped) << dp::name(s);
    EXPECT_EQ(resolution_lists(resolution_def("P-GEO-LOS-VALUE"), s), swamped) << dp::name(s);
    EXPECT_EQ(resolution_lists(resolution_def("P-GEO-DECIDE-ORACLE"), s), swamped) << dp::name(s);
  }
  const dp::Outcome o = dp::run_property(stretch, resolution_variant("exact_dp"), dp::Scalar::h32,
                                         dp::RunSettings{19791001, 50});
  EXPECT_EQ(o.discards, 0);
  EXPECT_EQ(o.cases_run, 50);
  EXPECT_EQ(o.status, Status::not_resolvable) << dp::name(o.status);
  EXPECT_NE(o.unresolved.find("is at least the largest stretch"), std::string::npos)
      << o.unresolved;
}

// Rule (b): a property that states no effect and discards more cases than it judges is not
// resolvable, with the counts; one that states its effect is judged by rule (a) and the
// discards are only reported.
TEST(Resolution, MostCasesDiscardedIsNotResolvableWhereNoEffectIsStated) {
  const dp::RunSettings few{7, 100};
  const dp::Outcome o = dp::run_property(resolution_discarding(), resolution_variant("exact_dp"),
                                         dp::Scalar::f64, few);
  EXPECT_EQ(o.cases_run, 100);
  ASSERT_GT(o.discards, o.cases_run);
  EXPECT_EQ(o.status, Status::not_resolvable);
  EXPECT_EQ(o.unresolved, dp::unresolved_reason(resolution_discarding(), dp::Scalar::f64,
                                                o.cases_run, o.discards));
  EXPECT_NE(o.unresolved.find(std::to_string(o.discards) + " of the " +
                              std::to_string(o.discards + o.cases_run) + " generated cases"),
            std::string::npos)
      << o.unresolved;
  const dp::Outcome stated =
      dp::run_property(resolution_discarding("double: effect 1, allowance 0"),
                       resolution_variant("exact_dp"), dp::Scalar::f64, few);
  EXPECT_EQ(stated.status, Status::passed);
  EXPECT_GT(stated.discards, stated.cases_run);
  // Fewer discards than judged cases: resolved.
  EXPECT_EQ(dp::unresolved_reason(resolution_discarding(), dp::Scalar::f64, 100, 100), "");
}

// Resolvable runs are unchanged: the known defect still fails where it failed, a fix still
// passes, and a failure in a scalar the property cannot resolve is still a failure.
TEST(Resolution, ResolvableRunsStillPassOrFail) {
  const dp::RunSettings settings{19791001, 200};
  const dp::Outcome approx =
      dp::run_property(resolution_def("P-DECIDE-ORACLE"), resolution_variant("approx_dp"),
                       dp::Scalar::f64, settings);
  EXPECT_EQ(approx.status, Status::failed);
  EXPECT_TRUE(approx.as_expected);
  EXPECT_TRUE(approx.unresolved.empty());
  const dp::Outcome geo =
      dp::run_property(resolution_def("P-GEO-DECIDE-ORACLE"), resolution_variant("approx_dp"),
                       dp::Scalar::f64, settings);
  EXPECT_EQ(geo.status, Status::failed);
  const dp::Outcome exact = dp::run_property(
      resolution_def("P-GEO-STRETCH"), resolution_variant("exact_dp"), dp::Scalar::f64, settings);
  EXPECT_EQ(exact.status, Status::passed);
  EXPECT_TRUE(exact.unresolved.empty());
  // In float P-DECIDE-ORACLE resolves approx_dp's effect (it fails) though it discards more
  // than half its cases: the discard rule does not apply to a property that states its effect.
  const dp::Outcome fixed = dp::run_property(
      resolution_def("P-DECIDE-ORACLE"), resolution_variant("exact_dp"), dp::Scalar::f32, settings);
  EXPECT_EQ(fixed.status, Status::passed);
  EXPECT_EQ(dp::run_property(resolution_def("P-DECIDE-ORACLE"), resolution_variant("approx_dp"),
                             dp::Scalar::f32, settings)
                .status,
            Status::failed);
}

// A check that fails beyond the allowance in a scalar listed in unresolved_in fails there.
TEST(Resolution, AFailureWhereTheEffectCannotBeResolvedIsStillAFailure) {
  dp::PropertyDef d = resolution_def("P-GEO-STRETCH");
  d.check = [](const dpcheck::variants::Entry&, dp::Scalar, const dp::PassCase&) {
    return dp::Verdict::fail("twice the allowance");
  };
  const dp::Outcome o =
      dp::run_property(d, resolution_variant("exact_dp"), dp::Scalar::h32, dp::RunSettings{1, 20});
  EXPECT_EQ(o.status, Status::failed);
  EXPECT_TRUE(o.unresolved.empty());
}
