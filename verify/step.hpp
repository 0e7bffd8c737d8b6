#pragma once
// What a step of the run returns (issue 21): the step writes nothing; run_verify assembles
// the record from the steps' results in one place.
#include <map>
#include <string>
#include <vector>

#include "reports/run_record.hpp"
#include "verify/requirements.hpp"

namespace dpcheck::verify {

/// What one step of the run gives: its checks, its section of the record (NoSection for a
/// step that has none), the metrics it measured (reports/metric_keys.hpp) and the figures it
/// drew, in the order they are shown.
struct NoSection {};
template <class Section>
struct Step {
  std::vector<CheckResult> checks;
  Section section{};
  std::map<std::string, double> metrics;
  std::vector<reports::Figure> figures;
};

/// The memo's values at its own point (record.memo_values).
using MemoValues = std::map<std::string, reports::Quantity>;
/// The mutant self-check's rows and rates (record.mutants, record.mutant_rates).
struct MutantSection {
  std::vector<reports::MutantRun> runs;
  std::vector<reports::MutantRate> rates;
};

}  // namespace dpcheck::verify
