#pragma once
// Regression against a previous run: every metric of the baseline's results.json is
// compared with this run's under a relative tolerance.
#include <filesystem>
#include <string>
#include <vector>

#include "reports/run_record.hpp"
#include "verify/config.hpp"

namespace dpcheck::verify {

/// The relative tolerance for one metric: pass/fail counts (property.*, mutants.*) must
/// match exactly, certified oracle values (memo.*, oracle.*) to 1e-12, everything
/// measured from the variants (λ, accuracy, figures) to the configured tolerance.
double relative_tolerance_for(const std::string& metric, double configured);

/// Compares current metrics with those of the baseline record. A metric regresses when it
/// moved by more than its relative tolerance times max(|baseline|, 1e-300), or is missing
/// now. Metrics new in this run are not regressions.
std::vector<reports::BaselineComparison> compare_with_baseline(const reports::RunRecord& baseline,
                                                               const reports::RunRecord& current,
                                                               double configured_rel_tolerance);

/// Reads a results.json; throws std::runtime_error naming the file on any problem: not a
/// readable file (a directory is named as one), not a run record, or no metrics in it
/// (a baseline that compares nothing would pass every run).
reports::RunRecord read_baseline(const std::filesystem::path& path);

/// The baseline gate: current compared with baseline under config's baseline_rel_tolerance
/// (compare_with_baseline), passed when no metric regressed; its detail names the first five
/// that did. source names the baseline for the gate's id ("baseline: <source>").
struct BaselineGate {
  std::vector<reports::BaselineComparison> comparisons;
  reports::Gate gate;
};
BaselineGate baseline_gate(const Config& config, const reports::RunRecord& baseline,
                           const reports::RunRecord& current, const std::string& source);

/// The configuration fields a baseline may differ in: labels and the comparison's own
/// tolerance, none of which moves a metric.
inline const std::vector<std::string> kBaselineFreeFields = {
    "case_name", "change_request", "change_title", "change_description", "baseline_rel_tolerance"};

/// Refuses (std::runtime_error naming path, the first field that differs and both values)
/// a baseline recorded under another effective configuration than config's: another seed,
/// case count, trial count, ... makes every metric move for no fault of the code.
void check_baseline_configuration(const reports::RunRecord& baseline,
                                  const std::filesystem::path& path, const Config& config);

}  // namespace dpcheck::verify
