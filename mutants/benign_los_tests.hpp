#pragma once
// Benign candidates of the LOS rate test: the same decision written another way. Each is
// exact where the test operates (TOL12 in the requirements' domain, [1/2, 1)) or differs
// from the production test only by the rounding of U·V, inside its derived budget.
#include <cmath>
#include <type_traits>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::LosKind;
using variants::Thresholds;
using variants::Vec3;

namespace benign {

/// An inner-product test whose U·V is computed by Dot and compared strictly.
template <class Dot>
struct DotTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return Dot::dot(u, v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return Dot::dot(u, v) > th.tol12;
  }
};

/// Summed z first: any order is within the same 3-term bound (budgets.hpp's γ₃).
struct ReversedDot {
  template <class T>
  static T dot(const Vec3<T>& u, const Vec3<T>& v) {
    return (u(2) * v(2) + u(1) * v(1)) + u(0) * v(0);
  }
};

/// Fused multiply-adds: fewer roundings than the plain sum.
struct FmaDot {
  template <class T>
  static T dot(const Vec3<T>& u, const Vec3<T>& v) {
    if constexpr (std::is_floating_point_v<T>) {
      return std::fma(u(0), v(0), std::fma(u(1), v(1), u(2) * v(2)));
    } else {
      return u(0) * v(0) + u(1) * v(1) + u(2) * v(2);
    }
  }
};

/// Accumulated in long double and rounded once into T (float and double): at most one
/// rounding of T beyond an almost exact sum. In long double and mp50, T's own sum.
struct WideDot {
  template <class T>
  static T dot(const Vec3<T>& u, const Vec3<T>& v) {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
      using L = long double;
      return static_cast<T>(L(u(0)) * L(v(0)) + L(u(1)) * L(v(1)) + L(u(2)) * L(v(2)));
    } else {
      return u.dot(v);
    }
  }
};

/// accept = !(U·V <= TOL12): the same predicate for every non-NaN value.
struct NotLessEqualTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return !(u.dot(v) <= th.tol12);
  }
};

/// The versine form 1 − U·V < 1 − TOL12. For TOL12 in [1/2, 1], 1 − TOL12 is exact
/// (Sterbenz), and so is 1 − U·V for U·V in [1/2, 2]; for U·V < 1/2, 1 − U·V rounds to at
/// least 1/2 >= 1 − TOL12 and the pair is rejected, as U·V > TOL12 rejects it. So the
/// decision equals U·V > TOL12 for every TOL12 in [1/2, 1); below 1/2 it is not exact
/// (1 − x rounds), which no LOS rate limit needs.
struct VersineTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return T(1) - u.dot(v) < T(1) - th.tol12;
  }
};

/// >= where the memo says >: the same decision except when U.V equals TOL12 exactly, a tie
/// within one unit of rounding at the limit. Which way a tie goes has no engineering effect
/// (lambda moves by less than one step of T); it was the mutant mut_threshold_ge until
/// P-DECIDE-RULE judged at the last unit (issue 20, item 6).
struct GreaterEqualTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return u.dot(v) >= th.tol12;
  }
};

/// The versine form with <=: the tie 1 - U.V = 1 - TOL12 accepted, as GreaterEqualTest.
struct VersineLessEqualTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return T(1) - u.dot(v) <= T(1) - th.tol12;
  }
};

/// The cross-product test's hemisphere guard copied into the inner-product test: U·V > 0
/// and U·V > TOL12, the same decision for every TOL12 >= 0.
struct GuardedInnerProductTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    const T x = u.dot(v);
    return x > T(0) && x > th.tol12;
  }
};

/// |U×V| through Eigen's cross().norm() (packet order of the squares).
struct EigenNormCrossTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return u.cross(v).norm();
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return u.dot(v) > T(0) && los_value(u, v) < th.sin_tol;
  }
};

/// The cross product written out by hand, squares summed x first, guard tested first.
struct HandCrossTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    using std::sqrt;
    const T cx = u(1) * v(2) - u(2) * v(1);
    const T cy = u(2) * v(0) - u(0) * v(2);
    const T cz = u(0) * v(1) - u(1) * v(0);
    return sqrt(cx * cx + (cy * cy + cz * cz));
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    if (!(u.dot(v) > T(0))) return false;
    return los_value(u, v) < th.sin_tol;
  }
};

}  // namespace benign

struct OkReversedDot
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::DotTest<benign::ReversedDot>> {
  static constexpr std::string_view name = "ok_exact_dot_reversed";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp summing U.V from z to x";
};
DPCHECK_REGISTER_BENIGN(210, OkReversedDot);

struct OkFmaDot
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::DotTest<benign::FmaDot>> {
  static constexpr std::string_view name = "ok_exact_fma_dot";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp computing U.V with fused multiply-adds";
};
DPCHECK_REGISTER_BENIGN(220, OkFmaDot);

struct OkWideDot
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::DotTest<benign::WideDot>> {
  static constexpr std::string_view name = "ok_exact_wide_dot";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accumulating U.V in long double, rounded once, then compared";
};
DPCHECK_REGISTER_BENIGN(230, OkWideDot);

struct OkNotLessEqual : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::NotLessEqualTest> {
  static constexpr std::string_view name = "ok_exact_not_le";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp accepting when !(U.V <= TOL12)";
};
DPCHECK_REGISTER_BENIGN(240, OkNotLessEqual);

struct OkVersine : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::VersineTest> {
  static constexpr std::string_view name = "ok_exact_versine";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accepting when 1 - U.V < 1 - TOL12 (exact for TOL12 in [1/2, 1))";
};
DPCHECK_REGISTER_BENIGN(250, OkVersine);

struct OkGreaterEqual : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::GreaterEqualTest> {
  static constexpr std::string_view name = "ok_exact_threshold_ge";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accepting when U.V >= TOL12 (not >): differs only at a tie, within one unit at "
      "the limit (was mut_threshold_ge)";
};
DPCHECK_REGISTER_BENIGN(252, OkGreaterEqual);

struct OkVersineLessEqual
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::VersineLessEqualTest> {
  static constexpr std::string_view name = "ok_exact_versine_le";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accepting when 1 - U.V <= 1 - TOL12: the versine form breaking ties the other "
      "way (was mut_versine_le)";
};
DPCHECK_REGISTER_BENIGN(254, OkVersineLessEqual);

struct OkGuarded
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, benign::GuardedInnerProductTest> {
  static constexpr std::string_view name = "ok_exact_hemisphere_guard";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp accepting when U.V > 0 and U.V > TOL12 (the same for TOL12 >= 0)";
};
DPCHECK_REGISTER_BENIGN(260, OkGuarded);

struct OkEigenNormCross
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, benign::EigenNormCrossTest> {
  static constexpr std::string_view name = "ok_cross_eigen_norm";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product with |UxV| as Eigen's cross().norm(), guard tested first";
};
DPCHECK_REGISTER_BENIGN(270, OkEigenNormCross);

struct OkHandCross : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, benign::HandCrossTest> {
  static constexpr std::string_view name = "ok_cross_by_hand";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product with UxV written out by component and the squares summed in another order";
};
DPCHECK_REGISTER_BENIGN(280, OkHandCross);

}  // namespace dpcheck::mutants
