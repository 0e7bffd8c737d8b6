#include "analysis/memo_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "oracle/require_certified.hpp"
#include "properties/sensitivity.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::analysis {

namespace {

using R = TruthReal;
using oracle::certified;

/// measured / reference − 1 at 80 digits, as a double.
double rel_dev(const R& measured, const std::string& reference_decimal) {
  const R ref(reference_decimal);
  if (ref == 0) return measured == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(measured / ref - 1);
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

variants::LosKind kind_of(const Figure3Case& tc) {
  return tc.test == "cross_product" ? variants::LosKind::sine : variants::LosKind::cosine;
}

}  // namespace

Figure1Data measure_figure1(const variants::Entry& e, const std::vector<std::string>& grid,
                            const std::vector<oracle::MemoAnswer>& answers,
                            const StepProgress& progress) {
  Figure1Data r;
  r.variant = std::string(e.name);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::string& d = grid[k];
    const auto& a = answers[k];
    const auto& e1 = certified(a.eps_direction_max_rad, "eq. (1)");
    const auto& es = certified(a.eps_direction_sphere_max_rad, "direction-error maximum");
    DirectionErrorPoint p;
    p.delta_decimal = d;
    p.delta_rad = variants::from_decimal<double>(d);
    p.eq1_rad = e1.value;
    const R m = alignment_error(e, d, {Mp(1), Mp(0), Mp(0)});
    p.measured_v3_zero_rad = static_cast<double>(m);
    p.rel_dev_v3_zero = rel_dev(m, e1.decimal);
    p.sphere_max_rad = es.value;
    const ElevationMax em = max_alignment_error(e, d);
    p.measured_sphere_max_rad = static_cast<double>(em.error_rad);
    p.measured_elevation_rad = static_cast<double>(em.elevation_rad);
    p.rel_dev_sphere = rel_dev(em.error_rad, es.decimal);
    r.max_abs_rel_dev_v3_zero = std::max(r.max_abs_rel_dev_v3_zero, std::abs(p.rel_dev_v3_zero));
    r.max_abs_rel_dev_sphere = std::max(r.max_abs_rel_dev_sphere, std::abs(p.rel_dev_sphere));
    r.points.push_back(p);
    if (progress)
      progress("figure 1: direction error", static_cast<int>(k) + 1, static_cast<int>(grid.size()));
  }
  return r;
}

Figure2Data measure_figure2(const variants::Entry& e, const std::vector<std::string>& grid,
                            const std::vector<oracle::MemoAnswer>& answers,
                            std::vector<SimulationPoint> simulation, double rho_ref_rad,
                            const StepProgress& progress) {
  Figure2Data r;
  r.variant = std::string(e.name);
  r.rho_ref_rad = rho_ref_rad;
  r.simulation = std::move(simulation);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::string& d = grid[k];
    const auto& e3 = certified(answers[k].eps_los_max_rad, "eq. (3)");
    LosErrorPoint p;
    p.delta_decimal = d;
    p.delta_rad = variants::from_decimal<double>(d);
    p.eq3_rad = e3.value;
    const Mp plane = largest_angle_read_as_zero(e, d, LosGeometry::memo_plane);
    const Mp straddle = largest_angle_read_as_zero(e, d, LosGeometry::straddle);
    p.measured_rad = static_cast<double>(plane);
    p.rel_dev = rel_dev(to_truth(plane), e3.decimal);
    p.measured_straddle_rad = static_cast<double>(straddle);
    p.straddle_excess_rel = rel_dev(to_truth(straddle), e3.decimal);
    r.max_straddle_excess_rel = std::max(r.max_straddle_excess_rel, p.straddle_excess_rel);
    r.max_abs_rel_dev = std::max(r.max_abs_rel_dev, std::abs(p.rel_dev));
    p.measured_hfp32_rad =
        static_cast<double>(largest_angle_read_as_zero_hfp32(e, d, LosGeometry::memo_plane));
    r.points.push_back(p);
    if (progress)
      progress("figure 2: LOS rate test error", static_cast<int>(k) + 1,
               static_cast<int>(grid.size()));
  }
  return r;
}

Figure3Data measure_figure3(const variants::Registry& reg, const std::vector<std::string>& grid,
                            const std::vector<Figure3Case>& cases, const std::string& interval_s,
                            const StepProgress& progress) {
  Figure3Data r;
  int total = 0, done = 0;
  for (const Figure3Case& tc : cases)
    for (const variants::Entry& e : reg.entries())
      if (e.kind() == kind_of(tc)) total += static_cast<int>(grid.size());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Figure3Case& tc = cases[ci];
    const auto kind = kind_of(tc);
    for (const variants::Entry& e : reg.entries()) {
      if (e.kind() != kind) continue;
      LambdaCurve curve;
      curve.case_index = ci;
      curve.case_name = tc.name;
      curve.assumption = tc.assumption;
      curve.test = tc.test;
      curve.tol12_decimal = tc.tol12_decimal;
      curve.variant = std::string(e.name);
      curve.design = e.design();
      curve.dashed = kind == variants::LosKind::cosine && e.design() != variants::Design::approx_dp;
      for (std::size_t k = 0; k < grid.size(); ++k) {
        const auto m = properties::measure_lambda<double>(e, grid[k], tc.tol12_decimal, interval_s);
        if (!m.ok) {  // not measurable here: left out of the curve, counted
          ++curve.not_measurable;
          if (progress) progress("figure 3: LOS rate test sensitivity", ++done, total);
          continue;
        }
        Figure3Point p;
        p.delta_decimal = grid[k];
        p.delta_rad = variants::from_decimal<double>(grid[k]);
        p.measured_deg_s = m.lambda_deg_s_value;
        p.monotone = m.monotone();
        if (const auto* ref = lambda_reference(e.design(), tc.answers[k], curve.reference)) {
          certified(*ref, "lambda");
          p.reference_deg_s = ref->value;
          p.rel_dev = static_cast<double>(m.lambda_deg_s / Mp(ref->decimal) - 1);
        }
        curve.max_abs_rel_dev = std::max(curve.max_abs_rel_dev, std::abs(p.rel_dev));
        curve.points.push_back(p);
        if (progress) progress("figure 3: LOS rate test sensitivity", ++done, total);
      }
      double& worst = curve.reference == "eq. (5)"   ? r.max_abs_rel_dev_eq5
                      : curve.reference == "eq. (4)" ? r.max_abs_rel_dev_ideal
                                                     : r.max_abs_rel_dev_cross;
      if (!curve.reference.empty()) worst = std::max(worst, curve.max_abs_rel_dev);
      // The flight computer's own arithmetic (hfp32, guard digit, truncation) for the
      // reference case: drawn beside the IEEE curve, not compared (its window is
      // FLIGHT-LAMBDA's).
      if (ci == 0) {
        curve.has_flight = true;
        for (const std::string& d : grid) {
          const auto m =
              properties::measure_lambda<variants::hfp32>(e, d, tc.tol12_decimal, interval_s);
          if (m.ok)
            curve.flight_points.emplace_back(variants::from_decimal<double>(d),
                                             m.lambda_deg_s_value);
        }
      }
      r.curves.push_back(std::move(curve));
    }
  }
  return r;
}

Eq3Construction measure_eq3_construction(const variants::Entry& e, const std::string& delta) {
  const Mp plane = largest_angle_read_as_zero(e, delta, LosGeometry::memo_plane);
  const Mp straddle = largest_angle_read_as_zero(e, delta, LosGeometry::straddle);
  Eq3Construction c;
  c.plane_rad = static_cast<double>(plane);
  c.straddle_rad = static_cast<double>(straddle);
  c.straddle_excess_rel = plane == 0 ? 0.0 : static_cast<double>(straddle / plane - 1);
  return c;
}

}  // namespace dpcheck::analysis
