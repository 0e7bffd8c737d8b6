// TNB_CL's nine elements in closed form (geometry/nine_elements.hpp) and the matrix product
// (geometry/chain.hpp), each against the oracle's own chain (oracle/chain.hpp) enclosed by
// Arb balls, over 1050 gimbal sets (tests/geometry/gimbal_sets.hpp) in every scalar type and
// in 80-digit MPFR.
//
// Tolerances (absolute per element; every element and every term is at most 1 in magnitude):
//  closed form: at most 6 terms per element, each a product of at most 6 computed factors
//    (resolver sines and cosines, SDP, CDP: relative error lib each) with at most 6
//    multiplications (u each), summed with at most 6 additions (u times the sum of the
//    terms' magnitudes, <= 6): |error| <= 6(6 lib + 6u) + 6u = 36 lib + 42u, times (1 + 32u)
//    for the products of errors. lib and u per scalar as properties/budgets.hpp derives
//    them (MPFR at 80 digits: correctly rounded, lib = u = 2^-265).
//  matrix product: budget::chain_entry (properties/budgets.hpp).
//  Plus the enclosure's own width (320-bit balls: ~1e-90).
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "geometry/chain.hpp"
#include "geometry/nine_elements.hpp"
#include "oracle/chain.hpp"
#include "properties/budgets.hpp"
#include "properties/scalar.hpp"
#include "tests/geometry/gimbal_sets.hpp"
#include "variants/registry.hpp"

namespace {

namespace geo = dpcheck::geometry;
namespace orc = dpcheck::oracle;
namespace budget = dpcheck::properties::budget;
using dpcheck::properties::truth::Hi;
using dpcheck::tests::gimbal_sets;
using dpcheck::tests::GimbalSet;
using Enclosures = std::array<std::array<orc::ChainEnclosure, 3>, 3>;

const std::vector<GimbalSet>& sets() {
  static const std::vector<GimbalSet> s = gimbal_sets();
  return s;
}

Enclosures enclose(const GimbalSet& g, orc::DpForm form) {
  return orc::certified_tnb_cl(g.delta, g.angles[0], g.angles[1], g.angles[2], g.angles[3], form);
}

template <class T>
orc::CompareReal widened(const T& x) {
  if constexpr (std::is_same_v<T, Hi>)
    return orc::CompareReal(x);
  else
    return orc::CompareReal(dpcheck::properties::truth::widen(x));
}

/// The largest distance of m's elements from their enclosures, in CompareReal.
template <class T>
orc::CompareReal distance(const geo::Mat3<T>& m, const Enclosures& e) {
  orc::CompareReal worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const orc::CompareReal x = widened(m(i, j));
      const orc::CompareReal d =
          x < e[i][j].lo ? e[i][j].lo - x : (x > e[i][j].hi ? x - e[i][j].hi : orc::CompareReal(0));
      if (d > worst) worst = d;
    }
  return worst;
}

template <class T>
Hi closed_form_tolerance() {
  return (36 * budget::lib<T>() + 42 * budget::u<T>()) * budget::second_order<T>();
}

/// Every set, both DP forms, closed form and product in T against the enclosures.
template <class T>
void check_scalar(const char* name) {
  int checked = 0;
  for (const GimbalSet& g : sets()) {
    // Inputs are rounded into T first; the oracle is given those rounded values exactly.
    GimbalSet r = g;
    r.delta = static_cast<double>(static_cast<T>(g.delta));
    for (double& a : r.angles) a = static_cast<double>(static_cast<T>(a));
    const geo::Resolvers<T> res = geo::resolvers(geo::gimbals_in<T>(r.angles));
    const T d = static_cast<T>(r.delta);
    const Hi ad = abs(Hi(r.delta));
    const Enclosures exact = enclose(r, orc::DpForm::exact);
    const Enclosures small = enclose(r, orc::DpForm::small_angle);
    using std::cos;
    using std::sin;
    const auto closed_exact = geo::nine_elements_exact(T(sin(d)), T(cos(d)), res);
    const auto closed_small = geo::nine_elements_small_angle(d, res);
    const orc::CompareReal tol(closed_form_tolerance<T>());
    EXPECT_LE(distance(closed_exact, exact), tol) << name << " exact, " << g.region;
    EXPECT_LE(distance(closed_small, small), tol) << name << " small-angle, " << g.region;
    // Every registered variant through the matrix product, with its own dp.
    const orc::CompareReal ptol(budget::chain_entry<T>(ad));
    for (const auto& e : dpcheck::variants::registry().entries()) {
      const auto m = geo::tnb_cl(e, d, geo::gimbals_in<T>(r.angles));
      EXPECT_LE(
          distance(m, e.traits.matrix == dpcheck::variants::MatrixForm::exact ? exact : small),
          ptol)
          << name << " " << e.name << ", " << g.region;
    }
    ++checked;
  }
  EXPECT_GE(checked, 1000);
}

TEST(NineElements, CountsAndRegions) {
  EXPECT_GE(sets().size(), 1000u);
  int lock_pitch = 0, lock_inner = 0, null_inner = 0;
  for (const auto& g : sets()) {
    lock_pitch += g.region == "pitch near lock";
    lock_inner += g.region == "inner roll near lock";
    null_inner += g.region == "uniform, inner roll null";
  }
  EXPECT_GE(lock_pitch, 200);
  EXPECT_GE(lock_inner, 200);
  EXPECT_GE(null_inner, 200);
}

TEST(NineElements, Float) { check_scalar<float>("float"); }
TEST(NineElements, Double) { check_scalar<double>("double"); }
TEST(NineElements, LongDouble) { check_scalar<long double>("long double"); }
TEST(NineElements, Mp50) { check_scalar<dpcheck::variants::Mp>("mp50"); }
TEST(NineElements, Hfp32) { check_scalar<dpcheck::variants::hfp32>("hfp32"); }
TEST(NineElements, Hfp64) { check_scalar<dpcheck::variants::hfp64>("hfp64"); }

// In oracle precision (80-digit MPFR, correctly rounded): the closed form must agree with
// the enclosures to 78u = 3e-78, i.e. the symbolic derivation is exact.
TEST(NineElements, OraclePrecision) {
  const Hi u = ldexp(Hi(1), -265);
  const orc::CompareReal tol(78 * u * (1 + 32 * u));
  for (const GimbalSet& g : sets()) {
    const geo::Gimbals<Hi> gh{Hi(g.angles[0]), Hi(g.angles[1]), Hi(g.angles[2]), Hi(g.angles[3])};
    const auto res = geo::resolvers(gh);
    const Hi d(g.delta);
    EXPECT_LE(distance(geo::nine_elements_exact(Hi(sin(d)), Hi(cos(d)), res),
                       enclose(g, orc::DpForm::exact)),
              tol)
        << g.region;
    EXPECT_LE(
        distance(geo::nine_elements_small_angle(d, res), enclose(g, orc::DpForm::small_angle)), tol)
        << g.region;
  }
}

// The check is sharp: the small-angle closed form with δ's sign flipped, or the exact form
// with SDP and CDP swapped for the small-angle ones, is caught in double wherever δ matters.
TEST(NineElements, CatchesAWrongDerivation) {
  const orc::CompareReal tol(closed_form_tolerance<double>());
  int caught_sign = 0, caught_form = 0, relevant = 0;
  for (const GimbalSet& g : sets()) {
    if (std::abs(g.delta) < 1e-3) continue;
    ++relevant;
    const auto res = geo::resolvers(geo::gimbals_in<double>(g.angles));
    caught_sign += distance(geo::nine_elements_small_angle(-g.delta, res),
                            enclose(g, orc::DpForm::small_angle)) > tol;
    caught_form += distance(geo::nine_elements_small_angle(g.delta, res),
                            enclose(g, orc::DpForm::exact)) > tol;
  }
  EXPECT_EQ(caught_sign, relevant);
  EXPECT_EQ(caught_form, relevant);  // CDP = 1 against cos δ: δ²/2 >= 5e-7 >> 4e-14
}

}  // namespace
