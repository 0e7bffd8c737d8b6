#include "cli/run_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "cli/pdf_print.hpp"
#include "cli/shared_flags.hpp"
#include "reports/report_dir.hpp"
#include "reports/summary_document.hpp"
#include "verify/baseline.hpp"
#include "verify/provenance.hpp"
#include "verify/requirements.hpp"
#include "verify/run_units.hpp"
#include "verify/shard_record.hpp"

namespace dpcheck::cli {

namespace {

constexpr const char* kOutAccepted = "a directory path";
constexpr const char* kSummaryAccepted =
    "a writable file to append summary.md to (created if missing)";

// --summary-to must be appendable before the run starts: a CI step that finds out after a
// minute of work that $GITHUB_STEP_SUMMARY is unwritable has wasted the minute.
void check_summary_target(const std::string& file) {
  namespace fs = std::filesystem;
  const char* accepted = kSummaryAccepted;
  if (file.empty()) throw UsageError(std::string("--summary-to: empty; accepted: ") + accepted);
  std::error_code ec;
  const auto st = fs::status(file, ec);
  if (fs::exists(st)) {
    if (fs::is_directory(st) || ::access(file.c_str(), W_OK) != 0)
      throw UsageError("--summary-to: '" + file + "' is " +
                       (fs::is_directory(st) ? "a directory" : "not writable") +
                       "; accepted: " + accepted);
    return;
  }
  fs::path parent = fs::path(file).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK) != 0)
    throw UsageError("--summary-to: '" + file + "': directory '" + parent.string() +
                     "' does not exist or is not writable; accepted: " + accepted);
}

void append_summary(const std::string& file, const std::string& summary) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool had_text = fs::exists(file, ec) && fs::file_size(file, ec) > 0;
  std::ofstream out(file, std::ios::binary | std::ios::app);
  // A blank line first, so the summary does not continue a paragraph already there.
  out << (had_text ? "\n" : "") << summary;
  out.flush();
  if (!out) throw UsageError("--summary-to: '" + file + "': write failed");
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

RunOutput check_output(const OutputFlags& f) {
  if (f.out.empty()) throw UsageError(std::string("--out: empty; accepted: ") + kOutAccepted);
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
  if (summary_to) check_summary_target(*summary_to);
  o.summary_to = summary_to;
  return o;
}

int write_run(const reports::RunRecord& record, const RunOutput& output, Io& io) {
  namespace fs = std::filesystem;
  int pages = 0;
  std::string pdf_error;
  try {
    reports::write_report_dir(record, output.out, [&](const fs::path& tmp) {
      if (!output.chromium) return;
      try {
        pages = print_pdf(*output.chromium, tmp / "report.html", tmp / "report.pdf");
      } catch (const std::exception& e) {
        pdf_error = e.what();
        throw;
      }
    });
  } catch (const std::exception& e) {
    if (!pdf_error.empty()) throw UsageError("--pdf: " + pdf_error + "; nothing written");
    throw UsageError("--out: " + output.out + ": " + e.what());
  }
  if (output.summary_to) append_summary(*output.summary_to, reports::to_summary_markdown(record));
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
