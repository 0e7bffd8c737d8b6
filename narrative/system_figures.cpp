#include "narrative/system_figures.hpp"

#include <fmt/format.h>

#include "narrative/figure_style.hpp"
#include "reports/number_format.hpp"
#include "variants/registry.hpp"

namespace dpcheck::narrative {

reports::Figure lambda_figure(const std::vector<analysis::LambdaAttitude>& curves,
                              const std::string& reference_case) {
  reports::Figure f;
  f.id = "figure-4";
  f.title = "Figure 4. LOS rate sensitivity versus outer roll angle, both star trackers";
  f.x_range = {0, 360};  // a whole turn of outer roll
  f.x_step = 45;
  f.x_label = "outer roll angle (deg)";
  f.y_label = "lambda (deg/s)";
  std::size_t unmeasurable = 0;
  for (const auto& c : curves) {
    reports::Series s{c.variant + " " + c.tracker, false, {}};
    style_by_variant(s, c.variant);
    s.marker = c.tracker == "-Y" ? 0 : 1;
    for (const auto& p : c.points) s.points.emplace_back(p.outer_roll_deg, p.lambda_deg_s);
    unmeasurable += omit_unmeasurable(s);
    f.series.push_back(std::move(s));
  }
  for (const auto& c : curves) {
    if (variants::registry().design_of(c.variant) != variants::Design::approx_dp) continue;
    reports::Series s{"derived " + c.tracker + " (" + c.variant + ")", true, {}};
    style_by_variant(s, "derived");
    s.marker = c.tracker == "-Y" ? 0 : 1;
    for (const auto& p : c.points) s.points.emplace_back(p.outer_roll_deg, p.derived_deg_s);
    f.series.push_back(std::move(s));
  }
  f.caption =
      "lambda measured from each variant's accept decisions through TNB_CL in double "
      "(bisection on a pair symmetric about the tracker's boresight, moving along the field's "
      "h axis, NB x), TOL12 of the reference case (" +
      reference_case +
      "); pitch 0.4, inner roll 0.003, azimuth -1.1 rad (any values give the same lambda: "
      "only the outer roll acts before the DP matrix). Colour and line mark the variant, the "
      "marker the tracker (circle -Y, square -Z); curves that coincide within a pixel are drawn "
      "once, their legend entry naming each. Derived (sky blue): acos((TOL12 - "
      "delta^2 (g - 1)/2)/(1 + delta^2 (g + 1)/2))/interval with g = cos^2 (outer roll) for "
      "-Y and sin^2 for -Z; at g = 1 it is eq. (5).";
  if (unmeasurable > 0)
    f.caption += " " + std::to_string(unmeasurable) +
                 " points omitted where a variant's lambda is not measurable (its decision "
                 "does not bracket a boundary in [0, 0.1] rad); its legend says how many.";
  return f;
}

reports::Figure acceptance_figure(const analysis::McSummary& s, const AcceptanceSetup& setup) {
  reports::Figure f;
  f.id = "figure-5";
  f.title = "Figure 5. Debris acceptance P(accept | rate) through TNB_CL";
  f.y_range = {-0.02, 1.02};  // the curves at 0 and 1 clear of the frame
  f.x_label = "angular rate (deg/s)";
  f.y_label = "P(accept)";
  f.log_x = true;
  for (const auto& c : s.curves) {
    // Double and the candidate's plan: every plan's numbers are in the plan table.
    if (c.variant != "ideal" && c.arithmetic != "double" && c.arithmetic != setup.plan) continue;
    reports::Series ser{
        c.variant == "ideal" ? "ideal test (oracle's true angle)" : c.variant + " " + c.arithmetic,
        c.variant == "ideal",
        {}};
    style_by_variant(ser, c.variant);
    ser.marker = c.variant == "ideal" ? 3 : c.arithmetic == "double" ? 0 : 1;
    for (const auto& p : c.points) ser.points.emplace_back(p.rate_deg_s, p.p);
    f.series.push_back(std::move(ser));
  }
  const auto [lo, hi] = fit_rate_axis(f);
  f.x_markers.push_back({setup.lambda_ideal_deg_s,
                         "λ_ideal = " + reports::format_number(setup.lambda_ideal_deg_s, 3) +
                             " deg/s (" + setup.reference_case + ")"});
  f.caption = fmt::format(
      "{} trials per variant and arithmetic (the same trials for all), {} rate bins of equal "
      "log width over [{}, {}] deg/s; per trial: a random tracker, outer roll, pitch and "
      "azimuth uniform, inner roll uniform within +-{} deg, a straight track at the rate over "
      "the interval in a random direction wholly inside the 10 x 10 deg field, per-sample "
      "Gaussian noise sigma = {} arcsec per field axis (assumption). The ideal test decides on "
      "the oracle's true angle between the same noisy end points. Each point is a bin's "
      "proportion; its 95 % Wilson interval is in results.json. Drawn: double and the "
      "candidate's plan, {}; every plan's 50 % rates are in the plan table. Colour and line mark "
      "the variant, the marker the arithmetic (circle double, square {}, diamond the ideal "
      "test's oracle); curves that coincide within a pixel are drawn once, their legend entry "
      "naming each. Drawn from {:.3g} to {:.3g} deg/s, where the curves change: below, every "
      "curve's bins are at their first value, above at their last.",
      s.trials, setup.rate_bins, setup.rate_min_deg_s, setup.rate_max_deg_s,
      setup.inner_roll_max_deg, setup.noise_arcsec, setup.plan, setup.plan, lo, hi);
  return f;
}

}  // namespace dpcheck::narrative
