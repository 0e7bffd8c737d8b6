#pragma once
// Mutants of the LOS rate test itself: the comparison, its precision, its threshold and
// the product it is computed from.
#include <array>
#include <cmath>
#include <limits>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::LosKind;
using variants::Thresholds;
using variants::Vec3;

namespace blocks {

/// U·V and TOL12 both cast to float before the comparison (a single-precision compare
/// left in a wider build); identical to the production test in float itself.
struct FloatCompareInnerProductTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return static_cast<float>(u.dot(v)) > static_cast<float>(th.tol12);
  }
};

/// TOL12 lowered by kUlps ulps of itself (a constant rounded or truncated the wrong way
/// kUlps times). TOL12 lies in [1/2, 1), where one ulp is epsilon/2.
template <int kUlps>
struct BiasedInnerProductTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    const T ulp = std::numeric_limits<T>::epsilon() / T(2);
    return u.dot(v) > th.tol12 - T(kUlps) * ulp;
  }
};

/// The x and y components only: a loop over i < 2 where i < 3 was meant.
struct XyOnlyInnerProductTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return u.template head<2>().dot(v.template head<2>());
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) > th.tol12;
  }
};

/// The cross-product test computing a dot product: the "sine" is U·V.
struct DotForCrossTest {
  static constexpr LosKind kind = LosKind::sine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    return u.dot(v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol && u.dot(v) > T(0);
  }
};

/// sin(acos TOL12) derived on board in float as sqrt(1 - TOL12²) instead of the
/// premission constant: 1 - TOL12² cancels, leaving about two correct digits.
struct FloatSinTolCrossTest : vb::CrossProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    const float t = static_cast<float>(th.tol12);
    const T sin_tol = T(std::sqrt(1.0f - t * t));
    return los_value(u, v) < sin_tol && u.dot(v) > T(0);
  }
};

/// The U·V > 0 guard dropped: antiparallel pairs have a small sine too and are accepted.
struct NoHemisphereCrossTest : vb::CrossProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.sin_tol;
  }
};

/// The inner-product test's threshold pasted into the cross-product test, and the U·V > 0
/// guard dropped: |U×V| < TOL12 accepts every pair short of about 89.7° and every pair
/// beyond 90.3°. Its λ through the chain cannot be measured (no rejected separation below
/// 0.1 rad): a candidate whose measurements are not finite must fail the gate, not the run.
struct Tol12NoGuardCrossTest : vb::CrossProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) < th.tol12;
  }
};

}  // namespace blocks

struct Tol12ComparedInFloat
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, blocks::FloatCompareInnerProductTest> {
  static constexpr std::string_view name = "mut_tol12_float_compare";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp comparing U.V with TOL12 after casting both to float";
  static constexpr auto judged_in = arithmetics::all_but_float_and_hfp32;
  static constexpr std::string_view not_judged_why =
      "float: it is the production test; hfp32: float holds every hfp32 value exactly (24 "
      "bits), so the casts change nothing";
};
DPCHECK_REGISTER_MUTANT(310, Tol12ComparedInFloat);

// 64 ulps of T lie beyond a correct exact_dp's rounding margin for U.V (~26 ulps: the
// lengths and budgets.hpp exact_dot), so P-DECIDE-RULE, P-DECIDE-ORACLE and P-DEGRADATION
// see it. Smaller biases lie inside the margin (issue 20, item 6) and were dropped, not
// moved to the benign list: 4 ulps of T, benign in double, are 32 steps of lambda in hfp32
// (epsilon/2 is 8 of its units at TOL12), which R-LOS-SENS's tolerance must fail.
struct ThresholdBias64
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, blocks::BiasedInnerProductTest<64>> {
  static constexpr std::string_view name = "mut_threshold_64ulp_low";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp with TOL12 lowered by 64 ulps";
  static constexpr std::array judged_in{properties::Scalar::f32, properties::Scalar::f64,
                                        properties::Scalar::f80, properties::Scalar::h32,
                                        properties::Scalar::h64};
  static constexpr std::string_view not_judged_why =
      "mp50: 64 ulps of Mp (1e-48) lie inside its rounding margin (the library allowance is "
      "2048 u), and move lambda by nothing an engineer could see";
};
DPCHECK_REGISTER_MUTANT(335, ThresholdBias64);

struct MissingZ : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, blocks::XyOnlyInnerProductTest> {
  static constexpr std::string_view name = "mut_dot_missing_z";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp whose dot product drops the z terms";
};
DPCHECK_REGISTER_MUTANT(340, MissingZ);

struct DotForCross
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::DotForCrossTest> {
  static constexpr std::string_view name = "mut_dot_for_cross";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary = "cross_product computing U.V where |UxV| was meant";
};
DPCHECK_REGISTER_MUTANT(350, DotForCross);

struct SinTolInFloat
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::FloatSinTolCrossTest> {
  static constexpr std::string_view name = "mut_sin_tol_float";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product with sin(acos TOL12) derived on board in float as sqrt(1-TOL12^2)";
};
DPCHECK_REGISTER_MUTANT(360, SinTolInFloat);

struct NoHemisphereCheck
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::NoHemisphereCrossTest> {
  static constexpr std::string_view name = "mut_no_hemisphere_check";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product without the U.V > 0 guard: antiparallel pairs accepted";
};
DPCHECK_REGISTER_MUTANT(370, NoHemisphereCheck);

struct CrossTol12NoGuard
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::Tol12NoGuardCrossTest> {
  static constexpr std::string_view name = "mut_cross_no_guard";
  using impersonates = ::dpcheck::variants::CrossProduct;
  static constexpr std::string_view summary =
      "cross_product comparing |UxV| with TOL12 (not sin(acos TOL12)), without the U.V > 0 "
      "guard: lambda not measurable";
};
DPCHECK_REGISTER_MUTANT(375, CrossTol12NoGuard);

}  // namespace dpcheck::mutants
