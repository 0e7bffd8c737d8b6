#include "verify/sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "flight/hfp.hpp"
#include "narrative/assumptions.hpp"
#include "properties/sensitivity.hpp"
#include "reports/metric_keys.hpp"
#include "reports/number_format.hpp"
#include "variants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/run_plans.hpp"
#include "verify/system.hpp"

namespace dpcheck::verify {

namespace sensitivity_detail {

// The columns, in the order of narrative::sensitivity_alternatives. The Monte Carlo labels
// of the policy alternatives (plan SCALAR otherwise) and of the plans the table reuses when
// the run judges them.
enum Column { kColWide, kColRoutines, kColRounded, kColChain, kColHalf, kColDouble, kColumns };
constexpr std::string_view kScalar = "SCALAR", kScalarWide = "SCALAR-WIDE", kMixed = "MIXED";
constexpr std::string_view kIdealized = "SCALAR-RT-IDEALIZED", kRounded = "SCALAR-CONST-ROUNDED";
constexpr std::string_view kPolicyRun = "policy", kHalfRun = "sigma-half",
                           kDoubleRun = "sigma-double";

bool judged(const Config& config, std::string_view id) {
  for (const Plan* p : judged_plans(config))
    if (p->id == id) return true;
  return false;
}

analysis::McArithmetic scalar_arithmetic(std::string_view label) {
  return {std::string(label), properties::Scalar::h32, properties::Scalar::h32,
          flight::AddPolicy::guard_digit};
}

/// What a Monte Carlo row gives the table.
struct ChainRow {
  bool ratio_measured = false;
  double ratio = 0, se = 0;
  std::uint64_t far_accepted = 0, far_rejected = 0;
};

ChainRow chain_row(const reports::SystemAcceptance& c) {
  return {c.rate50_deg_s > 0 && c.ratio_to_ideal > 0, c.ratio_to_ideal, c.ratio_se,
          c.far_excess_trials, c.far_missed_trials};
}
ChainRow chain_row(const analysis::AcceptanceCurve& c) {
  return {c.rate50.rate_deg_s > 0 && c.ratio_to_ideal > 0, c.ratio_to_ideal, c.ratio_se,
          static_cast<std::uint64_t>(c.far_excess.count),
          static_cast<std::uint64_t>(c.far_missed.count)};
}

/// λ/λ_ideal − 1 of e in T at the memo's point (as check_flight measures it) under p.
template <class T>
std::optional<double> flight_excess(const variants::Entry& e, const flight::Policy& p) {
  const TolCaseConfig sts1{"STS-1", kMemoLambdaIdeal, std::nullopt, false, "", "inner_product"};
  const oracle::MemoAnswer a = memo_at(kMemoDelta, sts1, kMemoInterval);
  const flight::PolicyScope scope(p);
  const auto m = properties::measure_lambda<T>(e, kMemoDelta, a.tol12.decimal, kMemoInterval);
  if (!m.ok) return std::nullopt;
  return static_cast<double>(m.lambda_deg_s / properties::Mp(a.lambda_ideal_deg_s.decimal) - 1);
}

std::optional<double> record_metric(const reports::RunRecord& r, const std::string& k) {
  const auto it = r.metrics.find(k);
  if (it == r.metrics.end()) return std::nullopt;
  return it->second;
}

reports::SensitivityCell not_applicable(std::string why) {
  reports::SensitivityCell c;
  c.note = std::move(why);
  return c;
}

reports::SensitivityCell lambda_cell(std::optional<double> excess, double tol) {
  reports::SensitivityCell c;
  c.applicable = true;
  c.measured = excess.has_value() && std::isfinite(*excess);
  c.value = c.measured ? *excess : std::numeric_limits<double>::quiet_NaN();
  c.holds = lambda_holds(c, tol);
  if (!c.measured) c.note = std::string(kNotMeasurable);
  return c;
}

reports::SensitivityCell chain_cell(const ChainRow* row, bool far, double tol) {
  reports::SensitivityCell c;
  c.applicable = true;
  if (row == nullptr) {
    c.note = "no Monte Carlo row";
    return c;
  }
  if (far) {
    c.measured = true;
    c.far_accepted = row->far_accepted;
    c.far_rejected = row->far_rejected;
    c.value = static_cast<double>(c.far_accepted + c.far_rejected);
    c.holds = far_holds(c);
    return c;
  }
  c.measured = row->ratio_measured;
  c.value = row->ratio;
  c.se = row->se;
  c.holds = ratio_holds(c, tol);
  if (!c.measured) c.note = "the curve does not cross 50 %";
  return c;
}

}  // namespace sensitivity_detail

bool lambda_holds(const reports::SensitivityCell& c, double tolerance) {
  return c.measured && std::abs(c.value) <= tolerance;
}
bool ratio_holds(const reports::SensitivityCell& c, double tolerance) {
  return c.measured && std::abs(c.value - 1) <= tolerance + kRatioSigmas * c.se;
}
bool far_holds(const reports::SensitivityCell& c) {
  return c.measured && c.far_accepted == 0 && c.far_rejected == 0;
}

std::string sensitivity_unit_key(const std::string& name, std::int64_t begin, std::int64_t end) {
  return "sensitivity/" + name + "/" + std::to_string(begin) + "-" + std::to_string(end);
}

std::vector<SensitivityMonteCarlo> sensitivity_monte_carlo(const Config& config,
                                                           const variants::Registry& reg) {
  using namespace sensitivity_detail;
  const analysis::McConfig base = monte_carlo_config(config, reg);
  std::vector<SensitivityMonteCarlo> out;
  // The policy alternatives on the main run's trials (the same seed and σ: the same draws and
  // the same ideal test, so each differs from SCALAR by its arithmetic only). A plan the run
  // judges is read from the main Monte Carlo instead.
  SensitivityMonteCarlo policy{std::string(kPolicyRun), base};
  policy.mc.arithmetics.clear();
  if (!judged(config, kScalar)) policy.mc.arithmetics.push_back(scalar_arithmetic(kScalar));
  if (!judged(config, kScalarWide)) {
    auto w = scalar_arithmetic(kScalarWide);
    w.add = flight::AddPolicy::wide;
    policy.mc.arithmetics.push_back(w);
  }
  auto ideal = scalar_arithmetic(kIdealized);
  ideal.sqrt = flight::SqrtModel::exact_truncated;
  ideal.unit = flight::UnitModel::vv6_dot;
  ideal.cross = flight::CrossModel::short_ops;
  policy.mc.arithmetics.push_back(ideal);
  auto rounded = scalar_arithmetic(kRounded);
  rounded.constants = flight::ConstantPolicy::round;
  policy.mc.arithmetics.push_back(rounded);
  if (!judged(config, kMixed))
    policy.mc.arithmetics.emplace_back(std::string(kMixed), properties::Scalar::h32,
                                       properties::Scalar::h64, flight::AddPolicy::guard_digit);
  out.push_back(std::move(policy));
  // σ halved and doubled: new draws (the noise scales), the plan SCALAR against their own
  // ideal test.
  for (const auto& [name, factor] : {std::pair{kHalfRun, 0.5}, std::pair{kDoubleRun, 2.0}}) {
    SensitivityMonteCarlo s{std::string(name), base};
    s.mc.sigma_arcsec = base.sigma_arcsec * factor;
    s.mc.arithmetics = {scalar_arithmetic(kScalar)};
    out.push_back(std::move(s));
  }
  return out;
}

reports::SensitivitySection sensitivity_section(const Config& config, const variants::Registry& reg,
                                                const UnitResults& units,
                                                const reports::RunRecord& record) {
  using namespace sensitivity_detail;
  reports::SensitivitySection s;
  const FlightTolerance tol = flight_tolerance(config);
  const double t = tol.rel();
  s.ran = true;
  s.tolerance_steps = tol.steps;
  s.tolerance = t;
  s.ratio_sigmas = kRatioSigmas;
  s.trials = static_cast<std::uint64_t>(config.system.trials);
  const auto runs = sensitivity_monte_carlo(config, reg);
  const double sigma = runs.front().mc.sigma_arcsec;
  s.alternatives = narrative::sensitivity_alternatives(sigma);
  s.baseline = narrative::sensitivity_baseline(sigma);

  // The Monte Carlo rows by (run, arithmetic label, variant); run "" is the main one.
  std::map<std::tuple<std::string, std::string, std::string>, ChainRow> chain;
  for (const auto& c : record.system.acceptance)
    chain[{"", c.arithmetic, c.variant}] = chain_row(c);
  for (const auto& run : runs) {
    const analysis::McSummary sum = analysis::summarise(
        run.mc, summed_counts(run.mc.trials, units, [&](std::int64_t b, std::int64_t e) {
          return sensitivity_unit_key(run.name, b, e);
        }));
    for (const auto& c : sum.curves)
      if (c.variant != "ideal") chain[{run.name, c.arithmetic, c.variant}] = chain_row(c);
  }
  // A σ run's row from that run; any other from the main Monte Carlo (a judged plan), else
  // from the policy run.
  auto find = [&](std::string_view label, const std::string& v,
                  std::string_view run = "") -> const ChainRow* {
    for (const std::string_view r :
         run.empty() ? std::vector{std::string_view(""), kPolicyRun} : std::vector{run}) {
      const auto it = chain.find({std::string(r), std::string(label), v});
      if (it != chain.end()) return &it->second;
    }
    return nullptr;
  };

  const variants::Registry& production = variants::registry();
  // λ at the memo's point, hfp32 and hfp64.
  for (const char* scalar : {"hfp32", "hfp64"}) {
    for (const variants::Entry& e : production.entries()) {
      const std::string v(e.name);
      const reports::FlightLambda *guard = nullptr, *wide = nullptr;
      for (const auto& l : record.flight.lambdas)
        if (l.variant == v && l.scalar == scalar) (l.add_policy == "wide" ? wide : guard) = &l;
      if (guard == nullptr) continue;
      reports::SensitivityRow row{"lambda_excess", v, scalar, guard->rests_on, {}, {}};
      auto excess_of = [](const reports::FlightLambda* l) -> std::optional<double> {
        if (l == nullptr || !std::isfinite(l->lambda_deg_s)) return std::nullopt;
        return l->excess;
      };
      row.baseline = lambda_cell(excess_of(guard), t);
      row.alternatives.resize(kColumns);
      row.alternatives[kColWide] = lambda_cell(excess_of(wide), t);
      const bool h32 = std::string_view(scalar) == "hfp32";
      if (h32) {
        const auto lam =
            record_metric(record, reports::metric_key::lambda(v, "hfp32", "guard-digit", true));
        const auto ex = record_metric(
            record, reports::metric_key::lambda_excess(v, "hfp32", "guard-digit", true));
        row.alternatives[kColRoutines] =
            lambda_cell(lam && std::isfinite(*lam) ? ex : std::nullopt, t);
      } else {
        row.alternatives[kColRoutines] = not_applicable(
            "the long run-time routines are not emulated (RT-LONG): no alternative computed");
      }
      const flight::Policy rounded{flight::AddPolicy::guard_digit, flight::ConstantPolicy::round};
      row.alternatives[kColRounded] = lambda_cell(h32 ? flight_excess<variants::hfp32>(e, rounded)
                                                      : flight_excess<variants::hfp64>(e, rounded),
                                                  t);
      row.alternatives[kColChain] =
          not_applicable("lambda at the memo's point is decided on the end points, without TNB_CL");
      row.alternatives[kColHalf] = not_applicable("no noise enters lambda");
      row.alternatives[kColDouble] = not_applicable("no noise enters lambda");
      s.rows.push_back(std::move(row));
    }
  }
  // Through the chain in the plan SCALAR: the ratio, then the far decisions.
  for (const bool far : {false, true}) {
    for (const variants::Entry& e : production.entries()) {
      const std::string v(e.name);
      if (reg.find(v) == nullptr) continue;
      reports::SensitivityRow row{far ? "far" : "ratio", v, std::string(kScalar), {}, {}, {}};
      for (const auto& c : record.system.acceptance)
        if (c.variant == v && c.arithmetic == kScalar) row.rests_on = c.rests_on;
      row.baseline = chain_cell(find(kScalar, v), far, t);
      row.alternatives.resize(kColumns);
      row.alternatives[kColWide] = chain_cell(find(kScalarWide, v), far, t);
      row.alternatives[kColRoutines] = chain_cell(find(kIdealized, v), far, t);
      row.alternatives[kColRounded] = chain_cell(find(kRounded, v), far, t);
      row.alternatives[kColChain] = chain_cell(find(kMixed, v), far, t);
      row.alternatives[kColHalf] = chain_cell(find(kScalar, v, kHalfRun), far, t);
      row.alternatives[kColDouble] = chain_cell(find(kScalar, v, kDoubleRun), far, t);
      s.rows.push_back(std::move(row));
    }
  }
  for (auto& row : s.rows)
    for (auto& c : row.alternatives) c.changes = c.applicable && c.holds != row.baseline.holds;
  return s;
}

}  // namespace dpcheck::verify
