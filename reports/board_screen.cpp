#include "reports/board_screen.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "reports/doc_helpers.hpp"
#include "reports/metric_keys.hpp"
#include "reports/section_titles.hpp"

namespace dpcheck::reports {
// Named inside the anonymous namespace: the library is compiled as one unity file, where the
// other writers' helpers (pct, memo, ...) would collide.
namespace {
namespace board {

using namespace doc;
using Verdict = RequirementResult::Verdict;

const Gate* gate_starting(const RunRecord& r, std::string_view prefix) {
  for (const auto& g : r.gates)
    if (g.id.rfind(prefix, 0) == 0) return &g;
  return nullptr;
}

const PlanVerdict* gating_verdict(const RunRecord& r) {
  for (const auto& v : r.plans.verdicts)
    if (v.variant == r.candidate && v.gating) return &v;
  return nullptr;
}

const Quantity* memo(const RunRecord& r, const std::string& key) {
  const auto it = r.memo_values.find(metric_key::memo(key));
  return it == r.memo_values.end() ? nullptr : &it->second;
}

const FlightLambda* flight(const RunRecord& r, std::string_view scalar, std::string_view add) {
  for (const auto& l : r.flight.lambdas)
    if (l.variant == r.candidate && l.scalar == scalar && l.add_policy == add) return &l;
  return nullptr;
}

std::string pct(double fraction) { return fmt::format("{:+.3g} %", fraction * 100); }

/// A first screen lists at most this many ids, gates or variants, then "and N more".
constexpr std::size_t kListed = 6;

std::string listed(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < kListed; ++i) s += (i ? sep : "") + items[i];
  if (items.size() > kListed) s += fmt::format("{}and {} more", sep, items.size() - kListed);
  return s;
}

/// The requirement ids the candidate failed, in catalogue order.
std::vector<std::string> failed_ids(const RunRecord& r) {
  std::vector<std::string> ids;
  for (const auto& q : r.requirements)
    if (q.variant == r.candidate && q.gating && q.verdict != Verdict::pass &&
        std::find(ids.begin(), ids.end(), q.requirement_id) == ids.end())
      ids.push_back(clip(q.requirement_id, 40, "…"));
  return ids;
}

Rich decision(const RunRecord& r, const PlanVerdict* v) {
  const Gate* cand = gate_starting(r, "candidate: ");
  const bool cand_passed = cand != nullptr && cand->passed;
  const std::string plan = r.plans.candidate_plan;
  Rich out{strong("Decision: " + std::string(r.passed ? "PASS" : "FAIL"),
                  r.passed ? Tone::pass : Tone::fail),
           text(" — "), code(clip(r.candidate, 80, "…"))};
  const std::string where = "judged in float, double, long double, mp50" +
                            (plan.empty() ? std::string() : " and the AP-101 plan " + plan);
  if (cand_passed) {
    out.push_back(text(" meets every candidate requirement, " + where + "."));
  } else {
    const auto ids = failed_ids(r);
    out.push_back(text(" fails " +
                       (ids.empty() ? std::string("the candidate gate") : listed(ids, ", ")) +
                       ", " + where + "."));
    if (v != nullptr && !v->passed)
      out.push_back(text(" In " + v->plan + ": " + clip(v->why, 260, " …") + "."));
  }
  // Every other gate that failed decides too: the self-check (then nothing here can be
  // trusted) or the baseline.
  std::size_t shown = 0, more = 0;
  for (const auto& g : r.gates) {
    if (g.passed || &g == cand) continue;
    if (shown == kListed / 2) {
      ++more;
      continue;
    }
    ++shown;
    out.push_back(text(" "));
    out.push_back(strong("Gate " + clip(g.id, 80, "…") + " failed", Tone::fail));
    out.push_back(text(": " + clip(g.detail, 200, " …") +
                       (g.id.rfind("self-check", 0) == 0
                            ? " (the harness itself is in doubt: trust no number here)."
                            : ".")));
  }
  if (more > 0) out.push_back(text(fmt::format(" {} more gates failed (the gate table).", more)));
  return out;
}

Rich change_request(const RunRecord& r) {
  if (r.change_request.empty() && r.change_title.empty() && r.change_description.empty())
    return {strong("Change request:"),
            text(" "),
            text("none named. Name it with change_request (its id), change_title and "
                 "change_description in the configuration (dpcheck verify --config FILE)."),
            text(" The candidate is the variant judged: "),
            code(clip(r.candidate, 80, "…")),
            text(".")};
  Rich out{strong("Change request:"), text(" ")};
  if (!r.change_request.empty()) out.push_back(strong(clip(r.change_request, 80, "…")));
  if (!r.change_title.empty())
    out.push_back(text((r.change_request.empty() ? "" : " · ") + clip(r.change_title, 200, "…")));
  out.push_back(text(". Proposed change: " +
                     (r.change_description.empty() ? std::string("not described")
                                                   : clip(r.change_description, 400, "…")) +
                     ". Candidate variant: "));
  out.push_back(code(clip(r.candidate, 80, "…")));
  out.push_back(text("."));
  return out;
}

/// The numbers that carry the decision, each with its kind.
std::vector<Rich> evidence(const RunRecord& r, const PlanVerdict* v) {
  std::vector<Rich> items;
  const Quantity* ideal = memo(r, "lambda_ideal_deg_s");
  if (v != nullptr) {
    items.push_back(
        {strong("λ in " + v->plan + " (R-LOS-SENS):"), text(" "),
         text(v->lambda_measured
                  ? fmt::format("{} deg/s, {} of λ_ideal{} (measured from the variant's own "
                                "accept decisions at the memo's point; tolerance ±{:.3g} %, "
                                "derived: {} steps of the short format's cosine)",
                                format_number(v->lambda_deg_s, 6), pct(v->lambda_excess),
                                ideal ? " = " + format_number(ideal->value, 6) + " deg/s" : "",
                                r.plans.tolerance * 100, r.plans.tolerance_steps)
                  : std::string("not measurable: the variant's decisions give no limit"))});
    items.push_back(
        {strong("Through TNB_CL in " + v->plan + " (R-LOS-CHAIN):"), text(" "),
         text(v->chain_measured
                  ? fmt::format(
                        "50 % rate {:.3f} ± {:.3f} of the ideal test's; {} decisions "
                        "far from the limit differ from the ideal test's (at 95 %: ≤ {:.2g} "
                        "of debris accepted, ≤ {:.2g} rejected) (measured: debris Monte Carlo, {} "
                        "trials, seed {}, ± one standard error)",
                        v->ratio, v->ratio_se, v->far_excess_trials + v->far_missed_trials,
                        v->far_excess_hi, v->far_missed_hi, r.system.trials, r.system.seed)
                  : std::string("not measured"))});
  }
  const Quantity* approx = memo(r, "lambda_approx_deg_s");
  const Quantity* degr = memo(r, "degradation");
  if (approx != nullptr && degr != nullptr)
    items.push_back(
        {strong("The defect (flight software as built):"), text(" "),
         text(fmt::format("the small-angle matrix admits LOS rates up to {} deg/s, "
                          "{} (proven: the oracle's eq. (5), {} digits certified; "
                          "the memo: {}, {})",
                          format_number(approx->value, 6), pct(degr->value),
                          approx->certified_digits, approx->memo_figure, degr->memo_figure))});
  return items;
}

/// What the sensitivity table says of the candidate's own headline numbers: the
/// alternatives under which one of them changes its verdict, or that none does.
std::string sensitivity_caveat(const RunRecord& r) {
  const SensitivitySection& t = r.sensitivity;
  if (!t.ran)
    return " The debris and noise model (A-DEBRIS, A-NOISE) is assumed, not varied in this run.";
  std::vector<std::string> changed, applied;
  for (const SensitivityRow& row : t.rows) {
    if (row.variant != r.candidate) continue;
    for (std::size_t i = 0; i < row.alternatives.size() && i < t.alternatives.size(); ++i) {
      const SensitivityCell& c = row.alternatives[i];
      // The first screen names the ids; the label only where a verdict changes, cut before
      // its own explanation in parentheses.
      const SensitivityAlternative& a = t.alternatives[i];
      const std::string id = a.assumption;
      const std::string alt = a.label.substr(0, a.label.find(" (")) + " (" + id + ")";
      if (c.applicable && std::find(applied.begin(), applied.end(), id) == applied.end())
        applied.push_back(id);
      if (c.changes && std::find(changed.begin(), changed.end(), alt) == changed.end())
        changed.push_back(alt);
    }
  }
  std::string out;
  if (!changed.empty())
    out = " Under " + listed(changed, ", ") +
          " a headline number of the candidate changes its verdict (the Sensitivity table).";
  else if (!applied.empty())
    out = " Under every alternative of the Sensitivity table (" + listed(applied, ", ") +
          ") the candidate's headline numbers keep their verdicts.";
  return out + " The debris-rate law (A-DEBRIS) is assumed, not varied in this run.";
}

/// What could change the decision: the assumptions it rests on, with what the run measured
/// under their alternatives.
Rich caveats(const RunRecord& r, const PlanVerdict* v) {
  Rich out{strong("Caveats:"), text(" ")};
  std::string s;
  if (v != nullptr) {
    std::string other;
    for (const auto& x : r.plans.verdicts)
      if (x.variant == r.candidate && !x.gating)
        other += (other.empty() ? "" : ", ") + x.plan + " " + (x.passed ? "PASS" : "FAIL");
    s += "judged in " + v->plan +
         " (A-PLAN, A-LOS-PREC, A-TNBCL-PREC: the flight code's precision is not public)" +
         (other.empty() ? std::string(".") : "; in the other plans: " + other + ".");
  }
  const Quantity* ideal = memo(r, "lambda_ideal_deg_s");
  const FlightLambda* guard = flight(r, "hfp32", "guard-digit");
  const FlightLambda* wide = flight(r, "hfp32", "wide");
  if (guard != nullptr && wide != nullptr)
    s += fmt::format(
        " The short add (A-ADD): λ in hfp32 {} with one guard digit, {} with the "
        "wide add.",
        pct(guard->excess), pct(wide->excess));
  if (guard != nullptr && ideal != nullptr && ideal->value > 0 && guard->idealized_lambda_deg_s > 0)
    s += fmt::format(
        " The run-time routines as coded (RT-SQRT, RT-UNIT, RT-CROSS): with their "
        "idealized forms λ in hfp32 is {}.",
        pct(guard->idealized_lambda_deg_s / ideal->value - 1));
  s += sensitivity_caveat(r);
  out.push_back(text(s));
  return out;
}

Rich others(const RunRecord& r) {
  std::vector<std::string> items;
  for (const auto& x : r.plans.verdicts) {
    if (x.variant == r.candidate || x.plan != r.plans.candidate_plan || !x.production) continue;
    items.push_back(clip(x.variant, 60, "…") + " " + (x.passed ? "PASS" : "FAIL") +
                    (x.failing.empty() ? "" : " (" + listed(x.failing, ", ") + ")"));
  }
  if (items.empty()) return {};
  const std::string s = listed(items, "; ");
  return {strong("The other variants in " + r.plans.candidate_plan + ":"), text(" " + s + ".")};
}

Rich read_next(const std::string& report) {
  Rich out{strong("Read next:"), text(" the plan table below (every variant in every plan) · ")};
  const char* sections[] = {"Traceability matrix", "Assumptions", "Flight arithmetic (AP-101)",
                            "Mutant self-check"};
  for (std::size_t i = 0; i < std::size(sections); ++i) {
    if (i) out.push_back(text(" · "));
    out.push_back(link(sections[i], report + "#" + heading_anchor(sections[i])));
  }
  return out;
}

}  // namespace board
}  // namespace

std::vector<doc::Block> board_screen(const RunRecord& r, const std::string& report) {
  using namespace board;
  const PlanVerdict* v = gating_verdict(r);
  std::vector<doc::Block> out;
  out.push_back(Paragraph{decision(r, v)});
  List l;
  l.items.push_back(change_request(r));
  for (auto& e : evidence(r, v)) l.items.push_back(std::move(e));
  if (auto o = others(r); !o.empty()) l.items.push_back(std::move(o));
  l.items.push_back(caveats(r, v));
  l.items.push_back(read_next(report));
  out.push_back(std::move(l));
  return out;
}

}  // namespace dpcheck::reports
