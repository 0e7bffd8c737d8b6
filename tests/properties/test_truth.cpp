// The properties' ground truth (properties/truth.hpp) is proven on Arb balls: each quantity's
// enclosure is at most kProofRadius wide and its midpoint is what the properties read. These
// tests hold it to an independent evaluation of the same quantities in MPFR at 160 digits
// (oracle::MpfrRung<2>, a different library and precision), show that a precision too low
// to prove 1e-60 is refused rather than passed off, and that exact inputs stay exact.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "oracle/backends.hpp"
#include "oracle/memo_equations.hpp"
#include "oracle/real_vec.hpp"
#include "properties/truth.hpp"

namespace {

namespace tr = dpcheck::properties::truth;
using Ref = dpcheck::oracle::MpfrRung<2>;  // 160 digits, MPFR: not the library that proves

dpcheck::properties::PassCase random_case(std::mt19937_64& g) {
  std::uniform_real_distribution<double> unit(-1, 1), small(-0.003, 0.003), tol(0.99, 0.9999999);
  dpcheck::properties::PassCase c;
  c.delta = small(g);
  c.tol12 = tol(g);
  for (auto& x : c.u) x = unit(g);
  for (int i = 0; i < 3; ++i) c.v[i] = c.u[i] + 1e-3 * unit(g);  // pairs a few mrad apart
  return c;
}

// |truth - reference| in the reference's precision.
Ref off(const tr::Hi& t, const Ref& ref) { return abs(Ref(t) - ref); }

// Within the proof radius plus Hi's rounding and the reference's own error (~1e-159).
const Ref kWithin = Ref(tr::kProofRadius) + Ref(1e-80);

}  // namespace

TEST(Truth, PairQuantitiesAgreeWithAnIndependentMpfrEvaluation) {
  namespace eq = dpcheck::oracle::eq;
  std::mt19937_64 g(23);
  for (int i = 0; i < 300; ++i) {
    const auto c = random_case(g);
    const tr::PairTruth t = tr::pair_at(c, tr::kProofBits);
    ASSERT_TRUE(t.certified) << t.note;
    const dpcheck::oracle::RVec3<Ref> u{Ref(c.u[0]), Ref(c.u[1]), Ref(c.u[2])},
        v{Ref(c.v[0]), Ref(c.v[1]), Ref(c.v[2])};
    const Ref one_minus_t = Ref(1) - Ref(c.tol12), d2 = Ref(c.delta) * Ref(c.delta);
    const Ref nn = dpcheck::oracle::norm(u) * dpcheck::oracle::norm(v);
    EXPECT_LE(off(t.theta, dpcheck::oracle::angle_between(u, v)), kWithin) << i;
    EXPECT_LE(off(t.cos_theta, dpcheck::oracle::dot(u, v) / nn), kWithin) << i;
    EXPECT_LE(off(t.nu, dpcheck::oracle::norm(u)), kWithin) << i;
    EXPECT_LE(off(t.theta_tol, acos(Ref(c.tol12))), kWithin) << i;
    EXPECT_LE(off(t.theta_max5, acos((Ref(c.tol12) - d2 / 2) / (1 + d2 / 2))), kWithin) << i;
    EXPECT_LE(off(t.theta_eq5, eq::acos_from_complement((one_minus_t + d2) / (1 + d2))), kWithin)
        << i;
  }
}

TEST(Truth, VectorAndDeltaQuantitiesAgreeWithAnIndependentMpfrEvaluation) {
  namespace eq = dpcheck::oracle::eq;
  std::mt19937_64 g(24);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const double d : {0.002, -0.002, 1e-5, 0.0}) {
    const tr::DeltaTruth t = tr::delta_at(d, tr::kProofBits);
    ASSERT_TRUE(t.certified) << t.note;
    EXPECT_LE(off(t.eq1, eq::eq1(Ref(d))), kWithin) << d;
    EXPECT_LE(off(t.eq3, eq::eq3(Ref(d))), kWithin) << d;
    for (int i = 0; i < 50; ++i) {
      const std::array<double, 3> a{unit(g), unit(g), unit(g)};
      const tr::VectorTruth q = tr::vector_at(d, a, tr::kProofBits);
      ASSERT_TRUE(q.certified) << q.note;
      const dpcheck::oracle::RVec3<Ref> r{Ref(a[0]), Ref(a[1]), Ref(a[2])};
      const auto exact = eq::exact_dp(Ref(d), r);
      EXPECT_LE(off(q.exact.x, exact.x), kWithin);
      EXPECT_LE(off(q.exact.y, exact.y), kWithin);
      EXPECT_LE(off(q.direction_error, eq::direction_error(Ref(d), r)), kWithin);
    }
  }
}

TEST(Truth, APrecisionTooLowToProveTheRadiusIsNotCertified) {
  std::mt19937_64 g(25);
  const auto c = random_case(g);
  // 128 bits give enclosures of about 1e-38: wider than 1e-60, so not certified, and the
  // note names the quantity, the radius and the precision.
  const tr::PairTruth t = tr::pair_at(c, 128);
  EXPECT_FALSE(t.certified);
  EXPECT_NE(t.note.find("enclosure radius"), std::string::npos) << t.note;
  EXPECT_NE(t.note.find("at 128 bits (needed <= 1e-60)"), std::string::npos) << t.note;
  EXPECT_FALSE(tr::vector_at(0.002, c.u, 128).certified);
  // The cached entry point proves it at kProofBits.
  EXPECT_TRUE(tr::pair(c)->certified);
}

TEST(Truth, ExactInputsStayExact) {
  // U = V: the cross product is exactly zero, so is the angle; a ball of exact inputs keeps
  // radius 0 through exact operations and the truth is certified with theta exactly 0.
  dpcheck::properties::PassCase c;
  c.delta = 0.002;
  c.tol12 = 0.9999;
  c.u = c.v = {0.6, 0.0, 0.8};
  const tr::PairTruth t = tr::pair_at(c, tr::kProofBits);
  ASSERT_TRUE(t.certified) << t.note;
  EXPECT_EQ(t.theta, 0);
  EXPECT_EQ(t.sin_theta, 0);
  EXPECT_EQ(t.one_minus_t, tr::Hi(1) - tr::Hi(0.9999));  // Sterbenz: exact
}
