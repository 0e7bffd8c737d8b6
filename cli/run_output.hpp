#pragma once
// The end of a verify or merge run: the report directory written atomically (with the PDF
// when asked), the summary appended where asked, and the gate lines on stdout; and a
// shard's record written for dpcheck merge.
#include <filesystem>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "distribute/shard.hpp"
#include "reports/run_record.hpp"
#include "verify/progress.hpp"
#include "verify/run_verify.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace dpcheck::cli {

/// The flags of every command that writes a report directory (verify, merge).
struct OutputFlags {
  std::string out = "dpcheck-out";
  std::string summary_to;
  CLI::Option* summary_opt = nullptr;
  bool pdf = false;
};

/// Declares --out, --summary-to and --pdf on sub, bound to f.
void add_output_flags(CLI::App& sub, OutputFlags& f);

/// Declares --baseline FILE on sub, bound to path.
void add_baseline_flag(CLI::App& sub, std::string& path);

/// Reads the --baseline file into o (UsageError naming the flag when it is not a record,
/// or a record of another configuration than config).
void load_baseline(const std::string& path, const verify::Config& config, verify::VerifyOptions& o);

/// Where a run's results go: --out, --pdf (the chromium found), --summary-to.
struct RunOutput {
  std::string out = "dpcheck-out";
  std::optional<std::filesystem::path> chromium;  ///< set: also print report.pdf
  std::optional<std::string> summary_to;          ///< set: append summary.md there
};

/// Checks the output flags before any work: --out a place a report can be written to (for a
/// shard: a directory its file can be written to), chromium on PATH for --pdf, a writable
/// --summary-to outside --out. Throws UsageError.
RunOutput check_output(const OutputFlags& f, bool shard = false);

/// Writes record's report directory (and PDF), appends the summary, and prints the gate
/// lines; returns the exit status (0 every gate passed, 1 one failed).
int write_run(const reports::RunRecord& record, const RunOutput& output, Io& io);

/// Computes the shard's units of the run and writes out/shard-I-of-N.json atomically.
int write_shard(const verify::Config& config, const verify::VerifyOptions& options,
                const distribute::Shard& shard, const std::string& out, verify::Progress& progress,
                Io& io);

}  // namespace dpcheck::cli
