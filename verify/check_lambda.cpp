#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "properties/lambda_window.hpp"
#include "properties/scalar.hpp"
#include "properties/sensitivity.hpp"
#include "reports/metric_keys.hpp"
#include "variants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/run_plans.hpp"
#include "verify/system.hpp"

namespace dpcheck::verify {

namespace {

using properties::Mp;
using properties::Scalar;

/// The design whose rounding budget bounds an ideal implementation of e's test: a generic
/// design gets the largest budget derived for its kind of test.
variants::Design budget_design(const variants::Entry& e) {
  if (e.design() != variants::Design::generic) return e.design();
  return e.kind() == variants::LosKind::cosine ? variants::Design::unitized_endpoints
                                               : variants::Design::cross_product;
}

struct Measured {
  properties::LambdaMeasurement m;
  std::optional<properties::Window> window;
};

template <class T>
Measured measure(const variants::Entry& e, variants::Design role, const std::string& delta,
                 const oracle::MemoAnswer& a, const std::string& interval) {
  return {properties::measure_lambda<T>(e, delta, a.tol12.decimal, interval),
          properties::window_for<T>(role, delta, a, interval)};
}

Measured measure_in(Scalar s, const variants::Entry& e, variants::Design role,
                    const std::string& delta, const oracle::MemoAnswer& a,
                    const std::string& interval) {
  return properties::dispatch(
      s, [&](auto t) { return measure<decltype(t)>(e, role, delta, a, interval); });
}

}  // namespace

std::vector<CheckResult> check_anomaly_lambda() {
  std::vector<CheckResult> out;
  const variants::Entry* approx = variants::registry().first_of(variants::Design::approx_dp);

  // ANOMALY-LAMBDA: at the memo's point, the flight-software variant's own decisions must
  // land on eq. (5) in every scalar: the harness sees the bug it was built for.
  {
    const TolCaseConfig sts1{"STS-1", kMemoLambdaIdeal, std::nullopt, false, "", "inner_product"};
    const oracle::MemoAnswer a = memo_at(kMemoDelta, sts1, kMemoInterval);
    CheckResult c{
        "ANOMALY-LAMBDA",
        "harness",
        approx != nullptr,
        fmt::format("approx_dp's measured boundary inside the derived window around eq. (5) = "
                    "{:.9g} deg/s",
                    a.lambda_approx_deg_s.value),
        "",
        "",
        "rounding window of the accept decision (properties/lambda_window.hpp)",
        ""};
    if (approx == nullptr) c.detail = "approx_dp is not registered";
    for (Scalar s : properties::kAllScalars) {
      if (approx == nullptr) break;
      const Measured m =
          measure_in(s, *approx, variants::Design::approx_dp, kMemoDelta, a, kMemoInterval);
      const bool inside = m.m.ok && m.window && m.window->contains(m.m.theta_star);
      c.passed = c.passed && inside;
      c.measured += fmt::format("{}{}: {:.9g} deg/s", c.measured.empty() ? "" : "; ",
                                properties::name(s), m.m.lambda_deg_s_value);
      if (!inside)
        c.detail += std::string(properties::name(s)) + ": outside its window " + m.m.note + "; ";
    }
    out.push_back(c);
  }
  return out;
}

Step<NoSection> check_lambda(const Config& config, const variants::Registry& reg) {
  Step<NoSection> step;
  std::vector<CheckResult>& out = step.checks;
  // LAMBDA-MEASURED: at the configured δ and reference TOL12, no variant may accept faster
  // motion than λ_ideal beyond what its rounding allows an exact implementation.
  const TolCaseConfig& ref = config.tol_cases.front();
  const oracle::MemoAnswer a = memo_at(config.delta_rad, ref, config.interval_s);
  const Mp ideal(a.lambda_ideal_deg_s.decimal);
  const FlightTolerance tol = flight_tolerance(config);
  const std::vector<CheckResult> unmeasurable = check_measurable(config, reg);
  for (const variants::Entry& e : reg.entries()) {
    for (const auto& m : unmeasurable)
      if (m.variant == e.name) out.push_back(m);
    CheckResult c{"LAMBDA-MEASURED",
                  std::string(e.name),
                  true,
                  fmt::format("lambda / lambda_ideal - 1 at most the scalar's rounding "
                              "allowance above, the flight tolerance ({} steps, {:.3g} %) below; "
                              "lambda_ideal = {:.9g} deg/s ({}, delta = {} rad)",
                              tol.steps, tol.rel() * 100, a.lambda_ideal_deg_s.value, ref.name,
                              config.delta_rad),
                  "",
                  "",
                  "",
                  ""};
    const variants::Design role = budget_design(e);
    for (Scalar s : properties::kAllScalars) {
      // The allowance is the rounding half-width an exact implementation of this kind of
      // test has in s, not the variant's own window (approx_dp's window sits around eq. (5)).
      const variants::Design ideal_role = e.kind() == variants::LosKind::cosine
                                              ? variants::Design::unitized_endpoints
                                              : variants::Design::cross_product;
      const Measured m = measure_in(s, e, role, config.delta_rad, a, config.interval_s);
      const auto ideal_window = properties::dispatch(s, [&](auto t) {
        return properties::window_for<decltype(t)>(ideal_role, config.delta_rad, a,
                                                   config.interval_s);
      });
      const Mp allowance = ideal_window ? ideal_window->rel_halfwidth() : Mp(0);
      const std::string sn(properties::name(s));
      c.tolerance += fmt::format("{}{}: {:.2g}", c.tolerance.empty() ? "" : "; ", sn,
                                 allowance.convert_to<double>());
      if (!m.m.ok) {  // no boundary found: nothing to compare, and the requirement is not met
        c.passed = false;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        step.metrics[reports::metric_key::lambda(e.name, sn)] = nan;
        step.metrics[reports::metric_key::lambda_excess(e.name, sn)] = nan;
        c.measured += fmt::format("{}{}: not measurable", c.measured.empty() ? "" : "; ", sn);
        c.margin += fmt::format("{}{}: none", c.margin.empty() ? "" : "; ", sn);
        c.detail += fmt::format("{}: {}: {}; ", sn, kNotMeasurable, m.m.note);
        continue;
      }
      const Mp excess = m.m.lambda_deg_s / ideal - 1;
      // Two-sided (issue 20): above lambda_ideal (accepting debris) by no more than the
      // scalar's rounding; below it (rejecting real star passes) by no more than the flight
      // tolerance, the engineering limit every arithmetic is held to (the cross-product
      // test's own delta^2 term, -4e-6, is far inside it), or the rounding if that is wider.
      const Mp below = allowance > Mp(tol.rel()) ? allowance : Mp(tol.rel());
      const bool ok = excess <= allowance && excess >= -below;
      c.passed = c.passed && ok;
      step.metrics[reports::metric_key::lambda(e.name, sn)] = m.m.lambda_deg_s_value;
      step.metrics[reports::metric_key::lambda_excess(e.name, sn)] = excess.convert_to<double>();
      c.measured += fmt::format("{}{}: {:.9g} deg/s ({:+.4g} %)", c.measured.empty() ? "" : "; ",
                                sn, m.m.lambda_deg_s_value, (excess * 100).convert_to<double>());
      c.margin += fmt::format("{}{}: {:+.3g}", c.margin.empty() ? "" : "; ", sn,
                              std::min((allowance - excess).convert_to<double>(),
                                       (excess + below).convert_to<double>()));
      if (!ok)
        c.detail += fmt::format(
            "{}: lambda {:.9g} deg/s differs from lambda_ideal by {:+.4g} % (allowed -{:.3g} % to "
            "+{:.2g} %); ",
            sn, m.m.lambda_deg_s_value, (excess * 100).convert_to<double>(),
            (below * 100).convert_to<double>(), (allowance * 100).convert_to<double>());
    }
    out.push_back(c);
  }
  return step;
}

}  // namespace dpcheck::verify
