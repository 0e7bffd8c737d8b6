#pragma once
// What the binary was built from and with: the build half of a run's provenance.
#include <map>
#include <string>

namespace dpcheck::verify {

namespace build {
extern const char* const kGitCommit;  ///< generated at build time
extern const bool kGitDirty;
}  // namespace build

struct BuildInfo {
  std::string tool_version;
  std::string git_commit;
  bool git_dirty = false;
  std::string compiler;
  std::string compiler_flags;
  std::string build_type;
  std::map<std::string, std::string> libraries;  ///< library → version
};

/// The build this binary came from.
BuildInfo build_info();

/// The run date, ISO 8601 UTC ("2026-12-13T08:00:00"): SOURCE_DATE_EPOCH when set (for
/// reproducible reports), else the clock. Throws std::invalid_argument when
/// SOURCE_DATE_EPOCH is set but is not a non-negative integer.
std::string run_date_utc();

}  // namespace dpcheck::verify
