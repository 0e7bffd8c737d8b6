// Step 4: the mutant catalogue and the benign candidates. A harness that cannot tell a
// broken variant from a good one proves nothing about the good one, so every mutant must
// be caught; one that flags a correct rewrite would block a correct change request, so no
// benign candidate may be. Both are judged on the requirements' operating domains.
#include <fmt/format.h>

#include "mutants/judge.hpp"
#include "mutants/registry.hpp"
#include "verify/evidence.hpp"
#include "verify/run_units.hpp"

namespace dpcheck::verify {

namespace {

std::string percent(int k, int n) { return n == 0 ? "n/a" : fmt::format("{:.1f}%", 100.0 * k / n); }

}  // namespace

std::vector<CheckResult> check_mutants(const properties::RunSettings& settings,
                                       const std::vector<Requirement>& reqs, Progress& progress,
                                       reports::RunRecord& record, const UnitResults* units) {
  const auto harmful = mutants::registry().entries();
  const auto benign = mutants::benign_registry().entries();
  const mutants::DomainOf domain_of = [&reqs](const std::string& id) -> const properties::Domain& {
    return domain_of_check(reqs, id);
  };
  progress.begin("mutant self-check", static_cast<int>(harmful.size() + benign.size()));
  int not_caught = 0, false_positives = 0;
  std::string missed, flagged;
  auto run = [&](const variants::Entry& e, bool is_benign) {
    const mutants::Row row =
        units != nullptr ? mutants::deserialize(unit_result(*units, mutant_unit_key(e.name))).at(0)
                         : mutants::judge_variant(e, settings, domain_of);
    progress.tick(std::string(e.name));
    reports::MutantRun m{row.variant, row.role, row.summary, {}, is_benign};
    for (const auto& cell : row.cells)
      if (!cell.caught_in.empty()) m.caught_by.push_back(cell.property_id);
    if (!is_benign && m.caught_by.empty()) {
      ++not_caught;
      missed += (missed.empty() ? "" : ", ") + m.mutant;
    }
    if (is_benign && !m.caught_by.empty()) {
      ++false_positives;
      flagged += (flagged.empty() ? "" : ", ") + m.mutant;
    }
    record.mutants.push_back(std::move(m));
  };
  for (const variants::Entry& e : harmful) run(e, false);
  for (const variants::Entry& e : benign) run(e, true);
  progress.end();
  const int n = static_cast<int>(harmful.size()), b = static_cast<int>(benign.size());
  record.metrics["mutants.total"] = n;
  record.metrics["mutants.not_caught"] = not_caught;
  record.metrics["benign.total"] = b;
  record.metrics["benign.caught"] = false_positives;
  return {CheckResult{"MUTANTS-CAUGHT", "harness", not_caught == 0 && n > 0,
                      "every mutant caught by at least one property",
                      fmt::format("{} of {} mutants caught (catch rate {})", n - not_caught, n,
                                  percent(n - not_caught, n)),
                      fmt::format("{} not caught", not_caught), "",
                      missed.empty() ? "" : "not caught: " + missed},
          CheckResult{"BENIGN-NOT-CAUGHT", "harness", false_positives == 0 && b > 0,
                      "no benign candidate (a correct rewrite) caught by any property",
                      fmt::format("{} of {} benign candidates caught (false-positive rate {})",
                                  false_positives, b, percent(false_positives, b)),
                      fmt::format("{} caught", false_positives), "",
                      flagged.empty() ? "" : "caught (false positives): " + flagged}};
}

}  // namespace dpcheck::verify
