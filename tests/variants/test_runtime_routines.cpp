// The variants' HAL/S form calls the run-time routines: in hfp32, unitized_endpoints' end
// points are UNIT as VV10S3 computes it and cross_product's |U×V| is ABVAL (VV9S3) of the
// VX6S3 cross product, each selectable against its idealized form (flight::Policy); in hfp64
// likewise UNIT is VV10D3 and |U×V| is VV9D3 of VX6D3 (with DSQRT); in the IEEE and
// multiprecision scalars nothing changed.
#include <gtest/gtest.h>

#include <random>

#include "flight/halsrt.hpp"
#include "variants/registry.hpp"

namespace {

namespace dv = dpcheck::variants;
namespace fl = dpcheck::flight;

template <class T>
dv::Vec3<T> draw(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return dv::Vec3<T>(T(u(g)), T(u(g)), T(u(g)));
}

fl::Policy idealized() {
  fl::Policy p;
  p.sqrt = fl::SqrtModel::exact_truncated;
  p.unit = fl::UnitModel::vv6_dot;
  p.cross = fl::CrossModel::short_ops;
  return p;
}

TEST(RuntimeRoutines, UnitizedEndpointsIsVv10s3InHfp32) {
  const dv::Entry& e = *dv::registry().find("unitized_endpoints");
  const auto& o = e.ops<dv::hfp32>();
  std::mt19937_64 g(1919);
  int differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const dv::hfp32 delta(0.002);
    const dv::Mat3<dv::hfp32> m = o.dp(delta);
    const dv::Vec3<dv::hfp32> v = draw<dv::hfp32>(g);
    const dv::Vec3<dv::hfp32> r = m * v;
    const dv::Vec3<dv::hfp32> coded = o.endpoint(m, v);
    EXPECT_EQ(coded, fl::vv10s3_unit(r));
    const fl::PolicyScope scope(idealized());
    const dv::Vec3<dv::hfp32> ideal = o.endpoint(m, v);
    EXPECT_EQ(ideal, dv::Vec3<dv::hfp32>(r / fl::sqrt_exact_truncated(r.dot(r))));
    differs += ideal != coded ? 1 : 0;
  }
  EXPECT_GT(differs, 0);  // the selection reaches the variant
}

TEST(RuntimeRoutines, CrossProductMagnitudeIsVv9s3OfVx6s3InHfp32) {
  const dv::Entry& e = *dv::registry().find("cross_product");
  const auto& o = e.ops<dv::hfp32>();
  std::mt19937_64 g(1920);
  int differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const dv::Vec3<dv::hfp32> u = draw<dv::hfp32>(g), v = draw<dv::hfp32>(g);
    const dv::hfp32 coded = o.los_value(u, v);
    EXPECT_EQ(coded, fl::vv9s3_abval(fl::vx6s3_cross(u, v)));
    const fl::PolicyScope scope(idealized());
    const dv::Vec3<dv::hfp32> c = u.cross(v);
    const dv::hfp32 ideal = o.los_value(u, v);
    EXPECT_EQ(ideal, fl::sqrt_exact_truncated((c(0) * c(0) + c(1) * c(1)) + c(2) * c(2)));
    differs += ideal != coded ? 1 : 0;
  }
  EXPECT_GT(differs, 0);
}

TEST(RuntimeRoutines, UnitizedEndpointsIsVv10d3InHfp64) {
  const dv::Entry& e = *dv::registry().find("unitized_endpoints");
  const auto& o = e.ops<dv::hfp64>();
  std::mt19937_64 g(1922);
  int differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const dv::Mat3<dv::hfp64> m = o.dp(dv::hfp64(0.002));
    const dv::Vec3<dv::hfp64> v = draw<dv::hfp64>(g);
    const dv::Vec3<dv::hfp64> r = m * v;
    const dv::Vec3<dv::hfp64> coded = o.endpoint(m, v);
    EXPECT_EQ(coded, fl::vv10d3_unit(r));
    const fl::PolicyScope scope(idealized());
    const dv::Vec3<dv::hfp64> ideal = o.endpoint(m, v);
    EXPECT_EQ(ideal, dv::Vec3<dv::hfp64>(r / fl::sqrt_exact_truncated(r.dot(r))));
    differs += ideal != coded ? 1 : 0;
  }
  EXPECT_GT(differs, 1000);  // DSQRT's 34 fraction bits against the 56-bit root
}

TEST(RuntimeRoutines, CrossProductMagnitudeIsVv9d3OfVx6d3InHfp64) {
  const dv::Entry& e = *dv::registry().find("cross_product");
  const auto& o = e.ops<dv::hfp64>();
  std::mt19937_64 g(1923);
  int differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const dv::Vec3<dv::hfp64> u = draw<dv::hfp64>(g), v = draw<dv::hfp64>(g);
    const dv::hfp64 coded = o.los_value(u, v);
    EXPECT_EQ(coded, fl::vv9d3_abval(fl::vx6d3_cross(u, v)));
    const fl::PolicyScope scope(idealized());
    const dv::Vec3<dv::hfp64> c = u.cross(v);
    // VV9D3 sums z, y, x; only the root is selected.
    EXPECT_EQ(o.los_value(u, v),
              fl::sqrt_exact_truncated((c(2) * c(2) + c(1) * c(1)) + c(0) * c(0)));
    differs += o.los_value(u, v) != coded ? 1 : 0;
  }
  EXPECT_GT(differs, 1000);
}

template <class T>
void check_unchanged() {
  using std::sqrt;
  const dv::Entry& ue = *dv::registry().find("unitized_endpoints");
  const dv::Entry& ce = *dv::registry().find("cross_product");
  std::mt19937_64 g(1921);
  for (int i = 0; i < 200; ++i) {
    const dv::Mat3<T> m = ue.ops<T>().dp(T(0.002));
    const dv::Vec3<T> v = draw<T>(g), w = draw<T>(g);
    const dv::Vec3<T> r = m * v;
    EXPECT_EQ(ue.ops<T>().endpoint(m, v), dv::Vec3<T>(r / sqrt(r.dot(r))));
    const dv::Vec3<T> c = v.cross(w);
    EXPECT_EQ(ce.ops<T>().los_value(v, w), T(sqrt((c(0) * c(0) + c(1) * c(1)) + c(2) * c(2))));
  }
}

TEST(RuntimeRoutines, OtherScalarsUnchanged) {
  check_unchanged<float>();
  check_unchanged<double>();
  check_unchanged<long double>();
  check_unchanged<dv::Mp>();
}

}  // namespace

// Why unitized_endpoints decides otherwise than the ideal test in SCALAR (R-LOS-CHAIN, far
// decisions on both sides): the small-angle matrix stretches end points beyond length 1, and
// a root >= 1 lies in the binade whose last hex digit is 16^-5, 16 steps of 16^-6. SQRT as
// coded is within half a unit there, so UNIT leaves |u| off 1 by up to 8 steps and |u|^2 by
// up to 16 (and the quotients' truncation): beyond the 5-step tolerance. Below length 1 the
// root's unit is one step: |u|^2 stays within 2 x 0.5 (the root) + 2 sqrt 3 (three truncated
// quotients, each lowering |u|^2 by under 2 |u_i| 16^-6) = 4.46 steps.
TEST(RuntimeRoutines, UnitizingAVectorLongerThanOneLosesAHexDigit) {
  const dv::Entry& e = *dv::registry().find("unitized_endpoints");
  const auto& o = e.ops<dv::hfp32>();
  const dv::Mat3<dv::hfp32> m = o.dp(dv::hfp32(0.002));
  std::mt19937_64 g(1979);
  std::normal_distribution<double> n(0, 1);
  const long double step = std::ldexp(1.0L, -24);
  long double worst_long = 0, worst_short = 0;
  int longer = 0, shorter = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = n(g), y = n(g), z = n(g), l = std::sqrt(x * x + y * y + z * z);
    const dv::Vec3<dv::hfp32> v(dv::hfp32(x / l), dv::hfp32(y / l), dv::hfp32(z / l));
    const dv::Vec3<dv::hfp32> r = m * v;
    // Each square is exact in a long double; the sum is within 2^-62 of |w|^2.
    auto norm2 = [](const dv::Vec3<dv::hfp32>& w) {
      long double s = 0;
      for (int k = 0; k < 3; ++k)
        s += static_cast<long double>(w(k)) * static_cast<long double>(w(k));
      return s;
    };
    const long double err = std::abs(norm2(o.endpoint(m, v)) - 1) / step;
    if (norm2(r) >= 1) {
      ++longer;
      worst_long = std::max(worst_long, err);
    } else {
      ++shorter;
      worst_short = std::max(worst_short, err);
    }
  }
  ASSERT_GT(longer, 0);
  ASSERT_GT(shorter, 0);
  EXPECT_GT(worst_long, 8) << longer << " vectors longer than 1";
  EXPECT_LE(worst_short, 1 + 2 * std::sqrt(3.0L)) << shorter << " vectors shorter than 1";
}
