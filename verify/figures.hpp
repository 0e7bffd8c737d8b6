#pragma once
// The memo's Figures 1-3, generated from the variants (their own arithmetic and accept
// decisions) with the oracle's equations beside them for comparison. Each figure comes with
// the per-point comparison behind it, so the orchestrator can state and gate on the agreement.
#include <string>
#include <vector>

#include "analysis/memo_searches.hpp"
#include "analysis/pair_sampler.hpp"
#include "reports/run_record.hpp"
#include "variants/variant.hpp"
#include "verify/config.hpp"
#include "verify/simulation.hpp"

namespace dpcheck::verify {

using analysis::TruthReal;

// The measurements on one variant behind Figures 1 and 2 (alignment_error,
// max_alignment_error, largest_angle_read_as_zero) are in analysis/memo_searches.hpp.
using analysis::alignment_error;
using analysis::ElevationMax;
using analysis::largest_angle_read_as_zero;
using analysis::largest_angle_read_as_zero_hfp32;
using analysis::LosGeometry;
using analysis::max_alignment_error;

// ---- Figure 1: direction error ---------------------------------------------------------

struct DirectionErrorPoint {
  std::string delta_decimal;
  double delta_rad = 0;
  double eq1_rad = 0;                  ///< oracle, eq. (1)
  double measured_v3_zero_rad = 0;     ///< approx_dp in mp50 at V3 = 0
  double rel_dev_v3_zero = 0;          ///< measured / eq. (1) − 1, computed at 80 digits
  double sphere_max_rad = 0;           ///< oracle, true maximum over the sphere (finding F-1)
  double measured_sphere_max_rad = 0;  ///< approx_dp in mp50, maximised over elevation
  double measured_elevation_rad = 0;   ///< where the variant's error peaks
  double rel_dev_sphere = 0;           ///< measured / oracle sphere max − 1
};

struct Figure1Result {
  reports::Figure figure;
  std::vector<DirectionErrorPoint> points;
  double max_abs_rel_dev_v3_zero = 0;
  double max_abs_rel_dev_sphere = 0;
};

/// Figure 1 over the log grid of δ (log_delta_grid(delta_max, delta_points)), in arcsec.
Figure1Result figure1(const Config& c, const AnalysisProgress& progress = {});

// ---- Figure 2: LOS-rate test error -----------------------------------------------------

struct LosErrorPoint {
  std::string delta_decimal;
  double delta_rad = 0;
  double eq3_rad = 0;                ///< oracle, eq. (3)
  double measured_rad = 0;           ///< approx_dp, memo_plane geometry
  double rel_dev = 0;                ///< measured / eq. (3) − 1, at 80 digits
  double measured_straddle_rad = 0;  ///< approx_dp, straddle geometry
  double straddle_excess_rel = 0;    ///< straddle / eq. (3) − 1: by how much eq. (3) is exceeded
  double measured_hfp32_rad = 0;     ///< approx_dp in hfp32, memo_plane geometry (0: none)
};

struct Figure2Result {
  reports::Figure figure;
  std::vector<LosErrorPoint> points;
  std::vector<SimulationPoint> simulation;  ///< same δ as points
  double rho_ref_rad = 0;                   ///< the simulation's upper true angle
  double max_abs_rel_dev = 0;               ///< over points: measured (plane) vs eq. (3)
};

/// Figure 2 over the log grid of δ, in arcsec.
Figure2Result figure2(const Config& c, const AnalysisProgress& progress = {});

// ---- Figure 3: LOS-rate sensitivity ----------------------------------------------------

struct LambdaPoint {
  std::string delta_decimal;
  double delta_rad = 0;
  double measured_deg_s = 0;   ///< properties::measure_lambda<double>
  double reference_deg_s = 0;  ///< the oracle's value for this variant (see LambdaCurve)
  double rel_dev = 0;          ///< measured / reference − 1, from the Mp bisection result
  bool monotone = true;        ///< no non-monotone decision seen around the boundary
};

struct LambdaCurve {
  std::string case_name;
  bool assumption = false;
  std::string test;  ///< inner_product | cross_product
  std::string tol12_decimal;
  std::string variant;
  bool dashed = false;
  /// "eq. (5)" (approx_dp), "eq. (4)" (exact_dp, unitized_endpoints: λ_ideal),
  /// "cross-product bound" (asin(sin(acos TOL12)/(1 + δ²)), not in the memo), or "" (none).
  std::string reference;
  std::vector<LambdaPoint> points;
  double max_abs_rel_dev = 0;
};

struct Figure3Result {
  reports::Figure figure;
  std::vector<LambdaCurve> curves;
  double max_abs_rel_dev_eq5 = 0;    ///< approx_dp vs eq. (5), every inner-product case
  double max_abs_rel_dev_ideal = 0;  ///< exact_dp and unitized_endpoints vs eq. (4)
  double max_abs_rel_dev_cross = 0;  ///< cross_product vs the cross-product bound
};

/// Figure 3 over the linear grid of δ: for an inner_product case every cosine-test variant
/// of the registry (approx_dp solid, the fixes dashed), for a cross_product case every
/// sine-test variant (solid, as the memo's bottom curve). Measured in double.
Figure3Result figure3(const Config& c, const AnalysisProgress& progress = {});

// ---- all three -------------------------------------------------------------------------

struct FigureExtras {
  Figure1Result figure1;
  Figure2Result figure2;
  Figure3Result figure3;
  /// The simulation at the configuration's delta_rad (the requirements' δ).
  SimulationPoint simulation_at_delta;
  /// approx_dp's measured eq. (3)-construction angles at delta_rad (rad, memo_plane and
  /// straddle geometry) and by how much the straddle exceeds the plane (= eq. (3)).
  double eps_los_plane_at_delta_rad = 0;
  double eps_los_straddle_at_delta_rad = 0;
  double eps_los_straddle_excess_rel = 0;
};

/// Removes s's points that are not finite (where a variant's measurement failed: its λ is
/// not measurable there) and, when any were, says so in the label: "(not measurable at N of
/// M points, omitted)". The SVG writer refuses non-finite points, so every figure filters
/// them where its series are assembled. Returns the number removed.
std::size_t omit_unmeasurable(reports::Series& s);

/// The colour and line a variant has in every figure that compares variants (Figures 4 and
/// 5; svg_writer's palette): approx_dp vermillion solid, exact_dp blue dashed,
/// unitized_endpoints green dotted, cross_product orange dash-dot, the ideal test black solid,
/// the derivation sky blue dash-dot-dot. The marker is left to what the figure tells apart.
void style_by_variant(reports::Series& s, std::string_view variant);

/// Figure 5's rate axis fitted to where its curves change: from the last rate at which every
/// curve still has its first value to the first at which every curve has reached its last,
/// points outside dropped, on a linear axis. Returns the [lo, hi] kept.
std::pair<double, double> fit_rate_axis(reports::Figure& f);

/// Figures 1, 2 and 3 (ids figure-1, figure-2, figure-3); extras, when given, receives the
/// comparisons behind them.
std::vector<reports::Figure> make_figures(const Config& c, FigureExtras* extras = nullptr,
                                          const AnalysisProgress& progress = {});

}  // namespace dpcheck::verify
