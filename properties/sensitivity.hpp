#pragma once
// The LOS-rate sensitivity λ of a variant, measured from its own accept decision rather
// than from a formula: the largest angle between the end points that the variant still
// accepts, over the sampling interval. The geometry is the memo's worst case for the
// inner-product test (U3 = V3 = 0): u = (1, 0, 0), v = (cos θ, sin θ, 0) in the
// navigation-base frame, before the DP matrix.
#include <string>

#include "variants/variant.hpp"

namespace dpcheck::properties {

using variants::Mp;

/// How hard to look for a non-monotone accept decision around the boundary found.
/// In exact arithmetic the decision is monotone on [0, π/2]; in T the rounding of the dot
/// or cross product can make it flip more than once near the boundary. Bisection then
/// still finds one transition, and every transition is an equally valid boundary: the
/// scan reports the extent of the mixed region it sees (lowest_reject, highest_accept),
/// so a caller judges the whole region, not just theta_star.
struct ScanOptions {
  /// Coarse scan over θ*·(1 ± coarse_rel_halfwidth), coarse_points per side; 0 = off.
  double coarse_rel_halfwidth = 0.0;
  int coarse_points = 0;
  /// Fine scan: fine_steps consecutive angles per side of the bracket, spaced θ*·u_T
  /// (about half an ulp of sin θ in T, so every distinct rounded input is visited).
  int fine_steps = 32;
};

/// Result of measure_lambda. Angles in rad, λ in deg/s.
struct LambdaMeasurement {
  bool ok = false;   ///< false: the bracket [0, π/2] did not hold; see note
  std::string note;  ///< why ok is false
  Mp theta_lo;       ///< accepted; after bisection adjacent to theta_hi
  Mp theta_hi;       ///< rejected
  Mp theta_star;     ///< (theta_lo + theta_hi) / 2: the measured boundary
  Mp lambda_deg_s;   ///< theta_star / interval
  double lambda_deg_s_value = 0.0;
  int iterations = 0;  ///< bisection steps taken
  int scan_points = 0;
  /// Scanned angles decided against monotonicity: rejected below theta_lo or accepted
  /// above theta_hi. Zero means no non-monotonicity was seen (not a proof there is none).
  int scan_violations = 0;
  Mp lowest_reject;   ///< smallest rejected angle seen: theta_hi if monotone
  Mp highest_accept;  ///< largest accepted angle seen: theta_lo if monotone
  Mp interval_s;

  bool monotone() const { return scan_violations == 0; }
};

/// Converts an angle over interval_s seconds to deg/s.
Mp rad_over_interval_to_deg_s(const Mp& theta_rad, const Mp& interval_s);

/// The variant's accept decision for the worst-case pair at angle theta: cos θ and sin θ
/// are computed in Mp and rounded once into T (exact geometry in flight precision); the
/// DP matrix is the variant's own for delta (already in T), the thresholds make_thresholds.
template <class T>
bool accepts_at(const variants::Entry& e, const T& delta, const variants::Thresholds<T>& th,
                const Mp& theta);

/// Measures λ of variant e in scalar T by bisection of θ on [0, π/2] on e's own accept
/// decision. delta, tol12 and interval are exact decimals (validated by the caller);
/// delta and TOL12 are rounded into T once, as flight software would hold them. Bisection
/// stops when the bracket is below θ·u_T/1024 (u_T = unit roundoff of T), far finer than
/// the finest step of the rounded inputs, or when Mp cannot split it further.
template <class T>
LambdaMeasurement measure_lambda(const variants::Entry& e, const std::string& delta_decimal,
                                 const std::string& tol12_decimal,
                                 const std::string& interval_decimal, const ScanOptions& scan = {});

extern template bool accepts_at<float>(const variants::Entry&, const float&,
                                       const variants::Thresholds<float>&, const Mp&);
extern template bool accepts_at<double>(const variants::Entry&, const double&,
                                        const variants::Thresholds<double>&, const Mp&);
extern template bool accepts_at<long double>(const variants::Entry&, const long double&,
                                             const variants::Thresholds<long double>&, const Mp&);
extern template bool accepts_at<Mp>(const variants::Entry&, const Mp&,
                                    const variants::Thresholds<Mp>&, const Mp&);
extern template LambdaMeasurement measure_lambda<float>(const variants::Entry&, const std::string&,
                                                        const std::string&, const std::string&,
                                                        const ScanOptions&);
extern template LambdaMeasurement measure_lambda<double>(const variants::Entry&, const std::string&,
                                                         const std::string&, const std::string&,
                                                         const ScanOptions&);
extern template LambdaMeasurement measure_lambda<long double>(const variants::Entry&,
                                                              const std::string&,
                                                              const std::string&,
                                                              const std::string&,
                                                              const ScanOptions&);
extern template LambdaMeasurement measure_lambda<Mp>(const variants::Entry&, const std::string&,
                                                     const std::string&, const std::string&,
                                                     const ScanOptions&);

}  // namespace dpcheck::properties
