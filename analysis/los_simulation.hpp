#pragma once
// The simulation behind Figure 2's ε_mean, which the memo does not describe (FACTS.md,
// "Not in the memo"): random star pairs with their true angles (analysis/pair_sampler.hpp),
// run through one variant in double at each δ. A measurement: its inputs are plain values
// (verify/simulation.hpp takes them from the configuration and the oracle) and its result is
// data (verify/figures.cpp draws it, with the definition in words).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "variants/types.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

using variants::Mp;

/// The simulation's star pairs, independent of δ (the same pairs are run at every δ, so
/// the Figure 2 curve is free of sampling noise between its points).
struct StarPair {
  std::array<double, 3> u;  ///< first end point, nav base, before the DP matrix
  std::array<double, 3> v;  ///< last end point
  double true_angle_rad;    ///< the angle between u and v as stored (see true_angle)
};

/// n pairs: u uniform on the sphere, direction of motion uniform around u, true angle
/// uniform on [0, rho_ref]; drawn in Mp from analysis_seed(run_seed, "figure-2-simulation"),
/// stored rounded to double.
std::vector<StarPair> simulation_pairs(std::uint64_t run_seed, int n, const Mp& rho_ref);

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

/// Called after each δ with (done, total).
using SimulationProgress = std::function<void(int done, int total)>;

/// Runs the pairs through variant e in double with thresholds th at each δ (decimal text).
std::vector<SimulationPoint> simulate_los_error(const variants::Entry& e,
                                                const variants::Thresholds<double>& th,
                                                const std::vector<StarPair>& pairs,
                                                const std::vector<std::string>& deltas,
                                                const SimulationProgress& progress = {});

}  // namespace dpcheck::analysis
