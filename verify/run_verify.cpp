#include "verify/run_verify.hpp"

#include <fmt/format.h>

#include <set>

#include "mutants/registry.hpp"
#include "narrative/assumptions.hpp"
#include "narrative/findings.hpp"
#include "oracle/backends.hpp"
#include "variants/registry.hpp"
#include "verify/baseline.hpp"
#include "verify/evidence.hpp"
#include "verify/provenance.hpp"
#include "verify/requirements.hpp"
#include "verify/run_plans.hpp"
#include "verify/sensitivity.hpp"
#include "verify/sha256.hpp"
#include "verify/system.hpp"

namespace dpcheck::verify {

Config resolve_config(const VerifyOptions& options) {
  Config c = options.config_path ? load_config(*options.config_path) : default_config();
  if (options.candidate) c.candidate = *options.candidate;
  if (options.plan) {
    if (!find_plan(*options.plan))
      throw VerifyUsageError("--plan: '" + *options.plan +
                             "' is not a plan; accepted: " + plan_names());
    c.plan = *options.plan;
  }
  if (options.seed) c.seed = *options.seed;
  if (options.cases) c.cases = *options.cases;
  if (options.mc_trials) c.system.trials = *options.mc_trials;
  if (!find_candidate(c.candidate))
    throw VerifyUsageError(
        "--candidate: '" + c.candidate +
        "' is not a registered variant; accepted: " + variants::registry().names() +
        " (production), or a test candidate: " + mutants::benign_registry().names() + ", " +
        mutants::registry().names());
  return c;
}

namespace {

reports::Provenance provenance(const Config& c, const VerifyOptions& o) {
  const BuildInfo b = build_info();
  reports::Provenance p;
  p.tool_version = b.tool_version;
  p.git_commit = b.git_commit;
  p.git_dirty = b.git_dirty;
  p.compiler = b.compiler;
  p.compiler_flags = b.compiler_flags;
  p.build_type = b.build_type;
  p.libraries = b.libraries;
  p.seed = c.seed;
  p.cases = c.cases;
  p.config_source = o.config_path ? o.config_path->string() : "built-in default";
  p.config_canonical = canonical_json(c);
  p.config_sha256 = sha256_hex(p.config_canonical);
  p.date_utc = run_date_utc();
  p.command_line = o.command_line;
  return p;
}

std::vector<reports::TolCase> tol_cases(const Config& c) {
  std::vector<reports::TolCase> out;
  for (const auto& t : c.tol_cases) {
    const oracle::MemoAnswer a = memo_at(c.delta_rad, t, c.interval_s);
    out.push_back(reports::TolCase{t.name, a.tol12.decimal, t.lambda_ideal_deg_s.value_or(""),
                                   t.assumption, t.note});
  }
  return out;
}

/// The one place the record is written from the steps: a step's checks join the run's, its
/// metrics and figures the record's (in the order of the steps), and its section is returned
/// for the caller to place.
template <class Section>
Section take(Step<Section>&& step, std::vector<CheckResult>& checks, reports::RunRecord& r) {
  checks.insert(checks.end(), std::make_move_iterator(step.checks.begin()),
                std::make_move_iterator(step.checks.end()));
  for (auto& [k, v] : step.metrics) r.metrics[k] = v;
  for (auto& f : step.figures) r.figures.push_back(std::move(f));
  return std::move(step.section);
}

reports::Gate gate_of(const std::string& id, const std::vector<Requirement>& reqs,
                      const std::vector<reports::RequirementResult>& rows, auto&& selects) {
  reports::Gate g{id, true, ""};
  for (const auto& r : rows) {
    if (!r.gating || !selects(r)) continue;
    if (r.verdict != reports::RequirementResult::Verdict::pass) {
      g.passed = false;
      g.detail += (g.detail.empty() ? "failed: " : ", ") + r.requirement_id;
      // A failure is only as meaningful as the domain it was judged on: name it, and say
      // first when the variant could not even be measured.
      std::string why = r.detail.find(kNotMeasurable) != std::string::npos ? kNotMeasurable : "";
      for (const auto& q : reqs)
        if (q.id == r.requirement_id && q.domain)
          why += (why.empty() ? "judged on " : "; judged on ") + q.domain->text;
      if (!why.empty()) g.detail += " (" + why + ")";
    }
  }
  if (g.passed) g.detail = "every requirement met";
  return g;
}

/// The candidate gate's line names where it was judged (issue 20, item 4): the IEEE types and
/// the candidate's plan with its tolerance, and what failed in the plan.
void name_plan(reports::Gate& g, const reports::PlanSection& s, const std::string& candidate) {
  const reports::PlanVerdict* v = nullptr;
  for (const auto& x : s.verdicts)
    if (x.variant == candidate && x.gating) v = &x;
  std::string where = fmt::format(
      "judged in float, double, long double, mp50 and the plan {} (tolerance +-{} steps = "
      "{:.3g} % of lambda_ideal)",
      s.candidate_plan, s.tolerance_steps, s.tolerance * 100);
  if (g.passed)
    g.detail = "every requirement met, " + where;
  else if (v != nullptr && !v->passed)
    g.detail += "; in the plan " + v->plan + ": " + v->why + "; " + where;
  else
    g.detail += "; " + where;
}

}  // namespace

reports::RunRecord run_verify(const Config& config, const VerifyOptions& options,
                              Progress& progress) {
  reports::RunRecord r;
  r.case_name = config.case_name;
  r.change_request = config.change_request;
  r.change_title = config.change_title;
  r.change_description = config.change_description;
  r.candidate = config.candidate;
  r.provenance = provenance(config, options);
  r.tol_cases = tol_cases(config);
  const auto& reqs = requirements();

  std::vector<CheckResult> checks;
  progress.begin("memo reproduction (oracle)", 1);
  r.memo_values = take(check_memo(reqs), checks, r);
  progress.end();
  const variants::Registry reg = run_registry(config.candidate);
  progress.begin("sensitivity from variant decisions", 1);
  for (auto& c : check_anomaly_lambda()) checks.push_back(std::move(c));
  take(check_lambda(config, reg), checks, r);
  r.flight = take(check_flight(), checks, r);
  progress.end();
  UnitResults computed;
  const UnitResults* units = options.units;
  if (units == nullptr) {
    computed = compute_units(plan_units(config, reqs, reg), options.jobs, options.stall_timeout,
                             nullptr, progress);
    units = &computed;
  }
  const properties::RunSettings settings{config.seed, config.cases};
  r.properties =
      take(check_properties(settings, reqs, reg, progress, nullptr, units, &config), checks, r);
  const properties::RunSettings mutant_settings{config.seed, std::min(config.cases, kMutantCases)};
  MutantSection mutants = take(check_mutants(mutant_settings, reqs, progress, units), checks, r);
  r.mutants = std::move(mutants.runs);
  r.mutant_rates = std::move(mutants.rates);
  r.accuracy = take(run_analyses(config, reg, units), checks, r);
  r.system = take(check_system(config, reg, progress, units), checks, r);
  progress.begin("arithmetic plans: lambda, TOL12 design", 1);
  r.plans = take(check_plans(config, reg, r.properties, r.system), checks, r);
  progress.end();
  // The headline flight numbers under the assumptions' alternatives (issue 19, item 4).
  r.sensitivity = sensitivity_section(config, reg, *units, r);

  std::vector<std::string> names;
  for (const auto& e : reg.entries()) names.emplace_back(e.name);
  Traceability t = trace(reqs, checks, names, config.candidate);
  r.requirements = std::move(t.rows);
  r.requirements_without_check = std::move(t.requirements_without_check);
  r.checks_without_requirement = std::move(t.checks_without_requirement);

  r.gates.push_back(
      gate_of("self-check", reqs, r.requirements,
              [](const reports::RequirementResult& q) { return q.variant == "harness"; }));
  r.gates.push_back(
      gate_of("candidate: " + config.candidate, reqs, r.requirements,
              [&](const reports::RequirementResult& q) { return q.variant == config.candidate; }));
  name_plan(r.gates.back(), r.plans, config.candidate);
  if (options.baseline_record) {
    BaselineGate b = baseline_gate(config, *options.baseline_record, r,
                                   options.baseline ? options.baseline->string() : "given");
    r.baseline = std::move(b.comparisons);
    r.gates.push_back(std::move(b.gate));
  }
  r.passed = true;
  for (const auto& g : r.gates) r.passed = r.passed && g.passed;
  r.assumption_register = narrative::assumption_register(r);
  r.findings = narrative::write_findings(r);
  return r;
}

CandidateGate gate_candidate(const Config& config, const variants::Entry& candidate,
                             Progress& progress) {
  const auto& all = requirements();
  std::vector<Requirement> gating;
  std::set<std::string> checks;
  for (const auto& q : all)
    if (q.gate == "candidate") {
      gating.push_back(q);
      checks.insert(q.checks.begin(), q.checks.end());
    }
  variants::Registry reg;
  reg.add(0, candidate);
  std::vector<CheckResult> results = check_lambda(config, reg).checks;
  auto keep = [&](std::vector<CheckResult>&& more) {
    results.insert(results.end(), std::make_move_iterator(more.begin()),
                   std::make_move_iterator(more.end()));
  };
  // The plans are the candidate's (judged_plans, candidate_plan read config.candidate).
  Config as_candidate = config;
  as_candidate.candidate = std::string(candidate.name);
  const properties::RunSettings settings{config.seed, config.cases};
  auto properties = check_properties(settings, all, reg, progress, &checks, nullptr, &as_candidate);
  keep(std::move(properties.checks));
  keep(check_accuracy(config, reg, progress).checks);
  // The plans' checks read the Monte Carlo through TNB_CL in the candidate's plans (the
  // system step's own checks are the self-check's, or LAMBDA-MEASURABLE, which check_lambda
  // gave).
  const auto system = check_system(as_candidate, reg, progress, nullptr);
  auto plans = check_plans(as_candidate, reg, properties.section, system.section);
  keep(std::move(plans.checks));
  const std::string name(candidate.name);
  Traceability t = trace(gating, results, {name}, name);
  CandidateGate out;
  out.gate = gate_of("candidate: " + name, all, t.rows,
                     [&](const reports::RequirementResult& q) { return q.variant == name; });
  name_plan(out.gate, plans.section, name);
  out.rows = std::move(t.rows);
  out.properties = std::move(properties.section);
  return out;
}

}  // namespace dpcheck::verify
