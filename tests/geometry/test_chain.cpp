// The chain's structure and the trackers: only the outer roll moves the stretch, the exact
// chain is a rotation, the small-angle one is not, and the trackers' measurement vectors
// are unit vectors in their fields.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/chain.hpp"
#include "geometry/trackers.hpp"
#include "oracle/chain.hpp"
#include "properties/budgets.hpp"
#include "tests/geometry/gimbal_sets.hpp"
#include "variants/registry.hpp"

namespace {

namespace geo = dpcheck::geometry;
namespace budget = dpcheck::properties::budget;

const dpcheck::variants::Entry& variant(const char* name) {
  return *dpcheck::variants::registry().find(name);
}

geo::Vec3<double> vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// |TNB_CL b| for a tracker's boresight b: sqrt(1 + δ² g), g = cos² φ (−Y) or sin² φ (−Z),
// whatever the pitch, inner roll and azimuth. Tolerance: chain_vector in double.
TEST(Chain, StretchOfBoresightDependsOnOuterRollOnly) {
  const double tol = static_cast<double>(budget::chain_vector<double>(0.01));
  for (const auto& g : dpcheck::tests::gimbal_sets(50)) {
    const auto m = geo::tnb_cl(variant("approx_dp"), g.delta, geo::gimbals_in<double>(g.angles));
    const double c = std::cos(g.angles[0]), s = std::sin(g.angles[0]);
    const double d2 = g.delta * g.delta;
    const double ny = (m * vec(geo::frame(geo::Tracker::minus_y).boresight)).norm();
    const double nz = (m * vec(geo::frame(geo::Tracker::minus_z).boresight)).norm();
    EXPECT_NEAR(ny, std::sqrt(1 + d2 * c * c), tol) << g.region;
    EXPECT_NEAR(nz, std::sqrt(1 + d2 * s * s), tol) << g.region;
  }
}

// The exact chain is orthogonal (M^T M = I to the product's rounding, 2·chain_entry·√3
// per entry); the small-angle chain has det 1 + δ², so M^T M - I reaches δ² in some entry.
TEST(Chain, ExactIsARotationSmallAngleIsNot) {
  const double e = static_cast<double>(budget::chain_entry<double>(0.01));
  for (const auto& g : dpcheck::tests::gimbal_sets(50)) {
    const auto gm = geo::gimbals_in<double>(g.angles);
    const auto me = geo::tnb_cl(variant("exact_dp"), g.delta, gm);
    const auto ma = geo::tnb_cl(variant("approx_dp"), g.delta, gm);
    const double off_exact =
        (me.transpose() * me - geo::Mat3<double>::Identity()).cwiseAbs().maxCoeff();
    EXPECT_LE(off_exact, 2 * std::sqrt(3.0) * e + 3e-16) << g.region;
    EXPECT_NEAR(ma.determinant(), 1 + g.delta * g.delta, 8 * e) << g.region;
    if (std::abs(g.delta) >= 1e-3) {
      EXPECT_GT((ma.transpose() * ma - geo::Mat3<double>::Identity()).cwiseAbs().maxCoeff(),
                0.5 * g.delta * g.delta)
          << g.region;
    }
  }
}

// The oracle's chain and the geometry's product are written independently; at all-zero
// gimbals both reduce to the bare DP matrix (CL = NB apart from Δ).
TEST(Chain, NullGimbalsAreTheBareDpMatrix) {
  const auto e =
      dpcheck::oracle::certified_tnb_cl(0.002, 0, 0, 0, 0, dpcheck::oracle::DpForm::small_angle);
  const double want[3][3] = {{1, -0.002, 0}, {0.002, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(e[i][j].lo, dpcheck::oracle::CompareReal(want[i][j]));
      EXPECT_GE(e[i][j].hi, dpcheck::oracle::CompareReal(want[i][j]));
    }
  const auto m = geo::tnb_cl(variant("approx_dp"), 0.002, geo::Gimbals<double>{0, 0, 0, 0});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m(i, j), want[i][j]);
}

TEST(Trackers, FramesAreRightHandedAndMeasurementsUnitInField) {
  for (geo::Tracker t : geo::kTrackers) {
    const auto f = geo::frame(t);
    const auto b = vec(f.boresight), h = vec(f.h), v = vec(f.v);
    EXPECT_EQ(h.cross(v), b) << geo::name(t);
    const auto centre = vec(geo::measurement(t, 0, 0));
    EXPECT_EQ(centre, b);
    const double edge = geo::kHalfFieldRad;
    const auto corner = vec(geo::measurement(t, edge, -edge));
    EXPECT_NEAR(corner.norm(), 1, 4e-16);
    // A tangent-plane offset of (h, 0) is exactly the angle h from the boresight.
    const auto side = vec(geo::measurement(t, edge, 0));
    EXPECT_NEAR(std::atan2(side.cross(b).norm(), side.dot(b)), edge, 1e-15);
    EXPECT_TRUE(geo::in_field(edge, -edge));
    EXPECT_FALSE(geo::in_field(edge * 1.0001, 0));
  }
  EXPECT_EQ(vec(geo::frame(geo::Tracker::minus_y).boresight), geo::Vec3<double>(0, -1, 0));
  EXPECT_EQ(vec(geo::frame(geo::Tracker::minus_z).boresight), geo::Vec3<double>(0, 0, -1));
}

// The derived limit of the symmetric pair (oracle/chain.hpp) at g = 1 is eq. (5)'s angle
// acos(TOL12/(1 + δ²)) and at g = 0 just below acos(TOL12).
TEST(Chain, SymmetricPairLimitIsEq5AtFullStretch) {
  const long double t = 0.999997378244306L, d = 0.002L;
  const long double full = dpcheck::oracle::symmetric_pair_limit_rad(t, d, 1.0L);
  EXPECT_NEAR(full, std::acos(t / (1 + d * d)), 1e-15L);
  const long double none = dpcheck::oracle::symmetric_pair_limit_rad(t, d, 0.0L);
  EXPECT_LT(none, std::acos(t));
  EXPECT_NEAR(none / std::acos(t), 1.0L, 2e-6L);
}

}  // namespace
