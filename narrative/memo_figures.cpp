#include "narrative/memo_figures.hpp"

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>

#include "analysis/pair_sampler.hpp"
#include "narrative/figure_style.hpp"
#include "reports/number_format.hpp"

namespace dpcheck::narrative {

namespace {

using reports::format_number;

double arcsec(double rad) { return rad * (648000.0 / boost::math::constants::pi<double>()); }

std::string case_label(const analysis::Figure3Case& tc) {
  return tc.name + (tc.assumption ? " (assumption)" : "");
}

std::string flight_caption(const std::vector<analysis::LosErrorPoint>& points,
                           std::vector<analysis::LosErrorPoint>::const_iterator first,
                           const std::string& v) {
  const analysis::LosErrorPoint& last = points.back();
  std::string s =
      "AP-101 hfp32: the same construction with " + v +
      " run in the flight computer's "
      "hexadecimal short format (truncating, guard digit), end points truncated into it. ";
  if (first == points.end())
    return s +
           "At no δ of the grid did it read any angle as zero: truncation shortens the "
           "end points by more than the stretch lengthens them.";
  s += "At δ = " + last.delta_decimal + " rad it reads angles up to " +
       format_number(arcsec(last.measured_hfp32_rad), 4) +
       " arcsec as zero (eq. (3): " + format_number(arcsec(last.eq3_rad), 4) + " arcsec)";
  if (first != points.begin())
    s += "; below δ = " + first->delta_decimal +
         " rad truncation shortens the end points by more than the stretch lengthens them, and "
         "no angle reads as zero (no point is drawn)";
  return s + ".";
}

// Figure 3: colour and line tell the cases (and the AP-101 curves) apart, the marker the
// variant, so that two curves differ in marker or in both colour and line.
constexpr std::array<int, 4> kCaseHues = {4, 3, 1, 6};
constexpr int kFlightHue = 5, kFlightDash = 3;

int case_hue(std::size_t case_index) { return kCaseHues[case_index % kCaseHues.size()]; }
int case_dash(std::size_t case_index) {
  return static_cast<int>(case_index % 3);  // solid, dashed, dotted; dash-dot is the AP-101's
}

}  // namespace

reports::Figure figure1(const analysis::Figure1Data& d, const std::vector<std::string>& grid,
                        int oracle_digits) {
  const std::string& v = d.variant;
  reports::Series eq1{"eq. (1), V3 = 0 (oracle)", false, {}};
  reports::Series meas{v + " measured at V3 = 0 (mp50)", true, {}};
  reports::Series sphere{"true maximum over all directions, finding F-1 (oracle)", false, {}};
  reports::Series meas_sphere{v + " measured at its worst elevation (mp50)", true, {}};
  for (const analysis::DirectionErrorPoint& p : d.points) {
    eq1.points.emplace_back(p.delta_rad, arcsec(p.eq1_rad));
    meas.points.emplace_back(p.delta_rad, arcsec(p.measured_v3_zero_rad));
    sphere.points.emplace_back(p.delta_rad, arcsec(p.sphere_max_rad));
    meas_sphere.points.emplace_back(p.delta_rad, arcsec(p.measured_sphere_max_rad));
  }
  const analysis::DirectionErrorPoint& last = d.points.back();
  const double deg = 180 / boost::math::constants::pi<double>();
  reports::Figure f;
  f.id = "figure-1";
  f.title =
      "Figure 1. Star measurement vector directional error versus the outer roll to pitch gimbal "
      "nonorthogonality angle";
  f.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  f.y_label = "ε, directional error (seconds of arc)";
  f.log_x = f.log_y = true;
  f.series = {eq1, meas, sphere, meas_sphere};
  f.caption =
      "Direction error ε of the unitized alignment vector (memo section 2.1), log-log, " +
      std::to_string(grid.size()) + " values of δ from " + grid.front() + " to " + grid.back() +
      " rad. eq. (1): the memo's ε_max for V3 = 0, from the oracle (certified to " +
      std::to_string(oracle_digits) + " digits). " + v + " measured: the angle between " + v +
      "'s alignment vector for V = (1, "
      "0, 0), computed in mp50, and the exact DP rotation of the same vector (oracle arithmetic, " +
      std::to_string(analysis::kTruthDigits) +
      " digits); largest relative deviation from eq. (1) " +
      format_number(d.max_abs_rel_dev_v3_zero, 3) +
      ". Finding F-1: the memo states ε is greatest for V3 = 0; it is not. The oracle's maximum "
      "over all unit vectors and " +
      v +
      "'s own error maximised over elevation (golden-section "
      "search; peak at " +
      format_number(last.measured_elevation_rad * deg, 6) +
      "° elevation at δ = " + last.delta_decimal +
      " rad, relative deviation from the oracle at most " +
      format_number(d.max_abs_rel_dev_sphere, 3) + ") are " +
      format_number(last.sphere_max_rad / last.eq1_rad, 4) +
      " times eq. (1) there: " + format_number(arcsec(last.sphere_max_rad), 4) + " against " +
      format_number(arcsec(last.eq1_rad), 4) + " arcsec.";
  return f;
}

std::string simulation_definition(const SimulationSetup& s, double rho_ref_rad) {
  return "Simulated ε_mean: the mean of |ρ − ρ̄| over " + std::to_string(s.pairs) +
         " star pairs per δ, each run through " + s.variant +
         " (the flight software as built) in double. "
         "A pair's first end point U is uniform on the unit sphere (navigation-base frame, before "
         "the DP matrix), its direction of motion is uniform around U, and its true LOS angle ρ̄ "
         "is uniform on [0, ρ_ref] (all drawn in mp50) with ρ_ref = acos(TOL12) = λ_ideal · "
         "interval = " +
         format_number(rho_ref_rad, 6) + " rad for the reference case " + s.reference_case +
         " (the largest angle its ideal test accepts); the last end point is V = cos ρ̄·U + "
         "sin ρ̄·W; U and V are rounded once to double, component by component, and ρ̄ is then "
         "the angle between the stored vectors (oracle, " +
         std::to_string(analysis::kTruthDigits) +
         " digits). The same pairs are used at every δ. ρ = acos(U'·V') is the angle implied "
         "by the variant's computed cosine; a computed cosine above 1 (the memo's anomaly) is "
         "read as ρ = 0, the construction of eq. (3), so that pair's error is ρ̄. Pairs drawn "
         "from a generator seeded with " +
         std::to_string(analysis::analysis_seed(s.run_seed, "figure-2-simulation")) +
         " (derived from run seed " + std::to_string(s.run_seed) + ").";
}

reports::Figure figure2(const analysis::Figure2Data& d, const std::vector<std::string>& grid,
                        const SimulationSetup& setup) {
  const std::string& v = d.variant;
  reports::Series eq3{"eq. (3) ε_max (oracle)", false, {}};
  reports::Series meas{v + " measured ε_max, U3 = V3 = 0 (mp50)", true, {}};
  reports::Series mean{"simulated ε_mean, " + v + " in double", false, {}};
  reports::Series flight{v + " measured ε_max, U3 = V3 = 0 (AP-101 hfp32)", true, {}};
  for (std::size_t k = 0; k < d.points.size(); ++k) {
    const analysis::LosErrorPoint& p = d.points[k];
    eq3.points.emplace_back(p.delta_rad, arcsec(p.eq3_rad));
    meas.points.emplace_back(p.delta_rad, arcsec(p.measured_rad));
    mean.points.emplace_back(p.delta_rad, arcsec(d.simulation[k].mean_error_rad));
    // A log axis has no zero: where truncation outweighs the stretch nothing reads as zero.
    if (p.measured_hfp32_rad > 0)
      flight.points.emplace_back(p.delta_rad, arcsec(p.measured_hfp32_rad));
  }
  const analysis::LosErrorPoint& last = d.points.back();
  const analysis::SimulationPoint& last_sim = d.simulation.back();
  reports::Figure f;
  f.id = "figure-2";
  f.title =
      "Figure 2. Star LOS rate test error versus the outer roll to pitch gimbal nonorthogonality "
      "angle";
  f.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  f.y_label = "ε, LOS rate test error (seconds of arc)";
  f.log_x = f.log_y = true;
  const auto first_flight =
      std::find_if(d.points.begin(), d.points.end(),
                   [](const analysis::LosErrorPoint& p) { return p.measured_hfp32_rad > 0; });
  f.series = {eq3, meas, mean};
  if (!flight.points.empty()) f.series.push_back(flight);
  f.caption =
      "Error ε = |ρ − ρ̄| of the LOS angle implied by the computed cosine, log-log, " +
      std::to_string(grid.size()) + " values of δ from " + grid.front() + " to " + grid.back() +
      " rad. eq. (3): ε_max = acos(1/(1 + δ²)), the largest true angle whose computed angle is "
      "zero, from the oracle. " +
      v + " measured ε_max: the same construction run on " + v +
      " in "
      "mp50, by bisection on the true angle of U = (1, 0, 0), V = (cos ρ̄, sin ρ̄, 0) until its "
      "computed cosine falls below 1; largest relative deviation from eq. (3) " +
      format_number(d.max_abs_rel_dev, 3) + ". " + simulation_definition(setup, d.rho_ref_rad) +
      " At δ = " + last.delta_decimal +
      " rad: ε_mean = " + format_number(arcsec(last_sim.mean_error_rad), 4) +
      " arcsec against ε_max = " + format_number(arcsec(last.eq3_rad), 4) + " arcsec, and " +
      format_number(100 * last_sim.fraction_above_one, 3) +
      " % of the pairs had a computed cosine above 1. Finding F-2 (not in the memo): eq. (3) "
      "assumes U3 = V3 = 0, but end points mirrored across the x-y plane (V3 = −U3) stretch the "
      "cosine more; " +
      v + ", measured in that geometry, reads angles up to " +
      format_number(d.max_straddle_excess_rel, 3) + " (relative) larger than eq. (3) as zero. " +
      flight_caption(d.points, first_flight, v);
  return f;
}

reports::Figure figure3(const analysis::Figure3Data& d, const std::vector<std::string>& grid,
                        const std::vector<analysis::Figure3Case>& cases,
                        const std::string& interval_s, const MemoVariants& n) {
  reports::Figure f;
  std::size_t unmeasurable = 0;                // points of a variant whose λ could not be measured
  std::vector<reports::Series> flight_series;  // drawn after every case's IEEE curves
  for (const analysis::LambdaCurve& curve : d.curves) {
    const analysis::Figure3Case& tc = cases[curve.case_index];
    reports::Series s{case_label(tc) + ": " + curve.variant, case_dash(curve.case_index), {}};
    s.hue = case_hue(curve.case_index);
    s.marker = style_of(curve.design).marker;
    for (const analysis::Figure3Point& p : curve.points)
      s.points.emplace_back(p.delta_rad, p.measured_deg_s);
    // The grid points where λ was not measurable count in the label, and are not drawn.
    s.points.insert(s.points.end(), curve.not_measurable,
                    {0.0, std::numeric_limits<double>::quiet_NaN()});
    unmeasurable += omit_unmeasurable(s);
    f.series.push_back(std::move(s));
    if (curve.has_flight) {
      reports::Series h{case_label(tc) + ": " + curve.variant + " (AP-101 hfp32)", kFlightDash,
                        curve.flight_points};
      h.hue = kFlightHue;
      h.marker = style_of(curve.design).marker;
      flight_series.push_back(std::move(h));
    }
  }
  std::string cases_text;
  for (const analysis::Figure3Case& tc : cases)
    cases_text +=
        " " + case_label(tc) + ": TOL12 = " + tc.tol12_decimal +
        (tc.lambda_ideal_deg_s ? " (λ_ideal = " + *tc.lambda_ideal_deg_s + " deg/s)" : "") + ", " +
        (tc.test == "cross_product" ? "cross-product test" : "inner-product test") + "; " +
        tc.note + ".";
  for (auto& s : flight_series) f.series.push_back(std::move(s));
  f.id = "figure-3";
  f.title =
      "Figure 3. LOS rate test sensitivity versus the outer roll to pitch gimbal nonorthogonality "
      "angle";
  f.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  f.y_label = "λ, LOS rate sensitivity (deg/s)";
  f.caption =
      "λ = θ*/interval (interval " + interval_s +
      " s), θ* the largest angle between the end points that a variant still accepts, measured "
      "by bisection on the variant's own accept decision in double at " +
      std::to_string(grid.size()) + " values of δ from 0 to " + grid.back() +
      " rad (worst-case geometry U3 = V3 = 0; δ and TOL12 rounded into double as flight software "
      "holds them). Colour and line mark the case, the marker the variant: " +
      n.approx +
      " (flight "
      "software as built), " +
      n.exact + " and " + n.unitized +
      " (the memo's fixes 1 and 2, which the "
      "memo draws dashed; they coincide), the cross-product test. Curves that coincide within a "
      "pixel are drawn once, and their legend entry names each. Curves marked AP-101 hfp32 "
      "(dash-dot): the same variants in the flight computer's hexadecimal short format "
      "(truncating, one guard digit; flight/hfp.hpp), for the first case." +
      cases_text + " Largest relative deviation from the oracle: " + n.approx + " from eq. (5) " +
      format_number(d.max_abs_rel_dev_eq5, 3) + ", " + n.exact + " and " + n.unitized +
      " from eq. (4) " + format_number(d.max_abs_rel_dev_ideal, 3) + ", " + n.cross +
      " from asin(sin(acos TOL12)/(1 + δ²))/interval (not in the memo; below "
      "λ_ideal, the safe side) " +
      format_number(d.max_abs_rel_dev_cross, 3) + ".";
  if (unmeasurable > 0)
    f.caption += " " + std::to_string(unmeasurable) +
                 " points omitted where a variant's lambda is not measurable (its accept "
                 "decision does not bracket a boundary in [0, pi/2]); its legend says how "
                 "many.";
  return f;
}

}  // namespace dpcheck::narrative
