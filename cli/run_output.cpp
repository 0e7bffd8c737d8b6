#include "cli/run_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "cli/pdf_print.hpp"
#include "cli/shared_flags.hpp"
#include "reports/report_dir.hpp"
#include "reports/report_text.hpp"
#include "verify/baseline.hpp"
#include "verify/provenance.hpp"
#include "verify/requirements.hpp"
#include "verify/run_units.hpp"
#include "verify/shard_record.hpp"

namespace dpcheck::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kOutAccepted = "a directory path";
constexpr const char* kSummaryAccepted =
    "a writable file outside --out to append summary.md to (created if missing)";

// p absolute, its symlinks resolved as far as it exists, without a trailing slash.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p, ec);
  r = r.lexically_normal();
  return r.has_filename() ? r : r.parent_path();
}

// Whether `inner` is `outer` or lies inside it, symlinks resolved.
bool inside(const fs::path& inner, const fs::path& outer) {
  const fs::path i = resolved(inner), o = resolved(outer);
  return std::mismatch(o.begin(), o.end(), i.begin(), i.end()).first == o.end();
}

// --summary-to must be appendable before the run starts: a CI step that finds out after a
// minute of work that $GITHUB_STEP_SUMMARY is unwritable has wasted the minute. A file is
// replaced by a copy written beside it, so its directory must be writable too.
void check_summary_target(const std::string& file, const std::string& out) {
  const char* accepted = kSummaryAccepted;
  if (file.empty()) throw UsageError(std::string("--summary-to: empty; accepted: ") + accepted);
  if (inside(file, out))
    throw UsageError("--summary-to: '" + file + "' is inside the report directory --out '" + out +
                     "', which the report replaces; accepted: " + accepted);
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (fs::is_directory(st) || (fs::exists(st) && ::access(file.c_str(), W_OK) != 0))
    throw UsageError("--summary-to: '" + file + "' is " +
                     (fs::is_directory(st) ? "a directory" : "not writable") +
                     "; accepted: " + accepted);
  if (fs::exists(st) && !fs::is_regular_file(st)) return;  // a device or FIFO: appended to
  const fs::path dir = resolved(file).parent_path();
  if (!fs::is_directory(dir, ec) || ::access(dir.c_str(), W_OK | X_OK) != 0)
    throw UsageError("--summary-to: '" + file + "': directory '" + dir.string() +
                     "' does not exist or is not writable; accepted: " + accepted);
}

}  // namespace

void add_output_flags(CLI::App& sub, OutputFlags& f) {
  non_empty(
      sub.add_option("--out", f.out, "report directory, replaced atomically (default dpcheck-out)")
          ->type_name("DIR"),
      kOutAccepted);
  f.summary_opt = non_empty(sub.add_option("--summary-to", f.summary_to,
                                           "also append summary.md to FILE (e.g. "
                                           "$GITHUB_STEP_SUMMARY)")
                                ->type_name("FILE"),
                            kSummaryAccepted);
  sub.add_flag("--pdf", f.pdf,
               "also print report.html to DIR/report.pdf with headless Chromium (must be "
               "installed)");
}

void add_baseline_flag(CLI::App& sub, std::string& path) {
  non_empty(sub.add_option("--baseline", path,
                           "results.json of a previous run: metric regressions fail the gate")
                ->type_name("FILE"),
            "the results.json of an earlier dpcheck verify or merge run");
}

void load_baseline(const std::string& path, const verify::Config& config,
                   verify::VerifyOptions& o) {
  if (path.empty()) return;
  try {
    o.baseline_record = verify::read_baseline(path);
    verify::check_baseline_configuration(*o.baseline_record, path, config);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--baseline: ") + e.what());
  }
  o.baseline = path;
}

RunOutput check_output(const OutputFlags& f, bool shard) {
  if (f.out.empty()) throw UsageError(std::string("--out: empty; accepted: ") + kOutAccepted);
  try {
    if (shard)
      reports::check_directory_target(f.out);
    else
      reports::check_report_target(f.out);
  } catch (const std::exception& e) {
    throw UsageError("--out: " + f.out + ": " + e.what() + "; accepted: " +
                     (shard ? "a writable directory, or one that can be created"
                            : "a new, empty or previous report's directory in a writable "
                              "place"));
  }
  const std::optional<std::string> summary_to =
      f.summary_opt != nullptr && f.summary_opt->count() > 0
          ? std::optional<std::string>(f.summary_to)
          : std::nullopt;
  RunOutput o;
  o.out = f.out;
  if (f.pdf && !(o.chromium = find_chromium()))
    throw UsageError(
        "--pdf: chromium not found on PATH; accepted: --pdf with headless Chromium "
        "installed (Debian: apt-get install chromium), or no --pdf");
  if (summary_to) check_summary_target(*summary_to, f.out);
  o.summary_to = summary_to;
  return o;
}

// The order, so that exit 2 leaves the report directory and the summary file as they were:
// 1. the new summary file (old content + summary.md) is staged beside it and fsynced: a full
//    disk stops the run here, before anything is replaced;
// 2. the report is built in its temporary directory (and the PDF printed there);
// 3. the report is swapped in, then the staged summary renamed over the file (a device is
//    appended to here); if that fails, the old report is swapped back.
int write_run(const reports::RunRecord& record, const RunOutput& output, Io& io) {
  int pages = 0;
  std::string pdf_error;
  std::string summary_error;
  try {
    std::optional<reports::StagedAppend> summary;
    if (output.summary_to) {
      const std::string text = reports::to_summary_markdown(record);
      try {
        // A blank line first, so the summary does not continue a paragraph already there.
        summary.emplace(*output.summary_to, "\n", text);
      } catch (const std::exception& e) {
        summary_error = e.what();
        throw;
      }
    }
    reports::write_report_dir(
        record, output.out,
        [&](const fs::path& tmp) {
          if (!output.chromium) return;
          try {
            pages = print_pdf(*output.chromium, tmp / "report.html", tmp / "report.pdf");
          } catch (const std::exception& e) {
            pdf_error = e.what();
            throw;
          }
        },
        [&] {
          if (!summary) return;
          try {
            summary->commit();
          } catch (const std::exception& e) {
            summary_error = e.what();
            throw;
          }
        });
  } catch (const std::exception& e) {
    if (!pdf_error.empty()) throw UsageError("--pdf: " + pdf_error + "; nothing written");
    if (!summary_error.empty())
      throw UsageError("--summary-to: " + std::string(e.what()) +
                       (std::string(e.what()) == summary_error
                            ? "; nothing written, the report directory left as it was"
                            : ""));
    throw UsageError("--out: " + output.out + ": " + e.what());
  }
  for (const auto& g : record.gates)
    io.out << fmt::format("{:<6} {}: {}\n", g.passed ? "PASS" : "FAIL", g.id, g.detail);
  io.out << fmt::format(
      "{} report in {}/ (summary.md, report.md, report.html{}, results.json, junit.xml)\n",
      record.passed ? "PASSED:" : "FAILED:", output.out, output.chromium ? ", report.pdf" : "");
  if (output.chromium) io.out << fmt::format("report.pdf: {} pages\n", pages);
  if (output.summary_to) io.out << "summary appended to " << *output.summary_to << "\n";
  return record.passed ? 0 : 1;
}

int write_shard(const verify::Config& config, const verify::VerifyOptions& options,
                const distribute::Shard& shard, const std::string& out, verify::Progress& progress,
                Io& io) {
  namespace fs = std::filesystem;
  verify::ShardRecord r;
  try {
    const verify::UnitPlan plan =
        verify::plan_units(config, verify::requirements(), verify::run_registry(config.candidate));
    r.units = verify::compute_units(plan, options.jobs, options.stall_timeout, &shard, progress);
    r.units_planned = plan.keys.size();
  } catch (const std::exception& e) {
    throw UsageError(std::string("internal error: ") + e.what());
  }
  const verify::BuildInfo b = verify::build_info();
  r.shard = shard;
  r.tool_version = b.tool_version;
  r.git_commit = b.git_commit;
  r.git_dirty = b.git_dirty;
  r.config_source = options.config_path ? options.config_path->string() : "built-in default";
  r.config_canonical = verify::canonical_json(config);
  r.command_line = options.command_line;
  const fs::path file = fs::path(out) / verify::shard_file_name(shard);
  try {
    verify::write_shard_file(file, verify::encode(r));
  } catch (const std::exception& e) {
    throw UsageError("--out: " + out + ": " + e.what());
  }
  io.out << fmt::format("shard {}: {} of {} units in {}\n", shard.text(), r.units.size(),
                        r.units_planned, file.string());
  return 0;
}

}  // namespace dpcheck::cli
