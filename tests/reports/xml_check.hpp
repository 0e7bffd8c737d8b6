#pragma once
// External checkers for the writers' output (xmllint, chromium), run as subprocesses. Each
// says whether the tool exists, so a test can report SKIPPED instead of passing untested.
#include <filesystem>
#include <string>

namespace dpcheck::reports::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` through /bin/sh.
CommandResult run_command(const std::string& command);

/// True when `program` is on PATH.
bool have_program(const std::string& program);

/// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Single-quoted for /bin/sh.
std::string shell_quote(const std::string& s);

/// xmllint's complaint about `xml`, "" when well-formed or when xmllint is absent
/// (callers that must not pass untested check have_program("xmllint") first).
std::string xml_wellformed_error(const std::string& xml);

/// xmllint's complaint about `xml` against the XSD at `schema`, "" when valid.
std::string xml_schema_error(const std::string& xml, const std::filesystem::path& schema);

}  // namespace dpcheck::reports::testing
