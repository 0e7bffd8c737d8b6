#pragma once
// `dpcheck verify`: runs every check, evaluates the requirements, decides the gates, and
// returns the run record the reports are written from.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "reports/run_record.hpp"
#include "verify/config.hpp"
#include "verify/progress.hpp"

namespace dpcheck::verify {

struct VerifyOptions {
  std::optional<std::filesystem::path> config_path;
  std::optional<std::string> candidate;           ///< overrides the configuration's
  std::optional<std::uint64_t> seed;              ///< overrides the configuration's
  std::optional<int> cases;                       ///< overrides the configuration's
  std::optional<std::filesystem::path> baseline;  ///< where the baseline came from
  std::optional<reports::RunRecord>
      baseline_record;       ///< read before the run: a bad one is bad usage
  std::string command_line;  ///< recorded in provenance
};

/// Bad usage or input found before any work: one line, exit 2.
struct VerifyUsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The effective configuration: file (or built-in default) with the flags applied.
/// Throws ConfigError or VerifyUsageError.
Config resolve_config(const VerifyOptions& options);

/// Runs the whole verification for config. The record's `passed` is the gate verdict.
reports::RunRecord run_verify(const Config& config, const VerifyOptions& options,
                              Progress& progress);

}  // namespace dpcheck::verify
