#include <fmt/format.h>

#include "properties/outcome_codec.hpp"
#include "properties/property.hpp"
#include "reports/metric_keys.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/evidence.hpp"
#include "verify/run_plans.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

namespace {

reports::PropertyRun flatten(const properties::PropertyDef& def, const properties::Outcome& o) {
  reports::PropertyRun r;
  r.property_id = o.property_id;
  r.title = def.title;
  r.variant = o.variant;
  r.scalar = std::string(properties::name(o.scalar));
  r.expectation = std::string(properties::name(o.expectation));
  r.status = std::string(properties::name(o.status));
  r.as_expected = o.as_expected;
  r.seed = o.seed;
  r.cases_run = o.cases_run;
  r.discards = o.discards;
  r.distribution = o.distribution;
  r.domain = o.domain;
  r.gating = o.gating;
  r.outside = o.outside;
  r.outside_failed = o.outside_failed;
  r.outside_example = o.outside_example;
  r.unresolved = properties::unresolved_text(o);
  if (o.counterexample) {
    r.counterexample = o.counterexample->fields;
    r.message = o.counterexample->message;
    r.replay = o.counterexample->replay;
  } else {
    r.message = o.error.empty() ? o.note : o.error;
  }
  return r;
}

/// ", 87 outside the domain (3 failing there: information)", and a run whose generated
/// cases were mostly discarded says so with the counts.
std::string outside_note(const properties::Outcome& o) {
  std::string s;
  if (o.outside > 0) s += fmt::format(", {} outside the domain", o.outside);
  if (o.outside_failed > 0) s += fmt::format(" ({} failing there: information)", o.outside_failed);
  if (o.discards > o.cases_run)
    s += fmt::format("; {} of the {} generated discarded: most", o.discards,
                     o.discards + o.cases_run);
  return s;
}

}  // namespace

Step<std::vector<reports::PropertyRun>> check_properties(
    const properties::RunSettings& settings, const std::vector<Requirement>& reqs,
    const variants::Registry& reg, Progress& progress, const std::set<std::string>* only,
    const UnitResults* units, const Config* plans) {
  Step<std::vector<reports::PropertyRun>> step;
  const auto& defs = properties::catalogue();
  const auto entries = reg.entries();
  // The memo's anomaly is the flight software's as built: the production variant of the
  // small-angle design (a mutant impersonating it does not count).
  const variants::Entry* as_built = variants::registry().first_of(variants::Design::approx_dp);
  auto selected = [&](const properties::PropertyDef& def) {
    return only == nullptr || only->count(def.id) > 0;
  };
  int total = 0;
  for (const auto& def : defs)
    for (const auto& e : entries)
      if (selected(def) && def.applies(e)) total += static_cast<int>(def.scalars.size());
  // With units the runs were computed in the step before (the long one): this step only
  // judges them, and its line must not read as the properties' own time.
  progress.begin(units != nullptr ? "properties: judging the computed runs" : "properties", total);

  std::vector<CheckResult>& out = step.checks;
  bool all_ran = true;
  std::string not_ran;
  bool anomaly_found = false;
  const std::string as_built_name = as_built != nullptr
                                        ? std::string(as_built->name)
                                        : "the small-angle design (none registered)";
  std::string anomaly_text = "P-COS-LE-1 did not run for " + as_built_name;
  for (const auto& def : defs) {
    if (!selected(def)) continue;
    // Each property is judged on the operating domain of the requirement that names it.
    const properties::Domain& domain = domain_of_check(reqs, def.id);
    const bool plan_judged = plans != nullptr && candidate_requirement(reqs, def.id) != nullptr;
    for (const auto& e : entries) {
      if (!def.applies(e)) continue;
      CheckResult c{def.id, std::string(e.name), true, "", "", "", def.tolerance, ""};
      c.expected = "holds on every generated case inside the domain";
      // Issue 20, item 2: a candidate-gated property also gates in the scalar of the plan
      // the variant's rows report (its own, or the candidate's), where it resolves its effect.
      std::optional<properties::Scalar> plan_scalar;
      std::string plan_id;
      if (plan_judged) {
        const Plan& p = reported_plan(*plans, e.name, e.plan);
        plan_scalar = property_scalar(p, def.through_chain);
        plan_id = std::string(p.id);
        if (!plan_scalar)
          c.expected += fmt::format(" (not judged in the plan {}: {})", plan_id, kMixedChainNote);
      }
      for (properties::Scalar s : def.scalars) {
        const properties::Outcome o =
            units != nullptr ? properties::decode_outcome(unit_result(
                                   *units, property_unit_key(def.id, e.name, properties::name(s))))
                             : properties::run_property(def, e, s, settings, domain);
        progress.tick(def.id + " " + std::string(e.name) + " " + std::string(properties::name(s)));
        step.section.push_back(flatten(def, o));
        using Status = properties::Outcome::Status;
        const bool unresolved = o.status == Status::not_resolvable;
        // Not resolvable fails nothing, but shows nothing either: trace() makes a row whose
        // only evidence in a gated scalar it is "not shown".
        const bool passed = o.status == Status::passed || unresolved;
        if (o.status == properties::Outcome::Status::gave_up ||
            o.status == properties::Outcome::Status::error) {
          all_ran = false;
          not_ran += fmt::format("{} {} {}: {}; ", def.id, e.name, properties::name(s), o.error);
        }
        // A scalar the domain does not list is run and reported, never gated, unless it is
        // the plan's and the property resolves its effect there.
        const bool in_plan = !o.gating && plan_scalar == s;
        std::string gated_note = o.gating ? "" : " (not gated: information)";
        if (in_plan) {
          gated_note = unresolved ? fmt::format(
                                        " (the plan {}'s scalar, not gated: not "
                                        "resolvable there)",
                                        plan_id)
                                  : fmt::format(" (gated: the plan {}'s scalar)", plan_id);
          if (!unresolved) {
            c.passed = c.passed && passed;
            if (o.status == Status::passed || o.status == Status::failed)
              c.resolved_in.insert(std::string(properties::name(s)));
          }
        }
        if (o.gating) {
          c.passed = c.passed && passed;
          if (unresolved)
            c.unresolved_in[std::string(properties::name(s))] = properties::unresolved_text(o);
          else if (o.status == Status::passed || o.status == Status::failed)
            c.resolved_in.insert(std::string(properties::name(s)));
        }
        c.measured += fmt::format("{}{}: {} ({} cases{}){}", c.measured.empty() ? "" : "; ",
                                  properties::name(s), properties::name(o.status), o.cases_run,
                                  outside_note(o), gated_note);
        if (o.counterexample) {
          c.detail += fmt::format("{}: {} | counterexample {} | replay: {}; ", properties::name(s),
                                  o.counterexample->message, o.counterexample->fields,
                                  o.counterexample->replay);
          if (def.id == "P-COS-LE-1" && as_built != nullptr && e.name == as_built->name &&
              !anomaly_found) {
            anomaly_found = true;
            anomaly_text = fmt::format("cosine above 1 found in {}: {}", properties::name(s),
                                       o.counterexample->fields);
          }
        }
        step.metrics[reports::metric_key::property_failed(def.id, e.name, properties::name(s))] =
            o.status == properties::Outcome::Status::failed ? 1 : 0;
      }
      out.push_back(std::move(c));
    }
  }
  progress.end();
  if (only != nullptr) return step;  // a partial run: the harness checks need every property
  out.push_back(CheckResult{"PROPERTIES-RAN", "harness", all_ran, "no property errored or gave up",
                            all_ran ? "all ran" : "some did not complete", "", "", not_ran});
  out.push_back(CheckResult{"ANOMALY-COSINE", "harness", anomaly_found,
                            "P-COS-LE-1 finds and shrinks a cosine above 1 for " + as_built_name,
                            anomaly_text, "", "", ""});
  return step;
}

}  // namespace dpcheck::verify
