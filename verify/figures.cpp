#include "verify/figures.hpp"

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "oracle/memo_equations.hpp"
#include "oracle/real_vec.hpp"
#include "properties/scalar_units.hpp"
#include "properties/sensitivity.hpp"
#include "reports/number_format.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "verify/require_certified.hpp"

namespace dpcheck::verify {

using analysis::kTruthDigits;
using analysis::to_truth;

namespace {

using R = TruthReal;
using reports::format_number;

/// The production variant of design d (the first registered with its traits).
const variants::Entry& entry(variants::Design d) {
  const variants::Entry* e = variants::registry().first_of(d);
  if (e == nullptr)
    throw std::runtime_error("no variant of design " + std::string(variants::to_string(d)) +
                             " registered");
  return *e;
}

double arcsec(double rad) { return rad * (648000.0 / boost::math::constants::pi<double>()); }

/// measured / reference − 1 at 80 digits, as a double.
double rel_dev(const R& measured, const std::string& reference_decimal) {
  const R ref(reference_decimal);
  if (ref == 0) return measured == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(measured / ref - 1);
}

std::string case_label(const TolCaseConfig& tc) {
  return tc.name + (tc.assumption ? " (assumption)" : "");
}

/// The oracle reference for a variant's measured λ, by its design in the memo (a mutant is
/// held to the reference of the variant it impersonates; a generic design has none).
const oracle::Certified* lambda_reference(variants::Design d, const oracle::MemoAnswer& a,
                                          std::string& name) {
  using variants::Design;
  if (d == Design::approx_dp) {
    name = "eq. (5)";
    return &a.lambda_approx_deg_s;
  }
  if (d == Design::exact_dp || d == Design::unitized_endpoints) {
    name = "eq. (4)";
    return &a.lambda_ideal_deg_s;
  }
  if (d == Design::cross_product) {
    name = "cross-product bound";
    return &a.lambda_cross_deg_s;
  }
  name.clear();
  return nullptr;
}

}  // namespace

std::size_t omit_unmeasurable(reports::Series& s) {
  const std::size_t all = s.points.size();
  const std::size_t omitted = std::erase_if(s.points, [](const std::pair<double, double>& p) {
    return !std::isfinite(p.first) || !std::isfinite(p.second);
  });
  if (omitted > 0)
    s.label += " (not measurable at " + std::to_string(omitted) + " of " + std::to_string(all) +
               " points, omitted)";
  return omitted;
}

namespace {

/// How a design's curves are drawn, in every figure: colour and line (Figures 4 and 5), marker
/// (Figure 3). A generic design keeps the series' default colour and line and gets the fifth
/// marker.
struct DesignStyle {
  bool styled;
  int hue, dash, marker;
};
constexpr DesignStyle style_of(variants::Design d) {
  using variants::Design;
  switch (d) {
    case Design::approx_dp:
      return {true, 5, 0, 0};
    case Design::exact_dp:
      return {true, 4, 1, 1};
    case Design::unitized_endpoints:
      return {true, 3, 2, 2};
    case Design::cross_product:
      return {true, 1, 3, 3};
    case Design::generic:
      break;
  }
  return {false, 0, 0, 4};
}

}  // namespace

void style_by_variant(reports::Series& s, std::string_view variant) {
  // The oracle's own curves by their names; a variant's by its design.
  if (variant == "ideal") {
    s.hue = 0;
    s.dash = 0;
    return;
  }
  if (variant == "derived") {
    s.hue = 2;
    s.dash = 4;
    return;
  }
  if (const DesignStyle st = style_of(variants::registry().design_of(variant)); st.styled) {
    s.hue = st.hue;
    s.dash = st.dash;
  }
}

std::pair<double, double> fit_rate_axis(reports::Figure& f) {
  // Per series: the index of its last point still at its first value and of its first point
  // already at its last value. The kept range spans every series' change, one point either
  // side.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : f.series) {
    const auto& p = s.points;
    if (p.empty()) continue;
    std::size_t a = 0, b = p.size() - 1;
    while (a + 1 < p.size() && p[a + 1].second == p.front().second) ++a;
    while (b > 0 && p[b - 1].second == p.back().second) --b;
    lo = std::min(lo, p[a].first);
    hi = std::max(hi, p[std::max(a, b)].first);
  }
  if (!(lo < hi)) return {lo, hi};
  for (auto& s : f.series)
    std::erase_if(s.points, [&](const auto& p) { return p.first < lo || p.first > hi; });
  f.log_x = false;
  f.x_range = {lo, hi};
  return {lo, hi};
}

Figure1Result figure1(const Config& c, const AnalysisProgress& progress) {
  const auto grid = log_delta_grid(c.delta_max_rad, c.delta_points);
  const variants::Entry& approx = entry(kAsBuiltDesign);
  Figure1Result r;
  reports::Series eq1{"eq. (1), V3 = 0 (oracle)", false, {}};
  reports::Series meas{"approx_dp measured at V3 = 0 (mp50)", true, {}};
  reports::Series sphere{"true maximum over all directions, finding F-1 (oracle)", false, {}};
  reports::Series meas_sphere{"approx_dp measured at its worst elevation (mp50)", true, {}};
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::string& d = grid[k];
    const auto a = memo_at(d, c.tol_cases.front(), c.interval_s);
    const auto& e1 = certified(a.eps_direction_max_rad, "eq. (1)");
    const auto& es = certified(a.eps_direction_sphere_max_rad, "direction-error maximum");
    DirectionErrorPoint p;
    p.delta_decimal = d;
    p.delta_rad = variants::from_decimal<double>(d);
    p.eq1_rad = e1.value;
    const R m = alignment_error(approx, d, {Mp(1), Mp(0), Mp(0)});
    p.measured_v3_zero_rad = static_cast<double>(m);
    p.rel_dev_v3_zero = rel_dev(m, e1.decimal);
    p.sphere_max_rad = es.value;
    const ElevationMax em = max_alignment_error(approx, d);
    p.measured_sphere_max_rad = static_cast<double>(em.error_rad);
    p.measured_elevation_rad = static_cast<double>(em.elevation_rad);
    p.rel_dev_sphere = rel_dev(em.error_rad, es.decimal);
    r.max_abs_rel_dev_v3_zero = std::max(r.max_abs_rel_dev_v3_zero, std::abs(p.rel_dev_v3_zero));
    r.max_abs_rel_dev_sphere = std::max(r.max_abs_rel_dev_sphere, std::abs(p.rel_dev_sphere));
    eq1.points.emplace_back(p.delta_rad, arcsec(p.eq1_rad));
    meas.points.emplace_back(p.delta_rad, arcsec(p.measured_v3_zero_rad));
    sphere.points.emplace_back(p.delta_rad, arcsec(p.sphere_max_rad));
    meas_sphere.points.emplace_back(p.delta_rad, arcsec(p.measured_sphere_max_rad));
    r.points.push_back(p);
    if (progress)
      progress("figure 1: direction error", static_cast<int>(k) + 1, static_cast<int>(grid.size()));
  }
  const DirectionErrorPoint& last = r.points.back();
  const double deg = 180 / boost::math::constants::pi<double>();
  r.figure.id = "figure-1";
  r.figure.title =
      "Figure 1. Star measurement vector directional error versus the outer roll to pitch gimbal "
      "nonorthogonality angle";
  r.figure.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  r.figure.y_label = "ε, directional error (seconds of arc)";
  r.figure.log_x = r.figure.log_y = true;
  r.figure.series = {eq1, meas, sphere, meas_sphere};
  r.figure.caption =
      "Direction error ε of the unitized alignment vector (memo section 2.1), log-log, " +
      std::to_string(grid.size()) + " values of δ from " + grid.front() + " to " + grid.back() +
      " rad. eq. (1): the memo's ε_max for V3 = 0, from the oracle (certified to " +
      std::to_string(kOracleDigits) +
      " digits). approx_dp measured: the angle between approx_dp's alignment vector for V = (1, "
      "0, 0), computed in mp50, and the exact DP rotation of the same vector (oracle arithmetic, " +
      std::to_string(kTruthDigits) + " digits); largest relative deviation from eq. (1) " +
      format_number(r.max_abs_rel_dev_v3_zero, 3) +
      ". Finding F-1: the memo states ε is greatest for V3 = 0; it is not. The oracle's maximum "
      "over all unit vectors and approx_dp's own error maximised over elevation (golden-section "
      "search; peak at " +
      format_number(last.measured_elevation_rad * deg, 6) +
      "° elevation at δ = " + last.delta_decimal +
      " rad, relative deviation from the oracle at most " +
      format_number(r.max_abs_rel_dev_sphere, 3) + ") are " +
      format_number(last.sphere_max_rad / last.eq1_rad, 4) +
      " times eq. (1) there: " + format_number(arcsec(last.sphere_max_rad), 4) + " against " +
      format_number(arcsec(last.eq1_rad), 4) + " arcsec.";
  return r;
}

namespace {

std::string flight_caption(const std::vector<LosErrorPoint>& points,
                           std::vector<LosErrorPoint>::const_iterator first) {
  const LosErrorPoint& last = points.back();
  std::string s =
      "AP-101 hfp32: the same construction with approx_dp run in the flight computer's "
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

}  // namespace

Figure2Result figure2(const Config& c, const AnalysisProgress& progress) {
  const auto grid = log_delta_grid(c.delta_max_rad, c.delta_points);
  const variants::Entry& approx = entry(kAsBuiltDesign);
  Figure2Result r;
  const Mp rho_ref = simulation_rho_ref(c);
  r.rho_ref_rad = static_cast<double>(rho_ref);
  r.simulation = simulate_los_error(c, grid, progress);
  reports::Series eq3{"eq. (3) ε_max (oracle)", false, {}};
  reports::Series meas{"approx_dp measured ε_max, U3 = V3 = 0 (mp50)", true, {}};
  reports::Series mean{"simulated ε_mean, approx_dp in double", false, {}};
  reports::Series flight{"approx_dp measured ε_max, U3 = V3 = 0 (AP-101 hfp32)", true, {}};
  double max_excess = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::string& d = grid[k];
    const auto a = memo_at(d, c.tol_cases.front(), c.interval_s);
    const auto& e3 = certified(a.eps_los_max_rad, "eq. (3)");
    LosErrorPoint p;
    p.delta_decimal = d;
    p.delta_rad = variants::from_decimal<double>(d);
    p.eq3_rad = e3.value;
    const Mp plane = largest_angle_read_as_zero(approx, d, LosGeometry::memo_plane);
    const Mp straddle = largest_angle_read_as_zero(approx, d, LosGeometry::straddle);
    p.measured_rad = static_cast<double>(plane);
    p.rel_dev = rel_dev(to_truth(plane), e3.decimal);
    p.measured_straddle_rad = static_cast<double>(straddle);
    p.straddle_excess_rel = rel_dev(to_truth(straddle), e3.decimal);
    max_excess = std::max(max_excess, p.straddle_excess_rel);
    r.max_abs_rel_dev = std::max(r.max_abs_rel_dev, std::abs(p.rel_dev));
    eq3.points.emplace_back(p.delta_rad, arcsec(p.eq3_rad));
    meas.points.emplace_back(p.delta_rad, arcsec(p.measured_rad));
    mean.points.emplace_back(p.delta_rad, arcsec(r.simulation[k].mean_error_rad));
    p.measured_hfp32_rad =
        static_cast<double>(largest_angle_read_as_zero_hfp32(approx, d, LosGeometry::memo_plane));
    // A log axis has no zero: where truncation outweighs the stretch nothing reads as zero.
    if (p.measured_hfp32_rad > 0)
      flight.points.emplace_back(p.delta_rad, arcsec(p.measured_hfp32_rad));
    r.points.push_back(p);
    if (progress)
      progress("figure 2: LOS rate test error", static_cast<int>(k) + 1,
               static_cast<int>(grid.size()));
  }
  const LosErrorPoint& last = r.points.back();
  const SimulationPoint& last_sim = r.simulation.back();
  r.figure.id = "figure-2";
  r.figure.title =
      "Figure 2. Star LOS rate test error versus the outer roll to pitch gimbal nonorthogonality "
      "angle";
  r.figure.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  r.figure.y_label = "ε, LOS rate test error (seconds of arc)";
  r.figure.log_x = r.figure.log_y = true;
  const auto first_flight =
      std::find_if(r.points.begin(), r.points.end(),
                   [](const LosErrorPoint& p) { return p.measured_hfp32_rad > 0; });
  r.figure.series = {eq3, meas, mean};
  if (!flight.points.empty()) r.figure.series.push_back(flight);
  r.figure.caption =
      "Error ε = |ρ − ρ̄| of the LOS angle implied by the computed cosine, log-log, " +
      std::to_string(grid.size()) + " values of δ from " + grid.front() + " to " + grid.back() +
      " rad. eq. (3): ε_max = acos(1/(1 + δ²)), the largest true angle whose computed angle is "
      "zero, from the oracle. approx_dp measured ε_max: the same construction run on approx_dp in "
      "mp50, by bisection on the true angle of U = (1, 0, 0), V = (cos ρ̄, sin ρ̄, 0) until its "
      "computed cosine falls below 1; largest relative deviation from eq. (3) " +
      format_number(r.max_abs_rel_dev, 3) + ". " + simulation_definition(c, rho_ref) +
      " At δ = " + last.delta_decimal +
      " rad: ε_mean = " + format_number(arcsec(last_sim.mean_error_rad), 4) +
      " arcsec against ε_max = " + format_number(arcsec(last.eq3_rad), 4) + " arcsec, and " +
      format_number(100 * last_sim.fraction_above_one, 3) +
      " % of the pairs had a computed cosine above 1. Finding F-2 (not in the memo): eq. (3) "
      "assumes U3 = V3 = 0, but end points mirrored across the x-y plane (V3 = −U3) stretch the "
      "cosine more; approx_dp, measured in that geometry, reads angles up to " +
      format_number(max_excess, 3) + " (relative) larger than eq. (3) as zero. " +
      flight_caption(r.points, first_flight);
  return r;
}

namespace {

// Figure 3: colour and line tell the cases (and the AP-101 curves) apart, the marker the
// variant, so that two curves differ in marker or in both colour and line.
constexpr std::array<int, 4> kCaseHues = {4, 3, 1, 6};
constexpr int kFlightHue = 5, kFlightDash = 3;

int case_index(const Config& c, const TolCaseConfig& tc) {
  return static_cast<int>(&tc - c.tol_cases.data());
}
int case_hue(const Config& c, const TolCaseConfig& tc) {
  return kCaseHues[static_cast<std::size_t>(case_index(c, tc)) % kCaseHues.size()];
}
int case_dash(const Config& c, const TolCaseConfig& tc) {
  return case_index(c, tc) % 3;  // solid, dashed, dotted; dash-dot is the AP-101's
}

}  // namespace

Figure3Result figure3(const Config& c, const AnalysisProgress& progress) {
  const auto grid = linear_delta_grid(c.delta_max_rad, c.delta_points);
  Figure3Result r;
  int total = 0, done = 0;
  for (const TolCaseConfig& tc : c.tol_cases) {
    const auto kind =
        tc.test == "cross_product" ? variants::LosKind::sine : variants::LosKind::cosine;
    for (const variants::Entry& e : variants::registry().entries())
      if (e.kind == kind) total += static_cast<int>(grid.size());
  }
  std::string cases_text;
  std::size_t unmeasurable = 0;                // points of a variant whose λ could not be measured
  std::vector<reports::Series> flight_series;  // drawn after every case's IEEE curves
  for (const TolCaseConfig& tc : c.tol_cases) {
    const std::string tol12 = tol12_decimal(tc, c.interval_s);
    std::vector<oracle::MemoAnswer> answers;
    for (const std::string& d : grid) answers.push_back(memo_at(d, tc, c.interval_s));
    const auto kind =
        tc.test == "cross_product" ? variants::LosKind::sine : variants::LosKind::cosine;
    for (const variants::Entry& e : variants::registry().entries()) {
      if (e.kind != kind) continue;
      LambdaCurve curve;
      curve.case_name = tc.name;
      curve.assumption = tc.assumption;
      curve.test = tc.test;
      curve.tol12_decimal = tol12;
      curve.variant = std::string(e.name);
      curve.dashed = kind == variants::LosKind::cosine && e.design() != variants::Design::approx_dp;
      reports::Series s{case_label(tc) + ": " + curve.variant, case_dash(c, tc), {}};
      s.hue = case_hue(c, tc);
      s.marker = style_of(e.design()).marker;
      for (std::size_t k = 0; k < grid.size(); ++k) {
        const auto m = properties::measure_lambda<double>(e, grid[k], tol12, c.interval_s);
        if (!m.ok) {  // not measurable here: omitted from the curve, counted in its label
          s.points.emplace_back(variants::from_decimal<double>(grid[k]),
                                std::numeric_limits<double>::quiet_NaN());
          if (progress) progress("figure 3: LOS rate test sensitivity", ++done, total);
          continue;
        }
        LambdaPoint p;
        p.delta_decimal = grid[k];
        p.delta_rad = variants::from_decimal<double>(grid[k]);
        p.measured_deg_s = m.lambda_deg_s_value;
        p.monotone = m.monotone();
        if (const auto* ref = lambda_reference(e.design(), answers[k], curve.reference)) {
          certified(*ref, "lambda");
          p.reference_deg_s = ref->value;
          p.rel_dev = static_cast<double>(m.lambda_deg_s / Mp(ref->decimal) - 1);
        }
        curve.max_abs_rel_dev = std::max(curve.max_abs_rel_dev, std::abs(p.rel_dev));
        s.points.emplace_back(p.delta_rad, p.measured_deg_s);
        curve.points.push_back(p);
        if (progress) progress("figure 3: LOS rate test sensitivity", ++done, total);
      }
      double& worst = curve.reference == "eq. (5)"   ? r.max_abs_rel_dev_eq5
                      : curve.reference == "eq. (4)" ? r.max_abs_rel_dev_ideal
                                                     : r.max_abs_rel_dev_cross;
      if (!curve.reference.empty()) worst = std::max(worst, curve.max_abs_rel_dev);
      unmeasurable += omit_unmeasurable(s);
      r.figure.series.push_back(std::move(s));
      r.curves.push_back(std::move(curve));
      // The flight computer's own arithmetic (hfp32, guard digit, truncation) for the
      // reference case: drawn beside the IEEE curve, not compared (its window is
      // FLIGHT-LAMBDA's).
      if (&tc == &c.tol_cases.front()) {
        reports::Series h{
            case_label(tc) + ": " + std::string(e.name) + " (AP-101 hfp32)", kFlightDash, {}};
        h.hue = kFlightHue;
        h.marker = style_of(e.design()).marker;
        for (const std::string& d : grid) {
          const auto m = properties::measure_lambda<variants::hfp32>(e, d, tol12, c.interval_s);
          if (m.ok) h.points.emplace_back(variants::from_decimal<double>(d), m.lambda_deg_s_value);
        }
        flight_series.push_back(std::move(h));
      }
    }
    cases_text +=
        " " + case_label(tc) + ": TOL12 = " + tol12 +
        (tc.lambda_ideal_deg_s ? " (λ_ideal = " + *tc.lambda_ideal_deg_s + " deg/s)" : "") + ", " +
        (tc.test == "cross_product" ? "cross-product test" : "inner-product test") + "; " +
        tc.note + ".";
  }
  for (auto& s : flight_series) r.figure.series.push_back(std::move(s));
  r.figure.id = "figure-3";
  r.figure.title =
      "Figure 3. LOS rate test sensitivity versus the outer roll to pitch gimbal nonorthogonality "
      "angle";
  r.figure.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  r.figure.y_label = "λ, LOS rate sensitivity (deg/s)";
  r.figure.caption =
      "λ = θ*/interval (interval " + c.interval_s +
      " s), θ* the largest angle between the end points that a variant still accepts, measured "
      "by bisection on the variant's own accept decision in double at " +
      std::to_string(grid.size()) + " values of δ from 0 to " + grid.back() +
      " rad (worst-case geometry U3 = V3 = 0; δ and TOL12 rounded into double as flight software "
      "holds them). Colour and line mark the case, the marker the variant: approx_dp (flight "
      "software as built), exact_dp and unitized_endpoints (the memo's fixes 1 and 2, which the "
      "memo draws dashed; they coincide), the cross-product test. Curves that coincide within a "
      "pixel are drawn once, and their legend entry names each. Curves marked AP-101 hfp32 "
      "(dash-dot): the same variants in the flight computer's hexadecimal short format "
      "(truncating, one guard digit; flight/hfp.hpp), for the first case." +
      cases_text + " Largest relative deviation from the oracle: approx_dp from eq. (5) " +
      format_number(r.max_abs_rel_dev_eq5, 3) + ", exact_dp and unitized_endpoints from eq. (4) " +
      format_number(r.max_abs_rel_dev_ideal, 3) +
      ", cross_product from asin(sin(acos TOL12)/(1 + δ²))/interval (not in the memo; below "
      "λ_ideal, the safe side) " +
      format_number(r.max_abs_rel_dev_cross, 3) + ".";
  if (unmeasurable > 0)
    r.figure.caption += " " + std::to_string(unmeasurable) +
                        " points omitted where a variant's lambda is not measurable (its accept "
                        "decision does not bracket a boundary in [0, pi/2]); its legend says how "
                        "many.";
  return r;
}

std::vector<reports::Figure> make_figures(const Config& c, FigureExtras* extras,
                                          const AnalysisProgress& progress) {
  FigureExtras local;
  FigureExtras& x = extras != nullptr ? *extras : local;
  x.figure1 = figure1(c, progress);
  x.figure2 = figure2(c, progress);
  x.figure3 = figure3(c, progress);
  x.simulation_at_delta = simulate_los_error(c, {c.delta_rad}).front();
  const variants::Entry& approx = entry(kAsBuiltDesign);
  const Mp plane = largest_angle_read_as_zero(approx, c.delta_rad, LosGeometry::memo_plane);
  const Mp straddle = largest_angle_read_as_zero(approx, c.delta_rad, LosGeometry::straddle);
  x.eps_los_plane_at_delta_rad = static_cast<double>(plane);
  x.eps_los_straddle_at_delta_rad = static_cast<double>(straddle);
  x.eps_los_straddle_excess_rel = plane == 0 ? 0.0 : static_cast<double>(straddle / plane - 1);
  return {x.figure1.figure, x.figure2.figure, x.figure3.figure};
}

}  // namespace dpcheck::verify
