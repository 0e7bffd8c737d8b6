// dpcheck verify: the CI gate. Runs every check, writes the report directory atomically,
// and exits 0 when every gate passes, 1 when one fails, 2 on bad usage, bad config or an
// internal error.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <ostream>

#include "cli/command.hpp"
#include "cli/pdf_print.hpp"
#include "reports/report_dir.hpp"
#include "reports/summary_document.hpp"
#include "verify/baseline.hpp"
#include "verify/run_verify.hpp"

namespace dpcheck::cli {

namespace {

struct VerifyFlags {
  std::string config;
  std::string candidate;
  std::string out = "dpcheck-out";
  std::string baseline;
  std::string seed;
  std::string cases;
  std::string summary_to;
  CLI::Option* summary_opt = nullptr;
  bool pdf = false;
  bool quiet = false;
};

namespace fs = std::filesystem;

// --summary-to must be appendable before the run starts: a CI step that finds out after a
// minute of work that $GITHUB_STEP_SUMMARY is unwritable has wasted the minute.
void check_summary_target(const std::string& file) {
  const char* accepted = "a writable file to append summary.md to (created if missing)";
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
  std::error_code ec;
  const bool had_text = fs::exists(file, ec) && fs::file_size(file, ec) > 0;
  std::ofstream out(file, std::ios::binary | std::ios::app);
  // A blank line first, so the summary does not continue a paragraph already there.
  out << (had_text ? "\n" : "") << summary;
  out.flush();
  if (!out) throw UsageError("--summary-to: '" + file + "': write failed");
}

std::uint64_t parse_seed(const std::string& s) {
  const char* accepted = "an unsigned 64-bit integer (0 to 18446744073709551615)";
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos ||
      (s.size() == 20 && s > "18446744073709551615"))
    throw UsageError("--seed: '" + s + "' is not accepted; accepted: " + accepted);
  return std::stoull(s);
}

int parse_cases(const std::string& s) {
  if (s.empty() || s.size() > 8 || s.find_first_not_of("0123456789") != std::string::npos ||
      std::stoll(s) < 1 || std::stoll(s) > 10000000)
    throw UsageError("--cases: '" + s +
                     "' is not accepted; accepted: an integer from 1 to 10000000");
  return static_cast<int>(std::stoll(s));
}

std::string command_line(const VerifyFlags& f) {
  std::string c = "dpcheck verify";
  auto add = [&](const char* flag, const std::string& v) {
    if (!v.empty()) c += std::string(" ") + flag + " " + v;
  };
  add("--config", f.config);
  add("--candidate", f.candidate);
  add("--out", f.out);
  add("--baseline", f.baseline);
  add("--seed", f.seed);
  add("--cases", f.cases);
  add("--summary-to", f.summary_to);
  if (f.pdf) c += " --pdf";
  return c;
}

}  // namespace

Command make_verify_command() {
  return Command{
      "verify",
      "Run the whole verification and write DIR/summary.md, report.md, report.html, results.json, "
      "junit.xml, figures/*.svg (and report.pdf with --pdf). Exit 0: every gate passed; 1: a gate "
      "failed; 2: bad usage, bad config or "
      "internal error",
      [](CLI::App& sub) -> Action {
        auto f = std::make_shared<VerifyFlags>();
        sub.add_option("--config", f->config,
                       "JSON configuration file (default: the built-in memo configuration)");
        sub.add_option("--candidate", f->candidate,
                       "the variant to gate (default exact_dp, the memo's recommendation)");
        sub.add_option("--out", f->out,
                       "report directory, replaced atomically (default dpcheck-out)");
        sub.add_option("--baseline", f->baseline,
                       "results.json of a previous run: metric regressions fail the gate");
        sub.add_option("--seed", f->seed, "run seed (default from the configuration, 19791001)");
        sub.add_option("--cases", f->cases,
                       "cases per property, variant and scalar (default 1000)");
        f->summary_opt =
            sub.add_option("--summary-to", f->summary_to,
                           "also append summary.md to FILE (e.g. $GITHUB_STEP_SUMMARY)")
                ->type_name("FILE");
        sub.add_flag("--pdf", f->pdf,
                     "also print report.html to DIR/report.pdf with headless Chromium (must be "
                     "installed)");
        sub.add_flag("-q,--quiet", f->quiet, "no progress on stderr");
        return [f](Io& io) {
          std::optional<fs::path> chromium;
          if (f->pdf && !(chromium = find_chromium()))
            throw UsageError(
                "--pdf: chromium not found on PATH; accepted: --pdf with headless Chromium "
                "installed (Debian: apt-get install chromium), or no --pdf");
          if (f->summary_opt->count() > 0) check_summary_target(f->summary_to);
          verify::VerifyOptions o;
          if (!f->config.empty()) o.config_path = f->config;
          if (!f->candidate.empty()) o.candidate = f->candidate;
          if (!f->seed.empty()) o.seed = parse_seed(f->seed);
          if (!f->cases.empty()) o.cases = parse_cases(f->cases);
          if (f->out.empty()) throw UsageError("--out: empty; accepted: a directory path");
          o.command_line = command_line(*f);
          verify::Config config;
          try {
            config = verify::resolve_config(o);
          } catch (const std::exception& e) {
            throw UsageError(e.what());
          }
          if (!f->baseline.empty()) {
            try {
              o.baseline_record = verify::read_baseline(f->baseline);
            } catch (const std::exception& e) {
              throw UsageError(std::string("--baseline: ") + e.what());
            }
            o.baseline = f->baseline;
          }
          reports::RunRecord record;
          try {
            verify::Progress progress(std::cerr, verify::Progress::detect(f->quiet));
            record = verify::run_verify(config, o, progress);
          } catch (const std::exception& e) {
            throw UsageError(std::string("internal error: ") + e.what());
          }
          int pages = 0;
          std::string pdf_error;
          try {
            reports::write_report_dir(record, f->out, [&](const fs::path& tmp) {
              if (!chromium) return;
              try {
                pages = print_pdf(*chromium, tmp / "report.html", tmp / "report.pdf");
              } catch (const std::exception& e) {
                pdf_error = e.what();
                throw;
              }
            });
          } catch (const std::exception& e) {
            if (!pdf_error.empty()) throw UsageError("--pdf: " + pdf_error + "; nothing written");
            throw UsageError("--out: " + f->out + ": " + e.what());
          }
          if (f->summary_opt->count() > 0)
            append_summary(f->summary_to, reports::to_summary_markdown(record));
          for (const auto& g : record.gates)
            io.out << fmt::format("{:<6} {}: {}\n", g.passed ? "PASS" : "FAIL", g.id, g.detail);
          io.out << fmt::format(
              "{} report in {}/ (summary.md, report.md, report.html{}, results.json, "
              "junit.xml)\n",
              record.passed ? "PASSED:" : "FAILED:", f->out, chromium ? ", report.pdf" : "");
          if (chromium) io.out << fmt::format("report.pdf: {} pages\n", pages);
          if (f->summary_opt->count() > 0)
            io.out << "summary appended to " << f->summary_to << "\n";
          return record.passed ? 0 : 1;
        };
      }};
}

}  // namespace dpcheck::cli
