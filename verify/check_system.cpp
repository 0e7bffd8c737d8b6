// Step 6 of a verify run (issue 10): the flight geometry. λ versus outer roll for every
// variant and both trackers, checked against the derivation (SYSTEM-LAMBDA), and the debris
// Monte Carlo (SYSTEM-MONTE-CARLO), both recorded in record.system with two figures.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

#include "analysis/lambda_attitude.hpp"
#include "analysis/monte_carlo.hpp"
#include "geometry/conventions.hpp"
#include "narrative/assumptions.hpp"
#include "narrative/system_figures.hpp"
#include "oracle/backends.hpp"
#include "reports/counts_fields.hpp"
#include "reports/metric_keys.hpp"
#include "reports/number_format.hpp"
#include "variants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/run_plans.hpp"
#include "verify/system.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

namespace {

double decimal(const std::string& text) {
  return oracle::Exact::parse_decimal(text)->to<oracle::MpfrRung<0>>().convert_to<double>();
}

/// What Figure 5 states of the configured scene, and λ_ideal of the reference case.
narrative::AcceptanceSetup acceptance_setup(const Config& config) {
  const SystemConfig& sc = config.system;
  const TolCaseConfig& ref = config.tol_cases.front();
  narrative::AcceptanceSetup a;
  a.rate_bins = sc.rate_bins;
  a.rate_min_deg_s = sc.debris_rate_min_deg_s;
  a.rate_max_deg_s = sc.debris_rate_max_deg_s;
  a.inner_roll_max_deg = sc.inner_roll_max_deg;
  a.noise_arcsec = sc.noise_arcsec;
  a.plan = std::string(candidate_plan(config).id);
  a.lambda_ideal_deg_s = std::acos(decimal(tol12_decimal(ref, config.interval_s))) /
                         decimal(config.interval_s) * (180 / std::numbers::pi);
  a.reference_case = ref.name;
  return a;
}

reports::SystemAcceptance acceptance_of(const analysis::AcceptanceCurve& c) {
  reports::SystemAcceptance a;
  a.variant = c.variant;
  a.arithmetic = c.arithmetic;
  for (const auto& p : c.points) {
    a.rate_deg_s.push_back(p.rate_deg_s);
    a.p.push_back(p.p);
    a.lo.push_back(p.lo);
    a.hi.push_back(p.hi);
  }
  a.rate50_deg_s = c.rate50.rate_deg_s;
  a.rate50_se_deg_s = c.rate50.se_deg_s;
  a.ratio_to_ideal = c.ratio_to_ideal;
  a.ratio_se = c.ratio_se;
  auto put = [](const analysis::Fraction& f, double& p, double& lo, double& hi, bool& strat) {
    p = f.p;
    lo = f.lo;
    hi = f.hi;
    strat = f.stratified;
  };
  put(c.debris, a.debris_fraction, a.debris_lo, a.debris_hi, a.debris_stratified);
  put(c.excess, a.excess_fraction, a.excess_lo, a.excess_hi, a.excess_stratified);
  put(c.missed, a.missed_fraction, a.missed_lo, a.missed_hi, a.missed_stratified);
  a.excess_trials = static_cast<std::uint64_t>(c.excess.count);
  a.missed_trials = static_cast<std::uint64_t>(c.missed.count);
  a.far_excess_fraction = c.far_excess.p;
  a.far_excess_hi = c.far_excess.hi;
  a.far_excess_trials = static_cast<std::uint64_t>(c.far_excess.count);
  a.far_missed_fraction = c.far_missed.p;
  a.far_missed_hi = c.far_missed.hi;
  a.far_missed_trials = static_cast<std::uint64_t>(c.far_missed.count);
  a.interrupted_trials = static_cast<std::uint64_t>(c.interrupted);
  return a;
}

}  // namespace

analysis::McConfig monte_carlo_config(const Config& config, const variants::Registry& reg) {
  const oracle::MemoAnswer a =
      memo_at(config.delta_rad, config.tol_cases.front(), config.interval_s);
  analysis::McConfig mc;
  mc.seed = config.seed;
  mc.trials = config.system.trials;
  mc.sigma_arcsec = decimal(config.system.noise_arcsec);
  mc.rate_min_deg_s = decimal(config.system.debris_rate_min_deg_s);
  mc.rate_max_deg_s = decimal(config.system.debris_rate_max_deg_s);
  mc.rate_bins = config.system.rate_bins;
  mc.inner_roll_max_deg = decimal(config.system.inner_roll_max_deg);
  mc.delta_rad = decimal(config.delta_rad);
  mc.tol12_decimal = a.tol12.decimal;
  mc.interval_s = decimal(config.interval_s);
  for (const auto& e : reg.entries()) mc.variants.push_back(&e);
  // Double, then every judged plan: the chain and the test in the plan's precisions and
  // add policy (issue 20). The band is the plan's lambda tolerance (R-LOS-CHAIN).
  mc.arithmetics = {properties::Scalar::f64};
  for (const Plan* p : judged_plans(config))
    mc.arithmetics.emplace_back(std::string(p->id), p->los, p->tnb_cl, p->add);
  mc.band_rel = flight_tolerance(config).rel();
  return mc;
}

analysis::McCounts system_counts_of(const reports::RunRecord& record) {
  return reports::copy_counts<analysis::McCounts>(record.system.counts);
}

CheckResult record_monte_carlo(const Config& config, const variants::Registry& reg,
                               const analysis::McCounts& counts,
                               Step<reports::SystemAnalysis>& step) {
  const analysis::McConfig mc = monte_carlo_config(config, reg);
  const analysis::McSummary s = analysis::summarise(mc, counts);
  reports::SystemAnalysis& sys = step.section;
  sys.trials = static_cast<std::uint64_t>(s.trials);
  sys.near_limit = static_cast<std::uint64_t>(s.near_limit);
  sys.seed = mc.seed;
  sys.sigma_arcsec = mc.sigma_arcsec;
  sys.rate_min_deg_s = mc.rate_min_deg_s;
  sys.rate_max_deg_s = mc.rate_max_deg_s;
  sys.rate_bins = mc.rate_bins;
  sys.acceptance.clear();
  namespace as = narrative::assumption;
  for (const auto& c : s.curves) {
    sys.acceptance.push_back(acceptance_of(c));
    // Every row rests on the simulated scene; a row in the flight arithmetic also on the
    // emulation (the run's default policy: guard-digit add, SQRT and the routines as coded).
    auto& rests = sys.acceptance.back().rests_on;
    rests = narrative::ids({as::noise, as::debris, as::trackers, as::chain});
    if (c.arithmetic.starts_with("hfp"))
      for (auto id : {as::add, as::constants, as::routines, as::sqrt, as::unit, as::abval,
                      as::cross, as::los_precision, as::chain_precision})
        rests.emplace_back(id);
    step.metrics[reports::metric_key::debris(c.variant, c.arithmetic, "rate50_deg_s")] =
        c.rate50.rate_deg_s;
    step.metrics[reports::metric_key::debris(c.variant, c.arithmetic, "debris_fraction")] =
        c.debris.p;
  }
  sys.counts = reports::copy_counts<reports::SystemCounts>(counts);
  std::erase_if(step.figures, [](const reports::Figure& f) { return f.id == "figure-5"; });
  step.figures.push_back(narrative::acceptance_figure(s, acceptance_setup(config)));
  return CheckResult{
      "SYSTEM-MONTE-CARLO",
      "harness",
      s.trials == mc.trials,
      fmt::format("{} trials run through every variant in double and every judged plan", mc.trials),
      fmt::format("{} trials; ideal test's 50 % rate {:.5g} deg/s", s.trials,
                  s.curves.front().rate50.rate_deg_s),
      "",
      "",
      ""};
}

analysis::AttitudeConfig attitude_config(const Config& config) {
  const oracle::MemoAnswer a =
      memo_at(config.delta_rad, config.tol_cases.front(), config.interval_s);
  analysis::AttitudeConfig ac;
  ac.delta_rad = decimal(config.delta_rad);
  ac.tol12_decimal = a.tol12.decimal;
  ac.interval_s = decimal(config.interval_s);
  ac.outer_roll_steps = config.system.outer_roll_steps;
  return ac;
}

std::vector<CheckResult> measurability_checks(const std::vector<analysis::LambdaAttitude>& curves) {
  std::vector<CheckResult> out;
  for (const auto& c : curves) {
    if (c.not_measurable == 0) continue;
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const CheckResult& r) { return r.variant == c.variant; });
    if (it == out.end()) {
      out.push_back(CheckResult{
          "LAMBDA-MEASURABLE", c.variant, false,
          "lambda versus outer roll through TNB_CL measurable (finite) at every grid point of "
          "both trackers",
          "", "", "", ""});
      it = std::prev(out.end());
    }
    const auto first = std::find_if(c.points.begin(), c.points.end(),
                                    [](const auto& p) { return !std::isfinite(p.lambda_deg_s); });
    it->measured +=
        fmt::format("{}not measurable at {} of {} points of tracker {}",
                    it->measured.empty() ? "" : "; ", c.not_measurable, c.points.size(), c.tracker);
    it->detail += fmt::format(
        "{}{}: lambda is NaN at outer roll {:g} deg, tracker {} (the accept "
        "decision does not bracket a boundary in [0, 0.1] rad: a parallel pair rejected or a "
        "pair 0.1 rad apart accepted)",
        it->detail.empty() ? "" : "; ", kNotMeasurable, first->outer_roll_deg, c.tracker);
  }
  return out;
}

std::vector<CheckResult> check_measurable(const Config& config, const variants::Registry& reg) {
  std::vector<const variants::Entry*> vs;
  for (const auto& e : reg.entries()) vs.push_back(&e);
  return measurability_checks(analysis::lambda_vs_outer_roll(attitude_config(config), vs));
}

Step<reports::SystemAnalysis> check_system(const Config& config, const variants::Registry& reg,
                                           Progress& progress, const UnitResults* units) {
  Step<reports::SystemAnalysis> step;
  std::vector<CheckResult>& out = step.checks;
  const oracle::MemoAnswer a =
      memo_at(config.delta_rad, config.tol_cases.front(), config.interval_s);
  reports::SystemAnalysis& sys = step.section;
  sys.ran = true;
  sys.assumptions = {std::string(geometry::kConventions),
                     std::string(geometry::kTrackerAssumption)};

  progress.begin("flight geometry: lambda versus outer roll", 1);
  std::vector<const variants::Entry*> vs;
  for (const auto& e : reg.entries()) vs.push_back(&e);
  const auto curves = analysis::lambda_vs_outer_roll(attitude_config(config), vs);
  CheckResult lam{"SYSTEM-LAMBDA",
                  "harness",
                  true,
                  "lambda versus outer roll from approx_dp's and exact_dp's decisions through "
                  "TNB_CL agrees with the derivation at every grid point, and approx_dp's worst "
                  "case over attitudes is eq. (5)",
                  "",
                  "",
                  "",
                  ""};
  double worst_dev = 0;
  for (const auto& c : curves) {
    sys.lambdas.push_back({c.variant, c.tracker, c.at0_deg_s, c.at90_deg_s, c.worst_deg_s,
                           c.worst_outer_roll_deg, c.mean_deg_s, c.derived_worst_deg_s,
                           c.derived_mean_deg_s, c.max_rel_dev, c.checked, c.within_window});
    auto key = [&](std::string_view f) {
      return reports::metric_key::attitude_lambda(c.variant, c.tracker, f);
    };
    step.metrics[key("outer_roll_0_deg_s")] = c.at0_deg_s;
    step.metrics[key("outer_roll_90_deg_s")] = c.at90_deg_s;
    step.metrics[key("worst_deg_s")] = c.worst_deg_s;
    step.metrics[key("mean_deg_s")] = c.mean_deg_s;
    if (!c.checked) continue;
    // A checked production variant the harness cannot measure leaves the derivation
    // unchecked: the harness's failure. Any other variant's is its own (LAMBDA-MEASURABLE,
    // R-LOS-SENS), not the self-check's.
    if (c.not_measurable > 0 && variants::registry().find(c.variant) != nullptr) {
      lam.passed = false;
      lam.detail += fmt::format("{} {}: {} at {} of {} points; ", c.variant, c.tracker,
                                kNotMeasurable, c.not_measurable, c.points.size());
    }
    worst_dev = std::max(worst_dev, c.max_rel_dev);
    if (!c.within_window) {
      lam.passed = false;
      lam.detail += fmt::format("{} {}: {:.3g} relative off the derivation; ", c.variant, c.tracker,
                                c.max_rel_dev);
    }
    if (variants::registry().design_of(c.variant) == variants::Design::approx_dp) {
      // The worst case over attitudes against eq. (5), certified by the oracle.
      const double eq5 = a.lambda_approx_deg_s.value;
      const double dev = std::abs(c.derived_worst_deg_s / eq5 - 1);
      if (dev > 1e-12) {
        lam.passed = false;
        lam.detail += fmt::format("{}: derived worst {:.12g} deg/s is not eq. (5) {:.12g}; ",
                                  c.tracker, c.derived_worst_deg_s, eq5);
      }
    }
  }
  lam.measured = fmt::format("largest deviation from the derivation {:.3g} relative", worst_dev);
  lam.tolerance =
      "per point: (chain_dot (1 + delta^2) + 2.3e-16)/theta^2 relative (the cosine's rounding "
      "through the chain moves the limiting angle theta by e/theta^2 relative); the derived worst "
      "case against eq. (5): 1e-12 relative (two double roundings of the same formula)";
  out.push_back(lam);
  step.figures.push_back(narrative::lambda_figure(curves, config.tol_cases.front().name));
  progress.end();

  progress.begin(units != nullptr
                     ? "flight geometry: debris Monte Carlo, summing the computed blocks"
                     : "flight geometry: debris Monte Carlo",
                 1);
  // The shard and thread boundary: the run's blocks (units) summed with McCounts::operator+=
  // give the counts of one piece, and record_monte_carlo summarises either.
  auto in_one_piece = [&] {
    const analysis::McConfig mc = monte_carlo_config(config, reg);
    return analysis::run_trials(mc, 0, mc.trials);
  };
  CheckResult mc = record_monte_carlo(
      config, reg, units != nullptr ? monte_carlo_counts(config, *units) : in_one_piece(), step);
  out.push_back(std::move(mc));
  progress.end();
  return step;
}

}  // namespace dpcheck::verify
