#pragma once
// What the memo's Figures 1-3 measure, as data: each point of a variant's curve with the
// oracle's value beside it and their relative deviation. The inputs are plain values (the δ
// grid, the oracle's answers at each δ, the variants); verify/figures.cpp feeds them from the
// configuration, and narrative/memo_figures.hpp draws and captions the result.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/los_simulation.hpp"
#include "analysis/memo_searches.hpp"
#include "analysis/step_progress.hpp"
#include "oracle/oracle.hpp"
#include "variants/registry.hpp"

namespace dpcheck::analysis {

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

struct Figure1Data {
  std::string variant;  ///< the variant measured
  std::vector<DirectionErrorPoint> points;
  double max_abs_rel_dev_v3_zero = 0;
  double max_abs_rel_dev_sphere = 0;
};

/// Figure 1 on variant e (the flight software as built) at each δ of grid; answers[k] is the
/// oracle at grid[k] (its eq. (1) and sphere maximum must be certified, else it throws).
Figure1Data measure_figure1(const variants::Entry& e, const std::vector<std::string>& grid,
                            const std::vector<oracle::MemoAnswer>& answers,
                            const StepProgress& progress = {});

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

struct Figure2Data {
  std::string variant;  ///< the variant measured
  std::vector<LosErrorPoint> points;
  std::vector<SimulationPoint> simulation;  ///< same δ as points
  double rho_ref_rad = 0;                   ///< the simulation's upper true angle
  double max_abs_rel_dev = 0;               ///< over points: measured (plane) vs eq. (3)
  double max_straddle_excess_rel = 0;       ///< over points, and at least 0
};

/// Figure 2 on variant e at each δ of grid (answers as for Figure 1, eq. (3) certified), with
/// the simulation already run at the same δ.
Figure2Data measure_figure2(const variants::Entry& e, const std::vector<std::string>& grid,
                            const std::vector<oracle::MemoAnswer>& answers,
                            std::vector<SimulationPoint> simulation, double rho_ref_rad,
                            const StepProgress& progress = {});

// ---- Figure 3: LOS-rate sensitivity ----------------------------------------------------

/// One TOL12 case as Figure 3 needs it.
struct Figure3Case {
  std::string name;
  bool assumption = false;
  std::string test;  ///< inner_product | cross_product
  std::string note;
  std::optional<std::string> lambda_ideal_deg_s;  ///< as configured, when it was
  std::string tol12_decimal;
  std::vector<oracle::MemoAnswer> answers;  ///< the oracle at each δ of the grid
};

struct Figure3Point {
  std::string delta_decimal;
  double delta_rad = 0;
  double measured_deg_s = 0;   ///< properties::measure_lambda<double>
  double reference_deg_s = 0;  ///< the oracle's value for this variant (see LambdaCurve)
  double rel_dev = 0;          ///< measured / reference − 1, from the Mp bisection result
  bool monotone = true;        ///< no non-monotone decision seen around the boundary
};

struct LambdaCurve {
  std::size_t case_index = 0;  ///< into the cases measured
  std::string case_name;
  bool assumption = false;
  std::string test;  ///< inner_product | cross_product
  std::string tol12_decimal;
  std::string variant;
  variants::Design design = variants::Design::generic;
  bool dashed = false;
  /// "eq. (5)" (approx_dp), "eq. (4)" (exact_dp, unitized_endpoints: λ_ideal),
  /// "cross-product bound" (asin(sin(acos TOL12)/(1 + δ²)), not in the memo), or "" (none).
  std::string reference;
  std::vector<Figure3Point> points;  ///< where λ is measurable
  std::size_t not_measurable = 0;    ///< grid points where it is not
  double max_abs_rel_dev = 0;
  /// The same variant in the AP-101's short format (hfp32), measurable points only, for the
  /// first case; empty otherwise.
  bool has_flight = false;
  std::vector<std::pair<double, double>> flight_points;  ///< (δ rad, λ deg/s)
};

struct Figure3Data {
  std::vector<LambdaCurve> curves;
  double max_abs_rel_dev_eq5 = 0;    ///< approx_dp vs eq. (5), every inner-product case
  double max_abs_rel_dev_ideal = 0;  ///< exact_dp and unitized_endpoints vs eq. (4)
  double max_abs_rel_dev_cross = 0;  ///< cross_product vs the cross-product bound
};

/// Figure 3 over grid (linear in δ): for an inner_product case every cosine-test variant of
/// reg, for a cross_product case every sine-test variant, measured in double against the
/// oracle's reference for its design; in hfp32 too for the first case.
Figure3Data measure_figure3(const variants::Registry& reg, const std::vector<std::string>& grid,
                            const std::vector<Figure3Case>& cases, const std::string& interval_s,
                            const StepProgress& progress = {});

// ---- at the requirements' δ ------------------------------------------------------------

/// approx_dp's measured eq. (3)-construction angles at one δ (rad, memo_plane and straddle
/// geometry) and by how much the straddle exceeds the plane.
struct Eq3Construction {
  double plane_rad = 0;
  double straddle_rad = 0;
  double straddle_excess_rel = 0;
};
Eq3Construction measure_eq3_construction(const variants::Entry& e, const std::string& delta);

}  // namespace dpcheck::analysis
