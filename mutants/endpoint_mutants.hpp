#pragma once
// Mutants of what happens to a vector after the DP matrix: unitization dropped, done
// wrongly or only half done, and the wrong samples chosen as end points.
#include <cmath>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::LosKind;
using variants::Mat3;
using variants::Thresholds;
using variants::Vec3;

namespace blocks {

/// "Unitized" by dividing by r·r instead of |r|: norm 1/|r|, wrong unless |r| = 1.
struct SquaredNormEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    return r / r.dot(r);
  }
};

/// The aberration correction's unitization left out: the alignment vector keeps the stretch.
struct RawAlignment {
  template <class T>
  static Vec3<T> alignment(const Mat3<T>& dp, const Vec3<T>& v) {
    return dp * v;
  }
};

/// Only U is unitized before the dot product; V goes in as rotated. (The Ops interface
/// rotates both end points alike, so the half-unitization lives in the test.)
struct UnitizedUOnlyInnerProductTest {
  static constexpr LosKind kind = LosKind::cosine;
  template <class T>
  static T los_value(const Vec3<T>& u, const Vec3<T>& v) {
    using std::sqrt;
    return (u / sqrt(u.dot(u))).dot(v);
  }
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return los_value(u, v) > th.tol12;
  }
};

}  // namespace blocks

struct UnitizationDropped
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_unitization_dropped";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints without the unitizing: U and V used as rotated";
  static constexpr auto judged_in = arithmetics::all_but_hfp32;
  static constexpr std::string_view not_judged_why = kStretchBelowHfp32;
};
DPCHECK_REGISTER_MUTANT(210, UnitizationDropped);

struct OnlyUUnitized
    : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, blocks::UnitizedUOnlyInnerProductTest> {
  static constexpr std::string_view name = "mut_only_u_unitized";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints with only U unitized; V enters the dot product stretched";
  static constexpr auto judged_in = arithmetics::all_but_hfp32;
  static constexpr std::string_view not_judged_why = kStretchBelowHfp32;
};
DPCHECK_REGISTER_MUTANT(220, OnlyUUnitized);

struct UnitizeBySquaredNorm
    : vb::Assembled<vb::SmallAngleMatrix, blocks::SquaredNormEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_unitize_by_norm_squared";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints dividing by r.r instead of sqrt(r.r)";
  static constexpr auto judged_in = arithmetics::all_but_hfp32;
  static constexpr std::string_view not_judged_why = kStretchBelowHfp32;
};
DPCHECK_REGISTER_MUTANT(230, UnitizeBySquaredNorm);

struct AlignmentNotUnitized : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints,
                                            vb::InnerProductTest, blocks::RawAlignment> {
  static constexpr std::string_view name = "mut_alignment_not_unitized";
  using impersonates = ::dpcheck::variants::ApproxDp;
  static constexpr std::string_view summary =
      "approx_dp whose alignment vector skips the aberration-correction unitization";
  static constexpr auto judged_in = arithmetics::all_but_hfp32;
  static constexpr std::string_view not_judged_why = kStretchBelowHfp32;
};
DPCHECK_REGISTER_MUTANT(240, AlignmentNotUnitized);

struct LastSampleTwenty : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  // Samples 1 and 20 (1-based): the pass is one interval short, so every rate is
  // underestimated by 1/20 and faster objects pass.
  static constexpr int first_sample = 0;
  static constexpr int last_sample = 19;
  static constexpr std::string_view name = "mut_samples_1_and_20";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp taking its end points from samples 1 and 20 instead of 1 and 21";
  static constexpr auto judged_in = arithmetics::all_but_hfp32;
  static constexpr std::string_view not_judged_why =
      "hfp32: the angle it decides on is 1/20 short (lambda +5.3%, 4.6 steps of the short "
      "format at TOL12), which exceeds hfp32's decision margin (~9u in the cosine) only for "
      "limits above ~0.24 deg/s: the properties resolve it in few of the flight cases (at 200 "
      "cases P-DECIDE-ORACLE did); lambda's tolerance (R-LOS-SENS) is what judges it";
};
DPCHECK_REGISTER_MUTANT(250, LastSampleTwenty);

}  // namespace dpcheck::mutants
