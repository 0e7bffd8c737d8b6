// Every variant judged in every arithmetic plan (issue 20): lambda at the memo's point in
// the plan's LOS arithmetic (PLAN-LAMBDA, R-LOS-SENS two-sided), the debris Monte Carlo
// through TNB_CL in the plan (PLAN-CHAIN, R-LOS-CHAIN), and the TOL12 word that would bring
// lambda to lambda_ideal there (design information), and the candidate-gated properties
// in the plan's scalar where they resolve their effect (their requirement fails in the plan).
// Runs after check_properties and check_system, whose Monte Carlo carries one arithmetic per
// judged plan.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/tol12_design.hpp"
#include "properties/property.hpp"
#include "properties/sensitivity.hpp"
#include "variants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/requirements.hpp"
#include "verify/run_plans.hpp"
#include "verify/system.hpp"

namespace dpcheck::verify {

namespace {

using properties::Mp;

std::string derivation(const FlightTolerance& t) {
  return fmt::format(
      "|lambda / lambda_ideal - 1| <= {} steps of the short format's cosine at the reference "
      "TOL12 ({} x {:.4g} = {:.4g}). One step, 16^-6 in cos rho, moves rho by 16^-6 / sin rho, "
      "{:.4g} of rho. The default, 5 steps, is what the ideal test coded in SCALAR cannot "
      "avoid: each end point entered exactly and truncated lowers U.V by up to |U|_1 <= sqrt 3 "
      "steps, the stored U.V (VV6S3) one more, so 2 sqrt 3 + 1 = 4.46 steps below; the "
      "truncated TOL12 one step above; rounded up to 5 on either side. Every plan is held to "
      "the same tolerance in lambda: the rate the test lets through is the engineering effect. "
      "Through TNB_CL (R-LOS-CHAIN) the 50 % rate's ratio to the ideal test's must lie within "
      "the same tolerance, read with {} standard errors, and no trial whose true angle lies "
      "outside the band limit x (1 +- tolerance) may be decided otherwise than by the ideal "
      "test (0 trials; the 95 % upper bound of the fraction is reported).",
      t.steps, t.steps, t.step, t.rel(), t.step, kRatioSigmas);
}

template <class T>
reports::PlanVerdict judge_lambda(const variants::Entry& e, const Plan& plan, const Config& config,
                                  const oracle::MemoAnswer& a) {
  reports::PlanVerdict v;
  flight::Policy p;
  p.add = plan.add;
  const flight::PolicyScope scope(p);
  const auto m =
      properties::measure_lambda<T>(e, config.delta_rad, a.tol12.decimal, config.interval_s);
  const Mp ideal(a.lambda_ideal_deg_s.decimal);
  v.lambda_measured = m.ok;
  if (m.ok) {
    v.lambda_deg_s = m.lambda_deg_s_value;
    v.lambda_excess = static_cast<double>(m.lambda_deg_s / ideal - 1);
  }
  const auto d =
      analysis::closest_tol12<T>(e, config.delta_rad, a.tol12.decimal, config.interval_s, ideal);
  v.tol12_found = d.found;
  v.tol12_note = d.note;
  v.tol12_word = d.word;
  v.tol12_decimal = d.decimal;
  v.tol12_lambda_deg_s = d.lambda_deg_s;
  v.tol12_excess = d.excess;
  v.tol12_steps = static_cast<double>(d.steps);
  return v;
}

const reports::SystemAcceptance* curve(const reports::SystemAnalysis& system,
                                       const std::string& variant, std::string_view arithmetic) {
  for (const auto& c : system.acceptance)
    if (c.variant == variant && c.arithmetic == arithmetic) return &c;
  return nullptr;
}

void add_failure(reports::PlanVerdict& v, std::string_view id, const std::string& why) {
  if (std::find(v.failing.begin(), v.failing.end(), id) == v.failing.end())
    v.failing.emplace_back(id);
  v.why += (v.why.empty() ? "" : "; ") + why;
}

/// The property runs that judge v's variant in plan p (those of candidate-gated
/// requirements, in the plan's property scalar) and failed: each fails its requirement here.
/// A run not resolvable in that scalar shows nothing and fails nothing.
void judge_properties(reports::PlanVerdict& v, const Plan& p,
                      const std::vector<reports::PropertyRun>& properties) {
  for (const auto& run : properties) {
    if (run.variant != v.variant || run.status != "failed") continue;
    const properties::PropertyDef* def = properties::find_property(run.property_id);
    const Requirement* q = candidate_requirement(requirements(), run.property_id);
    if (def == nullptr || q == nullptr) continue;
    const auto sc = property_scalar(p, def->through_chain);
    if (!sc || run.scalar != properties::name(*sc)) continue;
    add_failure(v, q->id,
                fmt::format("{} fails in {} (its counterexample in the property table)",
                            run.property_id, run.scalar));
  }
}

/// Judges v (lambda filled) with its Monte Carlo row; fills failing, why, margin.
void judge(reports::PlanVerdict& v, const reports::SystemAcceptance* c, const FlightTolerance& t) {
  const double tol = t.rel();
  v.margin = 1;
  auto fail = [&](std::string_view id, const std::string& why) { add_failure(v, id, why); };
  if (!v.lambda_measured) {
    fail("R-LOS-SENS", std::string(kNotMeasurable) + " in " + v.plan);
    v.margin = -1;
  } else {
    const double m = tol - std::abs(v.lambda_excess);
    v.margin = std::min(v.margin, m);
    if (m < 0)
      fail("R-LOS-SENS", fmt::format("lambda {:+.3g} % of lambda_ideal, tolerance +-{:.3g} %",
                                     v.lambda_excess * 100, tol * 100));
  }
  v.chain_measured = c != nullptr && c->rate50_deg_s > 0;
  if (c != nullptr) {
    v.ratio = c->ratio_to_ideal;
    v.ratio_se = c->ratio_se;
    v.far_excess = c->far_excess_fraction;
    v.far_excess_hi = c->far_excess_hi;
    v.far_excess_trials = c->far_excess_trials;
    v.far_missed = c->far_missed_fraction;
    v.far_missed_hi = c->far_missed_hi;
    v.far_missed_trials = c->far_missed_trials;
    v.interrupted_trials = c->interrupted_trials;
  }
  if (v.interrupted_trials > 0) {
    fail("R-LOS-CHAIN", fmt::format("{} trials on which the AP-101 takes a program interrupt in "
                                    "the LOS test (no decision; counted as rejected)",
                                    v.interrupted_trials));
    v.margin = std::min(v.margin, -0.0);
  }
  if (!v.chain_measured) {
    fail("R-LOS-CHAIN", "50 % rate through TNB_CL not measured in " + v.plan);
    v.margin = std::min(v.margin, -1.0);
    return;
  }
  const double m = tol + kRatioSigmas * v.ratio_se - std::abs(v.ratio - 1);
  v.margin = std::min(v.margin, m);
  if (m < 0)
    fail("R-LOS-CHAIN", fmt::format("50 % rate {:.4g} +- {:.2g} of the ideal test's, tolerance "
                                    "+-{:.3g} % (+ {} se)",
                                    v.ratio, v.ratio_se, tol * 100, kRatioSigmas));
  if (v.far_excess_trials > 0)
    fail("R-LOS-CHAIN",
         fmt::format("{} trials more than the tolerance above the limit accepted where the "
                     "ideal test rejects ({:.3g} % of debris)",
                     v.far_excess_trials, v.far_excess * 100));
  if (v.far_missed_trials > 0)
    fail("R-LOS-CHAIN",
         fmt::format("{} trials more than the tolerance below the limit rejected where the "
                     "ideal test accepts ({:.3g} % of debris)",
                     v.far_missed_trials, v.far_missed * 100));
  if (v.far_excess_trials + v.far_missed_trials > 0) v.margin = std::min(v.margin, -0.0);
}

std::string lambda_text(const reports::PlanVerdict& v) {
  return v.lambda_measured ? fmt::format("{}: {:.6g} deg/s ({:+.3g} %)", v.plan, v.lambda_deg_s,
                                         v.lambda_excess * 100)
                           : v.plan + ": " + std::string(kNotMeasurable);
}

std::string chain_text(const reports::PlanVerdict& v) {
  return v.chain_measured
             ? fmt::format(
                   "{}: 50 % rate {:.4g} +- {:.2g} of ideal; far {}/{} (<= {:.2g} / {:.2g} "
                   "of debris at 95 %)",
                   v.plan, v.ratio, v.ratio_se, v.far_excess_trials, v.far_missed_trials,
                   v.far_excess_hi, v.far_missed_hi)
             : v.plan + ": not measured";
}

}  // namespace

Step<reports::PlanSection> check_plans(const Config& config, const variants::Registry& reg,
                                       const std::vector<reports::PropertyRun>& properties,
                                       const reports::SystemAnalysis& system) {
  Step<reports::PlanSection> step;
  const FlightTolerance tol = flight_tolerance(config);
  const oracle::MemoAnswer a =
      memo_at(config.delta_rad, config.tol_cases.front(), config.interval_s);
  reports::PlanSection& s = step.section;
  const std::vector<const Plan*> plans = judged_plans(config);
  for (const Plan* p : plans)
    s.plans.push_back(std::string(p->id) + ": " + std::string(p->summary));
  const Plan& cand = candidate_plan(config);
  s.candidate_plan = std::string(cand.id);
  s.tolerance_steps = tol.steps;
  s.step = tol.step;
  s.tolerance = tol.rel();
  s.derivation = derivation(tol);

  std::vector<CheckResult>& out = step.checks;
  for (const variants::Entry& e : reg.entries()) {
    const std::string name(e.name);
    const bool is_candidate = name == config.candidate;
    // The plan whose verdict the check reports: the candidate's plan for the candidate,
    // every other variant's own default (its rows gate nothing).
    const std::string_view own = reported_plan(config, name, e.plan).id;
    CheckResult lam{"PLAN-LAMBDA",
                    name,
                    true,
                    fmt::format("|lambda / lambda_ideal - 1| <= {} steps ({:.3g} %) in the "
                                "plan {} ({}, delta = {} rad)",
                                tol.steps, tol.rel() * 100, own, config.tol_cases.front().name,
                                config.delta_rad),
                    "",
                    "",
                    fmt::format("{} steps of 16^-6 in cos rho: {:.3g}", tol.steps, tol.rel()),
                    ""};
    CheckResult chain{"PLAN-CHAIN",
                      name,
                      true,
                      fmt::format("through TNB_CL in the plan {}: 50 % rate within {:.3g} % of "
                                  "the ideal test's (+ {} se), no decision beyond the band "
                                  "otherwise than the ideal test's",
                                  own, tol.rel() * 100, kRatioSigmas),
                      "",
                      "",
                      fmt::format("{:.3g} (ratio); 0 trials beyond the band", tol.rel()),
                      ""};
    // lambda and the TOL12 search depend on the LOS test's scalar and the add policy only:
    // SCALAR and MIXED share them, so each is measured once per variant.
    std::vector<std::pair<const Plan*, reports::PlanVerdict>> measured;
    for (const Plan* p : plans) {
      const auto same = std::find_if(measured.begin(), measured.end(), [&](const auto& m) {
        return m.first->los == p->los && m.first->add == p->add;
      });
      reports::PlanVerdict v =
          same != measured.end() ? same->second : properties::dispatch(p->los, [&](auto t) {
            using T = decltype(t);
            if constexpr (std::is_same_v<T, variants::hfp32> || std::is_same_v<T, variants::hfp64>)
              return judge_lambda<T>(e, *p, config, a);
            else
              return reports::PlanVerdict{};
          });
      if (same == measured.end()) measured.emplace_back(p, v);
      v.variant = name;
      v.plan = std::string(p->id);
      v.production = variants::registry().find(name) != nullptr;
      v.gating = is_candidate && p == &cand;
      v.reported = p->id == own;
      judge(v, curve(system, name, p->id), tol);
      judge_properties(v, *p, properties);
      v.passed = v.failing.empty();
      const bool reported = p->id == own;
      lam.measured +=
          (lam.measured.empty() ? "" : "; ") + lambda_text(v) + (reported ? "" : " (information)");
      chain.measured +=
          (chain.measured.empty() ? "" : "; ") + chain_text(v) + (reported ? "" : " (information)");
      if (reported) {
        const bool lam_ok =
            std::find(v.failing.begin(), v.failing.end(), "R-LOS-SENS") == v.failing.end();
        const bool chain_ok =
            std::find(v.failing.begin(), v.failing.end(), "R-LOS-CHAIN") == v.failing.end();
        lam.passed = lam_ok;
        chain.passed = chain_ok;
        lam.margin = v.lambda_measured
                         ? fmt::format("{}: {:+.3g}", v.plan, tol.rel() - std::abs(v.lambda_excess))
                         : v.plan + ": none";
        chain.margin = fmt::format("{}: {:+.3g}", v.plan,
                                   tol.rel() + kRatioSigmas * v.ratio_se - std::abs(v.ratio - 1));
        if (!lam_ok || !chain_ok) {
          const std::string why = "in the plan " + v.plan + ": " + v.why;
          (lam_ok ? chain : lam).detail = why;
          if (!lam_ok && !chain_ok) chain.detail = why;
        }
      }
      s.verdicts.push_back(std::move(v));
    }
    out.push_back(std::move(lam));
    out.push_back(std::move(chain));
  }
  return step;
}

}  // namespace dpcheck::verify
