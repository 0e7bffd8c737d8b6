#pragma once
// Mutants that look like the benign rewrites (benign_*.hpp) but are wrong where the LOS
// rate test operates: the near misses a review of a re-implementation must still catch.
#include <cmath>
#include <limits>

#include "mutants/los_test_mutants.hpp"
#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::LosKind;
using variants::Mat3;
using variants::Thresholds;
using variants::Vec3;

namespace blocks {

/// A sanity guard hard-coded for limits near STS-1's: U·V > 0.9 and U·V > TOL12. Right for
/// TOL12 >= 0.9, wrong for a mission limit in [1/2, 0.9).
struct GuardAt09Test : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    const T x = u.dot(v);
    return x > T(0.9) && x > th.tol12;
  }
};

/// The sine test comparing |U×V|² with sin(acos TOL12): the root left out.
struct SquaredSineCrossTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    const Vec3<T> c = u.cross(v);
    return (c(0) * c(0) + c(1) * c(1)) + c(2) * c(2);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol && u.dot(v) > T(0);
  }
};

/// The exact rotation with its first two rows exchanged: a reflection. It keeps every inner
/// product, so no LOS decision changes, but it turns the alignment vectors.
struct RowsSwappedExactMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    Mat3<T> m = vb::ExactMatrix::dp<T>(delta);
    m.row(0).swap(m.row(1));
    return m;
  }
};

/// The half-angle form without the factor 2 in sin δ = 2t/(1 + t²): not a rotation.
struct HalfAngleMissingTwoMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    using std::tan;
    const T t = tan(delta / T(2));
    const T c = (T(1) - t * t) / (T(1) + t * t);
    const T s = t / (T(1) + t * t);
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

/// The reciprocal root taken in float whatever the scalar: 1/sqrt to 24 bits only.
struct FloatReciprocalRootEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    const float n2 = static_cast<float>(r.dot(r));
    return r * T(1.0f / std::sqrt(n2));
  }
};

}  // namespace blocks

struct GuardAt09 : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, blocks::GuardAt09Test> {
  static constexpr std::string_view name = "mut_guard_cos_0_9";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accepting only when U.V > 0.9 as well: wrong for mission limits below 0.9";
};
DPCHECK_REGISTER_MUTANT(420, GuardAt09);

struct SquaredSine
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::SquaredSineCrossTest> {
  static constexpr std::string_view name = "mut_cross_sine_squared";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product comparing |UxV|^2 (no root) with sin(acos TOL12)";
};
DPCHECK_REGISTER_MUTANT(440, SquaredSine);

struct RowsSwapped
    : vb::Assembled<blocks::RowsSwappedExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_rows_swapped";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with the DP matrix's first two rows swapped (a reflection)";
};
DPCHECK_REGISTER_MUTANT(450, RowsSwapped);

struct HalfAngleMissingTwo
    : vb::Assembled<blocks::HalfAngleMissingTwoMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_half_angle_missing_2";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp's half-angle form with sin d = t/(1 + t^2) (factor 2 lost)";
};
DPCHECK_REGISTER_MUTANT(460, HalfAngleMissingTwo);

struct FloatReciprocalRoot
    : vb::Assembled<vb::SmallAngleMatrix, blocks::FloatReciprocalRootEndpoints,
                    vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_reciprocal_root_float";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints multiplying by 1/sqrt(r.r) computed in float (no-op in float)";
  static constexpr auto judged_in = arithmetics::all_but_float_and_hfp32;
  static constexpr std::string_view not_judged_why =
      "float: it is the production code; hfp32: a float root (2^-24) is finer than hfp32's "
      "own step (u = 1.0e-6), inside its rounding";
};
DPCHECK_REGISTER_MUTANT(470, FloatReciprocalRoot);

}  // namespace dpcheck::mutants
