// Step 5 of a verify run: the figures and the variant comparison, recorded with the
// agreement between what the variants did and what the oracle says they should.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>

#include "flight/hfp.hpp"
#include "properties/lambda_window.hpp"
#include "properties/scalar.hpp"
#include "reports/json_writer.hpp"
#include "reports/metric_keys.hpp"
#include "variants/registry.hpp"
#include "verify/accuracy.hpp"
#include "verify/evidence.hpp"
#include "verify/figures.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

namespace {

// Agreement bounds for the figure checks, from the rounding of the arithmetic that made
// each measured series (derivations in verify/figures.cpp and properties/lambda_window.hpp):
//  - Figure 1, approx_dp in mp50 against eq. (1) at 80 digits: the mp50 alignment vector
//    carries ~1e-49 relative error, and eq. (1) is a difference of two quantities ~1/δ² times
//    larger than itself, so the measured direction error is good to ~1e-49/δ² < 1e-35 for
//    δ >= 2e-6 (the grid's low end); 1e-30 leaves margin and still catches any real error.
//  - Figure 2, the memo's eq. (3) construction run on approx_dp in mp50: the bisection
//    resolves the angle to Mp's resolution, so 1e-30 again.
//  - Figure 3, λ from approx_dp's decisions in double against eq. (5): the double
//    window of properties/lambda_window.hpp is ~2e-11 relative at δ = 0.002 and widens as
//    θ* shrinks toward λ_ideal's ~1e-10; 1e-9 bounds every grid point.
constexpr double kFigure1Bound = 1e-30;
constexpr double kFigure2Bound = 1e-30;
constexpr double kFigure3Bound = 1e-9;

CheckResult bound_check(const std::string& id, double measured, double bound,
                        const std::string& what) {
  CheckResult c;
  c.check = id;
  c.variant = "harness";
  c.passed = measured <= bound;
  c.expected = fmt::format("{} agrees with the oracle to relative {:.0e}", what, bound);
  c.measured = fmt::format("largest relative deviation {:.3g}", measured);
  c.margin = fmt::format("{:.3g}", bound - measured);
  c.tolerance =
      fmt::format("{:.0e} relative (rounding of the measured series; verify/analyses.cpp)", bound);
  if (!c.passed)
    c.detail = fmt::format("{} deviates from the oracle by {:.3g} relative", what, measured);
  return c;
}

/// The per-operation error bound u of a scalar by its report name: unit roundoff for IEEE
/// types, the truncation bound (16/15)·16^(1-D) for the hexadecimal formats
/// (properties/scalar_units.hpp).
double unit_roundoff(const std::string& scalar) {
  const auto s = properties::parse_scalar(scalar);
  if (!s) throw std::logic_error("unknown scalar in the variant comparison: " + scalar);
  return properties::dispatch(
      *s, [](auto t) { return static_cast<double>(properties::op_error_bound<decltype(t)>()); });
}

bool hexadecimal(const std::string& scalar) { return scalar == "hfp32" || scalar == "hfp64"; }

/// 16^-D: the truncation error bound of a value in [1/16, 1) in the hexadecimal formats.
double hex_unit(const std::string& scalar) {
  return std::ldexp(1.0, scalar == "hfp32" ? -24 : -56);
}

// The end points an inner-product test dots must have length 1 to the rounding of their
// computation: P-NORM-UNIT derives at most 6.1u for exact_dp's rotation (4 ulp assumed for
// libm's cos and sin of delta) and 3.5u for unitizing; the sampled inputs, unit vectors
// rounded into the scalar, add at most 1.5u. 10u bounds both; the small-angle matrix's
// stretch (delta^2/2 = 2e-6 at 0.002 rad) exceeds it in every IEEE scalar, float's 6e-7
// included. The same counts hold for the hexadecimal formats with their per-operation bound
// u (each count bounds one operation's relative error); in hfp32, 10u = 1e-5 exceeds the
// stretch, so there the check bounds the fixes' lengths but cannot tell the stretch apart.
// In hfp64 UNIT is VV10D3, whose DSQRT errs by up to 2^-30 relative (RT-DSQRT): unitized end
// points get that on top (the stretch, 2e-6, still exceeds it by three orders).
constexpr double kEndpointNormUlps = 10;

std::vector<CheckResult> endpoint_norm_checks(const variants::Registry& reg,
                                              const VariantComparison& cmp) {
  std::vector<CheckResult> out;
  for (const variants::Entry& e : reg.entries()) {
    if (e.kind() != variants::LosKind::cosine)
      continue;  // the sine test does not assume unit length
    CheckResult c{"ENDPOINT-NORM",
                  std::string(e.name),
                  true,
                  fmt::format("| |U'| - 1 | <= {:.0f} u of the scalar for every sampled end point",
                              kEndpointNormUlps),
                  "",
                  "",
                  "10 u: rotation or unitizing budget plus input rounding, and in hfp64 for "
                  "unitized end points DSQRT's 2^-30 (RT-DSQRT) (verify/analyses.cpp)",
                  ""};
    for (const auto& s : cmp.stats) {
      if (s.variant != e.name) continue;
      // Unitized end points in hfp64: DSQRT's own 2^-30 on top (RT-DSQRT, RT-UNIT-LONG).
      const double bound =
          kEndpointNormUlps * unit_roundoff(s.scalar) +
          (s.scalar == "hfp64" && e.traits.endpoints == variants::EndpointForm::unitized &&
                   flight::policy().sqrt == flight::SqrtModel::as_coded
               ? flight::kDsqrtRelativeError
               : 0.0);
      const bool ok = s.max_norm_deviation <= bound;
      c.passed = c.passed && ok;
      c.measured +=
          fmt::format("{}{}: {:.3g} ({:.3g} u)", c.measured.empty() ? "" : "; ", s.scalar,
                      s.max_norm_deviation, s.max_norm_deviation / unit_roundoff(s.scalar));
      c.margin += fmt::format("{}{}: {:+.3g}", c.margin.empty() ? "" : "; ", s.scalar,
                              bound - s.max_norm_deviation);
      if (!ok)
        c.detail += fmt::format("{}: end points stretched by up to {:.3g} (bound {:.3g}); ",
                                s.scalar, s.max_norm_deviation, bound);
    }
    out.push_back(std::move(c));
  }
  return out;
}

// The inferred LOS angle of an exact inner-product test against the oracle. The computed
// cosine is within e = (k + 3)u of cos(true angle): k the role's dot budget
// (properties/lambda_window.hpp: 5.05 exact_dp, 5.8 unitized), 3u for the sampled unit
// inputs' rounded lengths. acos is steepest at 1, so the angle moves by at most
// acos(1 - e) = 2 asin(sqrt(e/2)), plus acos's own 4 ulp of the result. Unitized end points
// keep the small-angle matrix's direction distortion (finding F-5): the angle between them
// differs from the true one by at most d = (delta^2/2)(1 + delta^2/2) rho_bar
// (P-DECIDE-ORACLE's Lipschitz bound), largest at the comparison's largest angle.
std::vector<CheckResult> los_angle_checks(const Config& config, const variants::Registry& reg,
                                          const VariantComparison& cmp) {
  std::vector<CheckResult> out;
  const double delta = std::abs(std::strtod(config.delta_rad.c_str(), nullptr));
  const double rho_max = std::pow(10.0, kComparisonLowDecade + kComparisonDecades);
  constexpr double kArcsecPerRad = 206264.80624709636;
  for (const variants::Entry& e : reg.entries()) {
    const variants::Design d = e.design();
    if (e.kind() != variants::LosKind::cosine || d == variants::Design::approx_dp)
      continue;  // P-LOS-ERR-MAX covers it
    // A generic cosine design gets the widest allowance of the memo's cosine fixes:
    // unitized_endpoints' budget (above exact_dp's in every format) and its distortion bound.
    const bool unitized = d != variants::Design::exact_dp;
    const auto budget_of =
        unitized ? variants::Design::unitized_endpoints : variants::Design::exact_dp;
    const double k = properties::cosine_budget(budget_of);
    const double distortion =
        unitized ? (delta * delta / 2) * (1 + delta * delta / 2) * rho_max : 0.0;
    CheckResult c{"LOS-ANGLE-ERR",
                  std::string(e.name),
                  true,
                  "|inferred angle - oracle angle| <= acos(1 - e) + 4 ulp" +
                      std::string(unitized ? " + the unitized distortion bound" : ""),
                  "",
                  "",
                  fmt::format("e = ({:.2f} + 3) u (verify/analyses.cpp)", k),
                  ""};
    for (const auto& s : cmp.stats) {
      if (s.variant != e.name) continue;
      const double u = unit_roundoff(s.scalar);
      // Boost's mp50 acos is accurate only backward near 1: 1024 ulp of its argument, as
      // properties/budgets.hpp assumes. Hexadecimal formats: the role's truncation budget in
      // units of 16^-D (properties/lambda_window.hpp) plus 3u for the truncated unit inputs;
      // away from the λ geometry each rotated component adds at most (2 + 1/16)·16^-D per
      // product and subtraction, about 9·16^-D for a dot of two end points, which the 3u =
      // 51·16^-D input term covers. Their acos is the exact value truncated (< u).
      const bool hex = hexadecimal(s.scalar);
      // In hfp64 unitized end points carry DSQRT's error (RT-DSQRT, RT-UNIT-LONG).
      const double root_excess = unitized && s.scalar == "hfp64"
                                     ? properties::hfp_unitized_root_excess<variants::hfp64>()
                                     : 0.0;
      const double eps =
          hex ? (properties::hfp_cosine_budget(budget_of) + root_excess) * hex_unit(s.scalar) +
                    3 * u
              : (k + 3 + (s.scalar == "mp50" ? 1024 : 0)) * u;
      const double bound_rad =
          2 * std::asin(std::sqrt(eps / 2)) + (hex ? 1 : 4) * u * rho_max + distortion;
      const double bound = bound_rad * kArcsecPerRad;
      const bool ok = s.max_err_arcsec <= bound;
      c.passed = c.passed && ok;
      c.measured += fmt::format("{}{}: {:.3g} arcsec", c.measured.empty() ? "" : "; ", s.scalar,
                                s.max_err_arcsec);
      c.margin += fmt::format("{}{}: {:+.3g} arcsec", c.margin.empty() ? "" : "; ", s.scalar,
                              bound - s.max_err_arcsec);
      c.tolerance += fmt::format("; {}: {:.3g} arcsec", s.scalar, bound);
      if (!ok)
        c.detail += fmt::format("{}: error {:.3g} arcsec exceeds {:.3g} (worst input {}); ",
                                s.scalar, s.max_err_arcsec, bound, s.worst_input);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

reports::RecordPart figures_part(const Config& config) {
  FigureExtras extras;
  reports::RecordPart part;
  part.figures = make_figures(config, &extras, nullptr);
  auto& m = part.metrics;
  m[reports::metric_key::kFigure1V3Zero] = extras.figure1.max_abs_rel_dev_v3_zero;
  m[reports::metric_key::kFigure1Sphere] = extras.figure1.max_abs_rel_dev_sphere;
  m[reports::metric_key::kFigure2] = extras.figure2.max_abs_rel_dev;
  m[reports::metric_key::kFigure3Eq5] = extras.figure3.max_abs_rel_dev_eq5;
  m[reports::metric_key::kFigure3Ideal] = extras.figure3.max_abs_rel_dev_ideal;
  m[reports::metric_key::kFigure3Cross] = extras.figure3.max_abs_rel_dev_cross;
  m[reports::metric_key::kSimulationMean] = extras.simulation_at_delta.mean_error_rad;
  m[reports::metric_key::kSimulationMax] = extras.simulation_at_delta.max_error_rad;
  m[reports::metric_key::kSimulationAboveOne] = extras.simulation_at_delta.fraction_above_one;
  m[reports::metric_key::kEq3Plane] = extras.eq3_at_delta.plane_rad;
  m[reports::metric_key::kEq3Straddle] = extras.eq3_at_delta.straddle_rad;
  m[reports::metric_key::kEq3StraddleExcess] = extras.eq3_at_delta.straddle_excess_rel;
  return part;
}

reports::RecordPart comparison_part(const Config& config, const variants::Registry& reg) {
  reports::RecordPart part;
  part.accuracy = compare_variants(config, nullptr, reg).stats;
  auto& m = part.metrics;
  for (const auto& s : part.accuracy) {
    const double values[] = {s.max_err_ulps, s.rms_err_ulps, s.max_err_arcsec, s.max_norm_deviation,
                             static_cast<double>(s.cosines_above_one)};
    static_assert(std::size(values) == reports::metric_key::kAccuracyFields.size());
    for (std::size_t f = 0; f < std::size(values); ++f)
      m[reports::metric_key::accuracy(s.variant, s.scalar,
                                      reports::metric_key::kAccuracyFields[f])] = values[f];
  }
  return part;
}

namespace {
namespace analyses_step {

/// The comparison's checks, from its rows.
std::vector<CheckResult> comparison_checks(const Config& config, const variants::Registry& reg,
                                           const reports::RecordPart& part) {
  VariantComparison cmp;
  cmp.stats = part.accuracy;
  std::vector<CheckResult> out = endpoint_norm_checks(reg, cmp);
  for (auto& c : los_angle_checks(config, reg, cmp)) out.push_back(std::move(c));
  return out;
}

/// Adds a part's figures, rows and metrics to the step's.
void add(reports::RecordPart&& part, Step<std::vector<reports::AccuracyStats>>& step) {
  for (auto& f : part.figures) step.figures.push_back(std::move(f));
  for (auto& a : part.accuracy) step.section.push_back(std::move(a));
  for (const auto& [k, v] : part.metrics) step.metrics[k] = v;
}

/// The unit's part when the run computed it apart, else computed here.
reports::RecordPart part_of(const UnitResults* units, const std::string& key,
                            const std::function<reports::RecordPart()>& compute) {
  if (units == nullptr) return compute();
  return reports::from_part_json(unit_result(*units, key));
}

}  // namespace analyses_step
}  // namespace

Step<std::vector<reports::AccuracyStats>> check_accuracy(const Config& config,
                                                         const variants::Registry& reg,
                                                         Progress& progress) {
  progress.begin("variant comparison", 0);
  reports::RecordPart part = comparison_part(config, reg);
  progress.end();
  Step<std::vector<reports::AccuracyStats>> step;
  step.checks = analyses_step::comparison_checks(config, reg, part);
  analyses_step::add(std::move(part), step);
  return step;
}

Step<std::vector<reports::AccuracyStats>> run_analyses(const Config& config,
                                                       const variants::Registry& reg,
                                                       const UnitResults* units) {
  reports::RecordPart figures =
      analyses_step::part_of(units, kFiguresUnit, [&] { return figures_part(config); });
  reports::RecordPart comparison =
      analyses_step::part_of(units, kComparisonUnit, [&] { return comparison_part(config, reg); });
  Step<std::vector<reports::AccuracyStats>> step;
  std::vector<CheckResult>& out = step.checks;
  out = analyses_step::comparison_checks(config, reg, comparison);
  const auto& m = figures.metrics;
  out.push_back(bound_check("FIGURE-1-FROM-VARIANT", m.at(reports::metric_key::kFigure1V3Zero),
                            kFigure1Bound,
                            "approx_dp's measured direction error at V3 = 0 (Figure 1)"));
  out.push_back(bound_check("FIGURE-2-FROM-VARIANT", m.at(reports::metric_key::kFigure2),
                            kFigure2Bound, "approx_dp's eq. (3) construction (Figure 2)"));
  out.push_back(bound_check("FIGURE-3-FROM-VARIANT", m.at(reports::metric_key::kFigure3Eq5),
                            kFigure3Bound,
                            "approx_dp's measured lambda against eq. (5) (Figure 3)"));
  analyses_step::add(std::move(figures), step);
  analyses_step::add(std::move(comparison), step);
  return step;
}

}  // namespace dpcheck::verify
