#pragma once
// The simulation behind Figure 2's ε_mean (analysis/los_simulation.hpp measures it) fed from
// the configuration: ρ_ref and TOL12 from verify/memo_inputs.hpp (the oracle), the seed and
// the pair count from the configuration. Its definition in words is
// narrative::simulation_definition(simulation_setup(c), ρ_ref).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/los_simulation.hpp"
#include "analysis/pair_sampler.hpp"
#include "narrative/memo_figures.hpp"
#include "variants/types.hpp"
#include "verify/config.hpp"
#include "verify/memo_inputs.hpp"
#include "verify/progress.hpp"

namespace dpcheck::verify {

using analysis::SimulationPoint;
using analysis::StarPair;
using variants::Mp;

/// Angle ρ_ref below which the simulation draws true LOS angles: the reference case's ideal
/// limit acos(TOL12) = λ_ideal · interval (eq. (4)), from the oracle.
Mp simulation_rho_ref(const Config& c);

/// The configuration's simulation_pairs pairs (analysis::simulation_pairs, run seed c.seed).
std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref);

/// The variant the simulation and Figures 1-2 run: the flight software as built.
inline constexpr variants::Design kAsBuiltDesign = variants::Design::approx_dp;
/// The production variant of that design (the first registered with its traits); throws
/// std::runtime_error when there is none.
const variants::Entry& as_built();

/// Runs the pairs through approx_dp in double at each δ (decimal text).
std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress = {});

/// What Figure 2's caption says of the simulation (narrative::simulation_definition).
narrative::SimulationSetup simulation_setup(const Config& c);

}  // namespace dpcheck::verify
