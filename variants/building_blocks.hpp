#pragma once
// The pieces the memo's variants are assembled from. A variant is a struct naming one
// matrix form, one end-point treatment and one LOS test, so a new variant (or a test-only
// mutant) reuses the exact arithmetic of the others except where it differs on purpose.
#include <cmath>

#include "flight/halsrt.hpp"
#include "variants/types.hpp"
#include "variants/variant.hpp"

namespace dpcheck::variants::blocks {

using std::cos;
using std::sin;
using std::sqrt;

// HAL/S's UNIT(V), ABVAL(V) and U*V in every scalar but hfp32, where argument-dependent
// lookup finds flight/halsrt.hpp's run-time routines (VV10S3, VV9S3, VX6S3 as coded, or
// their idealized alternatives by flight::Policy). For the IEEE and multiprecision scalars
// and hfp64 these are the forms the variants have always used.
template <class T>
Vec3<T> hal_unit(const Vec3<T>& r) {
  return r / sqrt(r.dot(r));
}
/// |V|² as three scalars, x, y, z left to right: Eigen's packet dot() would load a
/// just-stored vector as one packet, which stalls on store forwarding (1.6× slower in double).
template <class T>
T hal_abval(const Vec3<T>& c) {
  return sqrt((c(0) * c(0) + c(1) * c(1)) + c(2) * c(2));
}
template <class T>
Vec3<T> hal_cross(const Vec3<T>& u, const Vec3<T>& v) {
  return u.cross(v);
}

/// Flight software as built: the small-angle form, which is not orthogonal.
struct SmallAngleMatrix {
  static constexpr MatrixForm form = MatrixForm::small_angle;
  template <class T>
  static Mat3<T> dp(const T& delta) {
    Mat3<T> m;
    m << T(1), -delta, T(0), delta, T(1), T(0), T(0), T(0), T(1);
    return m;
  }
};

/// The memo's recommendation: the exact rotation, with SDP and CDP as supplied by the
/// ground calibration software (here: the scalar type's own sin and cos).
struct ExactMatrix {
  static constexpr MatrixForm form = MatrixForm::exact;
  template <class T>
  static Mat3<T> dp(const T& delta) {
    const T c = cos(delta);
    const T s = sin(delta);
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

/// End points used as rotated, un-unitized: what the STS-1 LOS rate test does.
struct RawEndpoints {
  static constexpr EndpointForm treatment = EndpointForm::raw;
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    return dp * v;
  }
};

/// End points unitized after rotation, before the LOS test (memo fix 2), as HAL/S UNIT.
struct UnitizedEndpoints {
  static constexpr EndpointForm treatment = EndpointForm::unitized;
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    return hal_unit(r);
  }
};

/// Alignment vector: every variant unitizes it in the aberration correction (memo 2.1).
struct UnitizedAlignment {
  template <class T>
  static Vec3<T> alignment(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    return r / sqrt(r.dot(r));
  }
};

/// cos ρ = U·V, accepted when above TOL12.
struct InnerProductTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return u.dot(v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return u.dot(v) > th.tol12;
  }
};

/// sin ρ = |U×V| (memo fix 3), accepted when below sin(acos TOL12); U·V > 0 rejects the
/// antiparallel half-space where a small sine also occurs.
struct CrossProductTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return hal_abval(hal_cross(u, v));  // HAL/S ABVAL(U*V)
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol && u.dot(v) > T(0);
  }
};

template <class Matrix>
constexpr MatrixForm form_of() {
  if constexpr (requires { Matrix::form; })
    return Matrix::form;
  else
    return MatrixForm::other;
}
template <class Endpoints>
constexpr EndpointForm treatment_of() {
  if constexpr (requires { Endpoints::treatment; })
    return Endpoints::treatment;
  else
    return EndpointForm::other;
}

/// A variant assembled from one matrix form, one end-point treatment and one LOS test; its
/// traits are the pieces' own (a piece that declares none is "other").
/// The end points are samples 1 and 21 of the 21-sample pass (0-based 0 and 20).
template <class Matrix, class Endpoints, class Test, class Alignment = UnitizedAlignment>
struct Assembled : Matrix, Endpoints, Test, Alignment {
  static constexpr Traits traits{form_of<Matrix>(), treatment_of<Endpoints>(), Test::kind};
  using Alignment::alignment;
  using Endpoints::endpoint;
  using Matrix::dp;
  using Test::accepts;
  using Test::kind;
  using Test::los_value;
  static constexpr int first_sample = 0;
  static constexpr int last_sample = 20;
};

}  // namespace dpcheck::variants::blocks
