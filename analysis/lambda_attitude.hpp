#pragma once
// λ as a function of the outer roll angle (issue 10, item 4), measured from each variant's
// own accept decisions through TNB_CL, for both trackers, beside the value derived in
// oracle/chain.hpp (symmetric_pair_limit_rad). Only the outer roll acts before the DP
// matrix, so the other gimbals are held at fixed, labelled values.
#include <array>
#include <string>
#include <vector>

#include "geometry/trackers.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

struct AttitudeConfig {
  double delta_rad = 0.002;
  std::string tol12_decimal;
  double interval_s = 3.2;
  int outer_roll_steps = 72;  ///< the grid: 360°/steps apart, from 0° to 360° inclusive
  /// Pitch, inner roll, azimuth (rad) while the outer roll turns (assumption: any values
  /// give the same λ; these are not special angles, so the whole chain takes part).
  std::array<double, 3> other_gimbals_rad{0.4, 0.003, -1.1};
};

struct LambdaPoint {
  double outer_roll_deg = 0;
  double lambda_deg_s = 0;   ///< from the variant's decisions in double (bisection)
  double derived_deg_s = 0;  ///< approx_dp's derived value, or λ_ideal for the fixes
  double window_rel = 0;     ///< the derived window (relative) the two must agree within
};

struct LambdaAttitude {
  std::string variant;
  std::string tracker;  ///< "-Y" or "-Z"
  std::vector<LambdaPoint> points;
  double worst_deg_s = 0;  ///< max over the grid
  double worst_outer_roll_deg = 0;
  double mean_deg_s = 0;  ///< mean over outer roll uniform on the circle (grid without 360°)
  double derived_worst_deg_s = 0, derived_mean_deg_s = 0;
  double at0_deg_s = 0, at90_deg_s = 0;
  double max_rel_dev = 0;  ///< max |measured/derived − 1| over the grid
  bool checked = false;    ///< derived value known for this variant (approx_dp, exact_dp)
  bool within_window = true;
  /// Grid points where λ is NaN: the variant's decision does not bracket a boundary in
  /// [0, 0.1] rad (a parallel pair rejected, or a pair 0.1 rad apart accepted). When any
  /// is, the worst case and the mean over the grid are NaN too: not measurable (such points
  /// leave max_rel_dev and within_window alone: they judge the points that were measured).
  int not_measurable = 0;
};

/// The largest separation (rad) of a pair symmetric about tracker t's boresight along the
/// field's h axis that variant e accepts through the chain at outer roll φ (rad), in double.
double accepted_limit_rad(const variants::Entry& e, geometry::Tracker t, double outer_roll,
                          const AttitudeConfig& c);

/// λ versus outer roll for every variant and both trackers.
std::vector<LambdaAttitude> lambda_vs_outer_roll(const AttitudeConfig& c,
                                                 const std::vector<const variants::Entry*>& vs);

}  // namespace dpcheck::analysis
