#pragma once
// `dpcheck verify`: runs every check, evaluates the requirements, decides the gates, and
// returns the run record the reports are written from.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "distribute/process_pool.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"
#include "verify/candidates.hpp"
#include "verify/config.hpp"
#include "verify/progress.hpp"
#include "verify/run_units.hpp"

namespace dpcheck::verify {

struct VerifyOptions {
  std::optional<std::filesystem::path> config_path;
  std::optional<std::string> candidate;           ///< overrides the configuration's
  std::optional<std::string> plan;                ///< --plan: overrides the configuration's
  std::optional<std::uint64_t> seed;              ///< overrides the configuration's
  std::optional<int> cases;                       ///< overrides the configuration's
  std::optional<long long> mc_trials;             ///< overrides system.trials
  std::optional<std::filesystem::path> baseline;  ///< where the baseline came from
  std::optional<reports::RunRecord>
      baseline_record;       ///< read before the run: a bad one is bad usage
  std::string command_line;  ///< recorded in provenance
  /// Worker processes for the run's units (properties, mutant self-check): --jobs.
  int jobs = 1;
  /// A worker that uses no CPU for this long on a unit fails the run: DPCHECK_STALL_SECONDS.
  std::chrono::milliseconds stall_timeout = distribute::kDefaultStallTimeout;
  /// The units already computed (dpcheck merge of shard records): none is computed again.
  const UnitResults* units = nullptr;
};

/// The effective configuration: file (or built-in default) with the flags applied.
/// Throws ConfigError or VerifyUsageError.
Config resolve_config(const VerifyOptions& options);

/// Runs the whole verification for config. The record's `passed` is the gate verdict.
reports::RunRecord run_verify(const Config& config, const VerifyOptions& options,
                              Progress& progress);

/// The candidate gate alone: every check behind a candidate-gated requirement, run for
/// candidate only, by the same functions and on the same domains as run_verify, and traced
/// and gated the same way. Each (property, variant, scalar) and the variant comparison
/// draw their cases from the run seed and the variant's name alone, so the rows equal the
/// candidate's rows of a full run with the same configuration (tests/verify asserts it).
struct CandidateGate {
  reports::Gate gate;
  std::vector<reports::RequirementResult> rows;
  std::vector<reports::PropertyRun> properties;
};
CandidateGate gate_candidate(const Config& config, const variants::Entry& candidate,
                             Progress& progress);

}  // namespace dpcheck::verify
