#pragma once
// The requirements catalogue (requirements/requirements.json, compiled into the binary)
// and its evaluation against the checks a run produced: the traceability matrix.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "properties/domain.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::verify {

struct MetricCriterion {
  std::string name;  ///< key in RunRecord::metrics
  std::string expected;
  std::string tolerance;
  std::string unit;
};

struct Requirement {
  std::string id;
  std::string statement;
  std::string source;
  std::string method;      ///< analysis | oracle | property test | simulation
  std::string applies_to;  ///< harness | variants
  std::string gate;        ///< self-check | candidate | none
  bool finding_on_fail = false;
  std::vector<std::string> checks;
  std::optional<MetricCriterion> metric;
  /// The operating domain it is judged on ("domain"; required when applies_to is
  /// variants): the properties behind it gate only inside it.
  std::optional<properties::Domain> domain;
  std::string domain_note;  ///< what the generators draw inside it, for reviewers
};

/// The domain check id is judged on: that of the first gating requirement naming it, else
/// of the first naming it, else unrestricted.
const properties::Domain& domain_of_check(const std::vector<Requirement>& reqs,
                                          const std::string& check);

/// The candidate-gated requirement naming check, or nullptr: those checks are judged in the
/// candidate's arithmetic plan too (check_properties, check_plans).
const Requirement* candidate_requirement(const std::vector<Requirement>& reqs,
                                         const std::string& check);

/// The compiled-in catalogue; throws std::runtime_error if it is malformed (a build defect).
const std::vector<Requirement>& requirements();
/// Parses a catalogue text (used by requirements() and by tests of bad catalogues).
std::vector<Requirement> parse_requirements(const std::string& json_text);

/// One check's result for one variant ("harness" for self-checks).
struct CheckResult {
  std::string check;
  std::string variant;
  bool passed = false;
  std::string expected;
  std::string measured;
  std::string margin;
  std::string tolerance;
  std::string detail;
  /// Property checks, per gated scalar: where a run resolved what it tests (passed or
  /// failed), and where it was not resolvable, with "not resolvable in <scalar>: <why>".
  std::set<std::string> resolved_in{};
  std::map<std::string, std::string> unresolved_in{};
};

struct Traceability {
  std::vector<reports::RequirementResult> rows;
  std::vector<std::string> requirements_without_check;  ///< "R-X (variant)" with no result
  std::vector<std::string> checks_without_requirement;  ///< check ids no requirement names
};

/// Builds the matrix: one row per requirement and variant ("harness" rows for self-checks).
/// candidate is the variant whose rows gate. A row none of whose checks failed is "not
/// shown" (Verdict::not_evaluated) when, in some gated scalar, its property checks ran there
/// and none resolved what it tests: its only evidence in that scalar showed nothing.
Traceability trace(const std::vector<Requirement>& reqs, const std::vector<CheckResult>& results,
                   const std::vector<std::string>& variants, const std::string& candidate);

}  // namespace dpcheck::verify
