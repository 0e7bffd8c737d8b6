#pragma once
// Mutants wrong only in the flight arithmetic (issue 20, item 5): the code the AP-101 build
// runs differs from the ground (IEEE) build's, which is the production variant itself. A
// gate judged in IEEE only passes them; they are judged in hfp32 and hfp64 only, where they
// must be caught (tests/mutants also checks they are not caught in double).
#include <array>
#include <cmath>

#include "mutants/registry.hpp"
#include "variants/building_blocks.hpp"
#include "variants/decimal.hpp"  // is_hfp_v

namespace dpcheck::mutants {

namespace vb = variants::blocks;
using variants::Mat3;
using variants::Thresholds;
using variants::Vec3;

namespace blocks {

/// The flight build unitizes with a reciprocal root taken from a 12-bit estimate (a table
/// look-up whose Newton refinement was left out): |U| is off by up to 2^-12 = 2.4e-4, some
/// 240 hfp32 units, where HAL/S UNIT is good to one. The ground build calls UNIT.
struct FlightEstimatedRootEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    const Vec3<T> r = dp * v;
    if constexpr (variants::is_hfp_v<T>) {
      int e = 0;
      const double m = std::frexp(1.0 / std::sqrt(static_cast<double>(r.dot(r))), &e);
      return r * T(std::ldexp(std::floor(std::ldexp(m, 12)), e - 12));
    } else {
      return vb::hal_unit(r);
    }
  }
};

/// The flight build compares U.V with TOL12 after clearing the last two hex digits of U.V's
/// fraction (a compare on the leading digits only): U.V truncated by up to 16^-4 = 1.5e-5
/// in hfp32 and 16^-12 = 3.6e-15 in hfp64, beyond the rounding margin of U.V there (~1.0e-5
/// and ~2.6e-15), and lambda up by as many as 256 steps of the short format at TOL12. The
/// ground build compares U.V itself. (One digit lost, 16^-5, lies inside the margin: its
/// effect, up to 16 steps of lambda, is for R-LOS-SENS's tolerance, not for a decision.)
struct FlightShortCompareTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    const T x = u.dot(v);
    if constexpr (variants::is_hfp_v<T>) {
      using Word = typename T::Word;
      return T::from_bits(x.bits() & ~Word(0xff)) > th.tol12;
    } else {
      return x > th.tol12;
    }
  }
};

}  // namespace blocks

inline constexpr std::string_view kGroundBuildIsProduction =
    "float, double, long-double and mp50: the ground build's code is the production variant "
    "itself, so there is nothing to catch";

struct FlightEstimatedRoot
    : vb::Assembled<vb::SmallAngleMatrix, blocks::FlightEstimatedRootEndpoints,
                    vb::InnerProductTest> {
  static constexpr std::string_view name = "mut_flight_root_estimate";
  using impersonates = ::dpcheck::variants::UnitizedEndpointsDp;
  static constexpr std::string_view summary =
      "unitized_endpoints whose flight build (hfp) unitizes with a 12-bit reciprocal-root "
      "estimate, |U| off by up to 2.4e-4: only the AP-101 arithmetic runs that code";
  static constexpr auto judged_in = arithmetics::flight;
  static constexpr std::string_view not_judged_why = kGroundBuildIsProduction;
};
DPCHECK_REGISTER_MUTANT(510, FlightEstimatedRoot);

struct FlightShortCompare
    : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, blocks::FlightShortCompareTest> {
  static constexpr std::string_view name = "mut_flight_compare_2_digits_short";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary =
      "exact_dp whose flight build (hfp) compares U.V with TOL12 after clearing U.V's last two "
      "hex digits (up to 1.5e-5 in hfp32): only the AP-101 arithmetic runs that code";
  static constexpr auto judged_in = arithmetics::flight;
  static constexpr std::string_view not_judged_why = kGroundBuildIsProduction;
};
DPCHECK_REGISTER_MUTANT(520, FlightShortCompare);

}  // namespace dpcheck::mutants
