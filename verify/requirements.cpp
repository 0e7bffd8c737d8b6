#include "verify/requirements.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "verify/requirement_domain.hpp"

namespace dpcheck::verify {

namespace data {
extern const char* const kRequirementsJson;
}

std::vector<Requirement> parse_requirements(const std::string& json_text) {
  const auto j = nlohmann::json::parse(json_text);
  if (j.value("schema", "") != "dpcheck-requirements/1")
    throw std::runtime_error("requirements: schema must be dpcheck-requirements/1");
  std::vector<Requirement> out;
  std::set<std::string> ids;
  for (const auto& r : j.at("requirements")) {
    Requirement q;
    q.id = r.at("id").get<std::string>();
    if (!ids.insert(q.id).second) throw std::runtime_error("requirements: duplicate id " + q.id);
    q.statement = r.at("statement").get<std::string>();
    q.source = r.at("source").get<std::string>();
    q.method = r.at("method").get<std::string>();
    q.applies_to = r.at("applies_to").get<std::string>();
    q.gate = r.at("gate").get<std::string>();
    q.finding_on_fail = r.value("on_fail", "fail") == "finding";
    q.checks = r.at("checks").get<std::vector<std::string>>();
    if (r.contains("metric")) {
      const auto& m = r.at("metric");
      q.metric = MetricCriterion{m.at("name"), m.at("expected"), m.at("tolerance"), m.at("unit")};
    }
    static const std::set<std::string> methods{"analysis", "oracle", "property test", "simulation"};
    if (!methods.count(q.method))
      throw std::runtime_error("requirements: " + q.id + ": unknown method " + q.method);
    if (q.applies_to != "harness" && q.applies_to != "variants")
      throw std::runtime_error("requirements: " + q.id +
                               ": applies_to must be harness or variants");
    if (q.gate != "self-check" && q.gate != "candidate" && q.gate != "none")
      throw std::runtime_error("requirements: " + q.id +
                               ": gate must be self-check, candidate or none");
    if (q.checks.empty()) throw std::runtime_error("requirements: " + q.id + ": no checks");
    if (r.contains("domain")) q.domain = parse_domain(q.id, r.at("domain"), q.domain_note);
    if (q.applies_to == "variants" && !q.domain)
      throw std::runtime_error("requirements: " + q.id +
                               ": a variant requirement must state the domain it is judged on");
    out.push_back(std::move(q));
  }
  return out;
}

const std::vector<Requirement>& requirements() {
  static const std::vector<Requirement> r = parse_requirements(data::kRequirementsJson);
  return r;
}

const properties::Domain& domain_of_check(const std::vector<Requirement>& reqs,
                                          const std::string& check) {
  const Requirement* first = nullptr;
  for (const auto& q : reqs) {
    if (!q.domain || std::find(q.checks.begin(), q.checks.end(), check) == q.checks.end()) continue;
    if (q.gate != "none") return *q.domain;
    if (!first) first = &q;
  }
  return first ? *first->domain : properties::Domain::unrestricted();
}

const Requirement* candidate_requirement(const std::vector<Requirement>& reqs,
                                         const std::string& check) {
  for (const auto& q : reqs)
    if (q.gate == "candidate" &&
        std::find(q.checks.begin(), q.checks.end(), check) != q.checks.end())
      return &q;
  return nullptr;
}

namespace {

/// "not shown in hfp32: P-X not resolvable in hfp32: <why>; ..." for each gated scalar in
/// which the checks' property runs were all not resolvable, or "".
std::string not_shown_in(const std::vector<const CheckResult*>& checks) {
  std::map<std::string, std::string> unresolved;  // scalar → what the runs there said
  for (const CheckResult* c : checks)
    for (const auto& [scalar, why] : c->unresolved_in)
      unresolved[scalar] += (unresolved[scalar].empty() ? "" : "; ") + c->check + " " + why;
  std::string out;
  for (const auto& [scalar, why] : unresolved) {
    const bool resolved = std::any_of(checks.begin(), checks.end(), [&](const CheckResult* c) {
      return c->resolved_in.count(scalar) > 0;
    });
    if (!resolved) out += (out.empty() ? "" : "; ") + ("not shown in " + scalar + ": " + why);
  }
  return out;
}

}  // namespace

Traceability trace(const std::vector<Requirement>& reqs, const std::vector<CheckResult>& results,
                   const std::vector<std::string>& variants, const std::string& candidate) {
  using V = reports::RequirementResult::Verdict;
  Traceability t;
  std::set<std::string> named;
  for (const auto& q : reqs) {
    named.insert(q.checks.begin(), q.checks.end());
    const std::vector<std::string> rows_for =
        q.applies_to == "harness" ? std::vector<std::string>{"harness"} : variants;
    for (const auto& variant : rows_for) {
      std::vector<const CheckResult*> mine;
      for (const auto& c : results)
        if (c.variant == variant &&
            std::find(q.checks.begin(), q.checks.end(), c.check) != q.checks.end())
          mine.push_back(&c);
      // A variant-level requirement whose checks do not apply to a variant (e.g. the
      // inner-product norm for the cross-product test) has no row for it.
      if (mine.empty()) {
        if (q.applies_to == "harness" || variant == candidate)
          t.requirements_without_check.push_back(q.id + " (" + variant + ")");
        continue;
      }
      reports::RequirementResult row;
      row.requirement_id = q.id;
      row.statement = q.statement;
      row.source = q.source;
      row.method = q.method;
      row.variant = variant;
      row.gating = q.gate == "self-check" || (q.gate == "candidate" && variant == candidate);
      bool all_passed = true;
      auto join = [](std::string& into, const std::string& add) {
        if (add.empty()) return;
        into += (into.empty() ? "" : "; ") + add;
      };
      for (const CheckResult* c : mine) {
        all_passed = all_passed && c->passed;
        join(row.check, c->check);
        join(row.expected, c->expected);
        join(row.measured, c->measured);
        join(row.margin, c->margin);
        join(row.tolerance, c->tolerance);
        if (!c->passed) join(row.detail, c->check + ": " + c->detail);
      }
      row.verdict = all_passed ? V::pass : (q.finding_on_fail ? V::finding : V::fail);
      if (all_passed) {
        const std::string not_shown = not_shown_in(mine);
        if (!not_shown.empty()) row.verdict = V::not_evaluated, row.detail = not_shown;
      }
      if (!all_passed && q.domain) row.detail = "judged on " + q.domain->text + ": " + row.detail;
      if (row.verdict == V::finding) row.gating = false;
      t.rows.push_back(std::move(row));
    }
  }
  std::set<std::string> orphans;
  for (const auto& c : results)
    if (!named.count(c.check)) orphans.insert(c.check);
  t.checks_without_requirement.assign(orphans.begin(), orphans.end());
  return t;
}

}  // namespace dpcheck::verify
