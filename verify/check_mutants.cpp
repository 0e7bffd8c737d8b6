// Step 4: the mutant catalogue. A harness that cannot tell a broken variant from a good
// one proves nothing about the good one, so every mutant must be caught.
#include <fmt/format.h>

#include "mutants/judge.hpp"
#include "mutants/registry.hpp"
#include "verify/evidence.hpp"

namespace dpcheck::verify {

std::vector<CheckResult> check_mutants(const properties::RunSettings& settings, Progress& progress,
                                       reports::RunRecord& record) {
  const auto entries = mutants::registry().entries();
  progress.begin("mutant self-check", static_cast<int>(entries.size()));
  int not_caught = 0;
  std::string missed;
  for (const variants::Entry& e : entries) {
    const mutants::Row row = mutants::judge_variant(e, settings);
    progress.tick(std::string(e.name));
    reports::MutantRun m{row.variant, row.role, row.summary, {}};
    for (const auto& cell : row.cells)
      if (!cell.caught_in.empty()) m.caught_by.push_back(cell.property_id);
    if (m.caught_by.empty()) {
      ++not_caught;
      missed += (missed.empty() ? "" : ", ") + m.mutant;
    }
    record.mutants.push_back(std::move(m));
  }
  progress.end();
  record.metrics["mutants.total"] = static_cast<double>(entries.size());
  record.metrics["mutants.not_caught"] = not_caught;
  return {CheckResult{
      "MUTANTS-CAUGHT", "harness", not_caught == 0 && !entries.empty(),
      "every mutant caught by at least one property",
      fmt::format("{} of {} mutants caught", entries.size() - not_caught, entries.size()),
      fmt::format("{} not caught", not_caught), "", missed.empty() ? "" : "not caught: " + missed}};
}

}  // namespace dpcheck::verify
