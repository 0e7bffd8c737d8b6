#pragma once
// The memo's Figures 1-3 of a run: what the configuration gives the measurements
// (analysis/memo_figures.hpp: the δ grids, the oracle's answers at each δ, the TOL12 cases, the
// simulation), and the figures drawn from them (narrative/memo_figures.hpp). Each figure comes
// with the per-point comparison behind it, so the run can state and gate on the agreement.
#include <string>
#include <vector>

#include "analysis/memo_figures.hpp"
#include "reports/run_record.hpp"
#include "verify/config.hpp"
#include "verify/simulation.hpp"

namespace dpcheck::verify {

using analysis::DirectionErrorPoint;
using analysis::Figure3Point;
using analysis::LambdaCurve;
using analysis::LosErrorPoint;

/// A figure with the measurement it draws.
struct Figure1Result : analysis::Figure1Data {
  reports::Figure figure;
};
struct Figure2Result : analysis::Figure2Data {
  reports::Figure figure;
};
struct Figure3Result : analysis::Figure3Data {
  reports::Figure figure;
};

/// Figure 1 over the log grid of δ (log_delta_grid(delta_max, delta_points)), in arcsec.
Figure1Result figure1(const Config& c, const AnalysisProgress& progress = {});
/// Figure 2 over the log grid of δ, in arcsec.
Figure2Result figure2(const Config& c, const AnalysisProgress& progress = {});
/// Figure 3 over the linear grid of δ: for an inner_product case every cosine-test variant
/// of the registry (approx_dp solid, the fixes dashed), for a cross_product case every
/// sine-test variant (solid, as the memo's bottom curve). Measured in double.
Figure3Result figure3(const Config& c, const AnalysisProgress& progress = {});

struct FigureExtras {
  Figure1Result figure1;
  Figure2Result figure2;
  Figure3Result figure3;
  /// The simulation at the configuration's delta_rad (the requirements' δ).
  SimulationPoint simulation_at_delta;
  /// approx_dp's measured eq. (3)-construction angles at delta_rad (rad, memo_plane and
  /// straddle geometry) and by how much the straddle exceeds the plane (= eq. (3)).
  analysis::Eq3Construction eq3_at_delta;
};

/// Figures 1, 2 and 3 (ids figure-1, figure-2, figure-3); extras, when given, receives the
/// comparisons behind them.
std::vector<reports::Figure> make_figures(const Config& c, FigureExtras* extras = nullptr,
                                          const AnalysisProgress& progress = {});

}  // namespace dpcheck::verify
