#pragma once
// Mutants of the DP matrix: the slips a hand-coded 3x3 invites (sign, index order,
// function order, applying it twice, units, precision of the calibration constants).
#include <boost/math/constants/constants.hpp>
#include <cmath>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::Mat3;

namespace blocks {

/// The small-angle form built for -δ: the off-diagonal signs exchanged.
struct NegatedSmallAngleMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    return vb::SmallAngleMatrix::dp<T>(T(-delta));
  }
};

/// The exact rotation stored column-major where row-major was meant: R(δ)ᵀ = R(-δ).
struct TransposedExactMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    return vb::ExactMatrix::dp<T>(delta).transpose();
  }
};

/// SDP and CDP exchanged: [[sin, -cos, 0], [cos, sin, 0], [0, 0, 1]], a rotation by π/2 - δ.
struct SinCosSwappedExactMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    using std::cos;
    using std::sin;
    const T c = cos(delta);
    const T s = sin(delta);
    Mat3<T> m;
    m << s, -c, T(0), c, s, T(0), T(0), T(0), T(1);
    return m;
  }
};

/// The small-angle matrix applied twice (once in TNB_CL, once again by the caller).
struct SquaredSmallAngleMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    const Mat3<T> m = vb::SmallAngleMatrix::dp<T>(delta);
    return m * m;
  }
};

/// δ (rad) handed to a routine that takes degrees: the rotation is by δ·π/180.
struct DegreesExactMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    // Boost's constants need a binary radix; the hexadecimal formats take π from its text.
    T pi;
    if constexpr (variants::is_hfp_v<T>)
      pi = variants::from_decimal<T>("3.14159265358979323846264338327950288419716939937511");
    else
      pi = boost::math::constants::pi<T>();
    return vb::ExactMatrix::dp<T>(T(delta * pi / T(180)));
  }
};

/// SDP and CDP supplied as single-precision constants to a wider computation.
struct FloatCalibrationExactMatrix {
  template <class T>
  static Mat3<T> dp(const T& delta) {
    const float d = static_cast<float>(delta);
    const T c = T(std::cos(d));
    const T s = T(std::sin(d));
    Mat3<T> m;
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
    return m;
  }
};

}  // namespace blocks

struct DeltaSignFlipped
    : vb::Assembled<blocks::NegatedSmallAngleMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_delta_sign_flipped";
  using impersonates = ::dpcheck::variants::ApproxDp;
  static constexpr std::string_view summary =
      "approx_dp with the sign of delta flipped: [[1,d,0],[-d,1,0],[0,0,1]]";
};
DPCHECK_REGISTER_MUTANT(110, DeltaSignFlipped);

struct TransposedMatrix
    : vb::Assembled<blocks::TransposedExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_transposed";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "exact_dp with the DP matrix transposed (R(-d))";
};
DPCHECK_REGISTER_MUTANT(120, TransposedMatrix);

struct SinCosSwapped
    : vb::Assembled<blocks::SinCosSwappedExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_sin_cos_swapped";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with SDP and CDP swapped: [[sin d,-cos d,0],[cos d,sin d,0],[0,0,1]]";
};
DPCHECK_REGISTER_MUTANT(130, SinCosSwapped);

struct DeltaTwice
    : vb::Assembled<blocks::SquaredSmallAngleMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_delta_twice";
  using impersonates = ::dpcheck::variants::ApproxDp;
  static constexpr std::string_view summary =
      "approx_dp with the DP matrix applied twice (matrix squared)";
};
DPCHECK_REGISTER_MUTANT(140, DeltaTwice);

struct DeltaInDegrees
    : vb::Assembled<blocks::DegreesExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_delta_degrees";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with delta (rad) read as degrees: rotates by d*pi/180";
};
DPCHECK_REGISTER_MUTANT(150, DeltaInDegrees);

struct FloatCalibration
    : vb::Assembled<blocks::FloatCalibrationExactMatrix, vb::RawEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_float_sdp_cdp";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp with SDP and CDP computed in float, then widened (no-op in float)";
  static constexpr auto judged_in = arithmetics::all_but_float_and_hfp32;
  static constexpr std::string_view not_judged_why =
      "float: SDP and CDP are float's own there (the production code); hfp32: float's sin and "
      "cos (2^-24) are finer than hfp32's own step (u = 1.0e-6), inside its rounding";
};
DPCHECK_REGISTER_MUTANT(160, FloatCalibration);

}  // namespace dpcheck::mutants
