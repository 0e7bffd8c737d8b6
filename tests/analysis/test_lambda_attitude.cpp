// λ versus outer roll from the variants' decisions through TNB_CL against the derivation
// (oracle/chain.hpp): the -Y tracker sees the whole stretch at outer roll 0 and none at 90,
// the -Z tracker the reverse, and the worst case over attitudes is eq. (5)'s λ, 58.92 %
// above λ_ideal (FACTS.md: 0.0651589 deg/s against 0.041).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/lambda_attitude.hpp"
#include "variants/all.hpp"
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace {

namespace an = dpcheck::analysis;

std::vector<an::LambdaAttitude> run() {
  an::AttitudeConfig c;
  c.tol12_decimal = "0.999997378244306";  // STS-1: cos(0.041 deg/s x 3.2 s) to 15 digits
  c.outer_roll_steps = 24;
  std::vector<const dpcheck::variants::Entry*> vs;
  for (const auto& e : dpcheck::variants::registry().entries()) vs.push_back(&e);
  return an::lambda_vs_outer_roll(c, vs);
}

const an::LambdaAttitude& find(const std::vector<an::LambdaAttitude>& all, const char* v,
                               const char* t) {
  for (const auto& a : all)
    if (a.variant == v && a.tracker == t) return a;
  throw std::logic_error("missing curve");
}

TEST(LambdaAttitude, WithinTheDerivedWindowEverywhere) {
  for (const auto& a : run()) {
    if (!a.checked) continue;
    EXPECT_TRUE(a.within_window) << a.variant << " " << a.tracker << " " << a.max_rel_dev;
    for (const auto& p : a.points) EXPECT_LT(p.window_rel, 1e-7);
  }
}

TEST(LambdaAttitude, TrackersSeeTheStretchAtOppositeOuterRolls) {
  const auto all = run();
  const auto& y = find(all, "approx_dp", "-Y");
  const auto& z = find(all, "approx_dp", "-Z");
  // 0.0651589 deg/s (eq. (5)) to the 7 digits FACTS.md gives; 0.041 deg/s, the ideal.
  EXPECT_NEAR(y.at0_deg_s, 0.0651589, 5e-8);
  EXPECT_NEAR(z.at90_deg_s, 0.0651589, 5e-8);
  EXPECT_NEAR(y.at90_deg_s, 0.041, 1e-6);
  EXPECT_NEAR(z.at0_deg_s, 0.041, 1e-6);
  EXPECT_NEAR(y.worst_deg_s / 0.041 - 1, 0.58924, 5e-5);  // the memo's "59 %"
  EXPECT_NEAR(z.worst_deg_s, y.worst_deg_s, 1e-12);
  const auto& x = find(all, "exact_dp", "-Y");
  EXPECT_NEAR(x.worst_deg_s, 0.041, 1e-9);
  EXPECT_GT(y.mean_deg_s, 0.041);
  EXPECT_LT(y.mean_deg_s, y.worst_deg_s);
}

}  // namespace

namespace {

namespace vb = dpcheck::variants::blocks;

/// exact_dp with its comparison turned round: a parallel pair is rejected, so no boundary
/// exists in [0, 0.1] rad at any outer roll.
struct RejectsParallelTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const dpcheck::variants::Vec3<T>& u, const dpcheck::variants::Vec3<T>& v,
                      const dpcheck::variants::Thresholds<T>& th) {
    return u.dot(v) < th.tol12;
  }
};
struct NoLambda : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, RejectsParallelTest> {
  static constexpr std::string_view name = "no_lambda";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp accepting U.V < TOL12";
};

}  // namespace

TEST(LambdaAttitude, AVariantWithoutABoundaryIsNotMeasurableNotOutsideTheWindow) {
  an::AttitudeConfig c;
  c.tol12_decimal = "0.999997378244306";
  c.outer_roll_steps = 24;
  const auto e = dpcheck::variants::make_entry<NoLambda>();
  const auto all = an::lambda_vs_outer_roll(c, {&e});
  ASSERT_EQ(all.size(), 2u);
  for (const auto& a : all) {
    EXPECT_EQ(a.not_measurable, 25) << a.tracker;
    EXPECT_TRUE(std::isnan(a.worst_deg_s) && std::isnan(a.mean_deg_s)) << a.tracker;
    // Judged on the points measured (none): the harness's window check is not the place
    // where a candidate's failure to measure shows (verify: LAMBDA-MEASURABLE).
    EXPECT_TRUE(a.within_window) << a.tracker;
  }
}
