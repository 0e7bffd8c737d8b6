#pragma once
// Generators for the memo's domain, written on rapidcheck's integer primitives rather than
// its real-number generators (which produce no edge values and shrink poorly). Every real
// is a function of integers drawn uniformly, independent of rapidcheck's size parameter,
// and each integer shrinks toward 0, which maps to the simplest geometry: a coordinate
// axis, the V3 = 0 plane, identical end points, δ = 0.002, the STS-1 TOL12.
//
// A case is drawn in four independent parts, each from weighted classes (the weights are
// the caller's, so each property leans toward the inputs that can break it):
//   δ          max (±0.002 exactly), zero, log-uniform |δ| in [2e-12, 0.002], both signs
//   TOL12      STS-1 (λ_ideal = 0.041 deg/s), the edges 0.005 and 0.5 deg/s, log-uniform
//              λ_ideal in [0.005, 0.5] deg/s; TOL12 = cos(λ_ideal · 3.2 s)
//   separation the angle between U and V (see Separation)
//   orientation where the pair lies (see Orientation); for `sphere`, U's own region
// The case's region tag is "<separation>/<orientation>[:<vector region>]/<delta class>".
#include <rapidcheck.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "properties/domain.hpp"
#include "properties/pass_case.hpp"

namespace dpcheck::properties::gen {

/// The angle between the end points U and V.
enum class Separation {
  zero,           ///< V = U
  near_parallel,  ///< log-uniform in [1e-9, 1e-1] rad
  straddle_tol,   ///< acos(TOL12)·(1 ± 10^-x), x uniform in [0.5, 12]: the ideal test's limit
  straddle_eq5,   ///< the same around eq. (5)'s angle acos(TOL12/(1+δ²)): approx_dp's limit
  straddle_eq3,   ///< the same around eq. (3)'s angle atan(|δ|·sqrt(2+δ²)): where cos ρ = 1
  antiparallel,   ///< π − γ, γ log-uniform in [1e-9, 1e-1] rad, or exactly π
  wide,           ///< V independent of U, uniform on the sphere
  /// acos(t_min)·(1 ± 10^-x) for the domain's smallest TOL12 t_min (its largest λ): the
  /// domain's edge; without a bounded domain, the case's own acos(TOL12)
  straddle_domain_edge,
};
inline constexpr int kSeparations = 8;

/// Where the pair lies.
enum class Orientation {
  in_plane,  ///< U3 = V3 = 0 exactly: the memo's worst case for eqs. (2)-(5)
  mirror,    ///< V is U mirrored in the x-y plane (V3 = −U3): the true worst case of P − P̄
  pole_straddle,  ///< U and V on either side of a pole: U1V1 + U2V2 < 0, the stretch shrinks P
  sphere,         ///< U from a VectorRegion, V in a uniformly random direction from U
};
inline constexpr int kOrientations = 4;

/// Where a single vector lies (U of a `sphere` pair).
enum class VectorRegion {
  axis,        ///< ±e1, ±e2, ±e3 exactly
  plane,       ///< V3 = 0 exactly: eq. (1)'s case
  pole,        ///< colatitude log-uniform in [1e-9, 1e-1] rad
  ring45,      ///< elevation ±45° ± log-uniform [1e-9, 1e-1] rad: the true maximum of the
               ///< direction error (finding F-1)
  near_plane,  ///< elevation log-uniform in [1e-12, 1e-1] rad, either sign
  uniform,     ///< uniform on the sphere (z uniform in [−1, 1], azimuth uniform)
};
inline constexpr int kVectorRegions = 6;

enum class DeltaClass { max, zero, log_uniform };
inline constexpr int kDeltaClasses = 3;

enum class TolClass { sts1, edge, log_uniform };
inline constexpr int kTolClasses = 3;

std::string_view name(Separation s);
std::string_view name(Orientation o);
std::string_view name(VectorRegion r);
std::string_view name(DeltaClass d);

/// Relative weights per class, indexed by the enums above; 0 excludes a class.
struct Weights {
  std::array<int, kSeparations> separation{4, 6, 6, 4, 3, 2, 3};
  std::array<int, kOrientations> orientation{3, 2, 1, 6};
  std::array<int, kVectorRegions> vector_region{1, 3, 1, 3, 1, 4};
  std::array<int, kDeltaClasses> delta{4, 1, 5};
  std::array<int, kTolClasses> tol{3, 1, 6};
};

/// The interval between the first and last of the 21 samples (memo section 2.2).
inline constexpr double kIntervalS = 3.2;
/// The memo's STS-1 ideal sensitivity, deg/s (eq. (4)).
inline constexpr double kSts1LambdaDegS = 0.041;
/// |δ| < 0.002 rad for the Shuttle IMUs (memo section 2.1).
inline constexpr double kDeltaMax = 0.002;

/// TOL12 = cos(λ_ideal · 3.2 s) for λ_ideal in deg/s, rounded to double.
double tol12_from_lambda(double lambda_deg_s);

/// A pass case drawn with the given class weights. The domain sets where
/// straddle_domain_edge lies; every other class draws the same cases whatever the domain.
rc::Gen<PassCase> pass_case(const Weights& w = {}, const Domain& domain = Domain::unrestricted());

/// A unit vector uniform on the sphere (Archimedes: z uniform in [−1, 1], azimuth uniform).
rc::Gen<std::array<double, 3>> uniform_unit_vector();

/// The gimbal angles of a flight-geometry case (issue 10, geometry/conventions.hpp). Every
/// class but `lock_inner` holds the inner roll near null, as flight software does.
enum class GimbalClass {
  null,        ///< all four angles 0: CL = NB
  uniform,     ///< outer roll, pitch, azimuth uniform in [-pi, pi); inner roll near null
  lock_pitch,  ///< pitch at +-pi/2 +- log-uniform [1e-9, 1e-1] rad: outer roll and azimuth align
  lock_inner,  ///< inner roll at +-pi/2 +- log-uniform [1e-9, 1e-1] rad: pitch and azimuth align
  quadrant,    ///< outer roll a multiple of pi/2 (the trackers' extremes of the stretch)
  wrapped,     ///< uniform angles plus 2 pi k, |k| <= 1000: out-of-range angles wrap
};
inline constexpr int kGimbalClasses = 6;
std::string_view name(GimbalClass g);

/// Class weights of a flight-geometry case; the separation, δ and TOL12 classes are those
/// of Weights (orientation and vector region do not apply: the tracker sets where U lies).
struct FlightWeights {
  Weights pass{};
  std::array<int, kGimbalClasses> gimbals{1, 6, 2, 2, 3, 1};
};

/// A flight-geometry case: gimbal angles, a tracker (-Y or -Z, equal odds), U at a
/// position uniform in its 10 deg x 10 deg field (or the boresight), V at the class's
/// separation from U in a uniformly random direction. u and v are the tracker's
/// measurement vectors in the navigation base (geometry/trackers.hpp conventions).
rc::Gen<PassCase> flight_case(const FlightWeights& w = {},
                              const Domain& domain = Domain::unrestricted());

/// A vector from one region (for the generator test and vector-only properties).
rc::Gen<std::array<double, 3>> unit_vector(VectorRegion r);

/// An integer uniform in [0, n), whatever rapidcheck's size; shrinks toward 0.
rc::Gen<std::uint64_t> uniform_index(std::uint64_t n);

}  // namespace dpcheck::properties::gen
