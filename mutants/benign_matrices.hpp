#pragma once
// Benign candidates of the DP matrix: the exact rotation computed another way. Each is a
// correct re-implementation of exact_dp (the "must not be caught" list, registry.hpp):
// its entries differ from cos δ and sin δ by at most a few rounding errors, well inside
// the 4 ulp per function the budgets assume for libm (properties/budgets.hpp).
#include <Eigen/Geometry>
#include <cmath>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::Mat3;
using variants::Vec3;

namespace benign {

/// Eigen's AngleAxis about the z axis: the same entries (the z row is (1 − c) + c, exact
/// by Sterbenz for c in [1/2, 1]).
struct AngleAxisMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    return Eigen::AngleAxis<T>(delta, Vec3<T>::UnitZ()).toRotationMatrix();
  }
};

/// cos δ from sin δ as sqrt((1 − s)(1 + s)): cos δ ≈ 1 − δ²/2 is a benign root of a
/// quantity near 1, within 1.5 u of cos δ (two products' and one root's rounding).
struct CosFromSinMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    using std::sin;
    using std::sqrt;
    const T s = sin(delta);
    const T c = sqrt((T(1) - s) * (T(1) + s));
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

/// The half-angle (Weierstrass) form: t = tan(δ/2), cos δ = (1 − t²)/(1 + t²),
/// sin δ = 2t/(1 + t²). Each entry takes tan's error plus three roundings.
struct HalfAngleMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    using std::tan;
    const T t = tan(delta / T(2));
    const T t2 = t * t;
    const T c = (T(1) - t2) / (T(1) + t2);
    const T s = (T(2) * t) / (T(1) + t2);
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

}  // namespace benign

struct OkAngleAxis
    : vb::Assembled<benign::AngleAxisMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_exact_angle_axis";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with the rotation built by Eigen::AngleAxis about z";
};
DPCHECK_REGISTER_BENIGN(110, OkAngleAxis);

struct OkCosFromSin
    : vb::Assembled<benign::CosFromSinMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_exact_cos_from_sin";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with CDP computed as sqrt((1 - SDP)(1 + SDP))";
  static constexpr auto judged_in = arithmetics::all_but_hfp64;
  static constexpr std::string_view not_judged_why =
      "hfp64: the DOUBLE square root is the run-time DSQRT as coded, 34 fraction bits "
      "(RT-DSQRT), so CDP from it errs by up to 2^-30 where cos errs by 16^-13: not a correct "
      "rewrite in the long format";
};
DPCHECK_REGISTER_BENIGN(120, OkCosFromSin);

struct OkHalfAngle
    : vb::Assembled<benign::HalfAngleMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "ok_exact_half_angle";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with CDP and SDP from t = tan(d/2): (1 - t^2)/(1 + t^2), 2t/(1 + t^2)";
};
DPCHECK_REGISTER_BENIGN(130, OkHalfAngle);

}  // namespace dpcheck::mutants
