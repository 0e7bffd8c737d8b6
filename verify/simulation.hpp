#pragma once
// The simulation behind Figure 2's ε_mean, which the memo does not describe (FACTS.md,
// "Not in the memo"): its definition is simulation_definition(). Its inputs come from
// verify/memo_inputs.hpp (TOL12, the memo at a δ) and analysis/pair_sampler.hpp (the
// random pairs and their true angles).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/pair_sampler.hpp"
#include "variants/types.hpp"
#include "verify/config.hpp"
#include "verify/memo_inputs.hpp"
#include "verify/progress.hpp"

namespace dpcheck::verify {

using variants::Mp;

/// The simulation's star pairs, independent of δ (the same pairs are run at every δ, so
/// the Figure 2 curve is free of sampling noise between its points).
struct StarPair {
  std::array<double, 3> u;  ///< first end point, nav base, before the DP matrix
  std::array<double, 3> v;  ///< last end point
  double true_angle_rad;    ///< the angle between u and v as stored (see true_angle)
};

/// Angle ρ_ref below which the simulation draws true LOS angles: the reference case's ideal
/// limit acos(TOL12) = λ_ideal · interval (eq. (4)), from the oracle.
Mp simulation_rho_ref(const Config& c);

/// simulation_pairs pairs: u uniform on the sphere, direction of motion uniform around u,
/// true angle uniform on [0, rho_ref]; drawn in Mp, stored rounded to double.
std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref);

/// Figure 2's simulated LOS-rate test error at one δ.
struct SimulationPoint {
  std::string delta_decimal;
  double delta_rad = 0;
  int pairs = 0;
  double mean_error_rad = 0;  ///< ε_mean
  double max_error_rad = 0;
  int cosines_above_one = 0;  ///< pairs whose computed cosine exceeded 1 (angle read as 0)
  double fraction_above_one = 0;
  /// ε_mean over the pairs whose computed cosine stayed <= 1 (0 when there are none).
  double mean_error_unclamped_rad = 0;
};

/// The variant the simulation runs: the flight software as built.
inline constexpr std::string_view kAsBuiltVariant = variants::role::approx_dp;

/// Runs the pairs through approx_dp in double at each δ (decimal text).
std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress = {});

/// The simulation's definition in words, with its parameters, for the caption of Figure 2.
std::string simulation_definition(const Config& c, const Mp& rho_ref);

}  // namespace dpcheck::verify
