// dpcheck verify: the CI gate. Runs every check, writes the report directory atomically,
// and exits 0 when every gate passes, 1 when one fails, 2 on bad usage, bad config or an
// internal error.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <ostream>

#include "cli/command.hpp"
#include "cli/run_output.hpp"
#include "cli/shared_flags.hpp"
#include "distribute/process_pool.hpp"
#include "distribute/shard.hpp"
#include "verify/baseline.hpp"
#include "verify/run_plans.hpp"
#include "verify/run_verify.hpp"

namespace dpcheck::cli {

namespace {

struct VerifyFlags {
  std::string config;
  std::string candidate;
  std::string plan;
  OutputFlags output;
  std::string baseline;
  std::string seed;
  std::string cases;
  std::string jobs;
  std::string shard;
  std::string mc_trials;
  bool quiet = false;
  bool progress = false;
};

constexpr const char* kSeedAccepted = "an unsigned 64-bit integer (0 to 18446744073709551615)";
constexpr const char* kCasesAccepted = "an integer from 1 to 10000000";
constexpr const char* kMcTrialsAccepted = "an integer from 1 to 100000000";
constexpr const char* kJobsAccepted = "an integer from 1 to 256";

std::uint64_t parse_seed(const std::string& s) {
  if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos ||
      (s.size() == 20 && s > "18446744073709551615"))
    throw UsageError("--seed: '" + s + "' is not accepted; accepted: " + kSeedAccepted);
  return std::stoull(s);
}

int parse_cases(const std::string& s) {
  if (s.empty() || s.size() > 8 || s.find_first_not_of("0123456789") != std::string::npos ||
      std::stoll(s) < 1 || std::stoll(s) > 10000000)
    throw UsageError("--cases: '" + s + "' is not accepted; accepted: " + kCasesAccepted);
  return static_cast<int>(std::stoll(s));
}

long long parse_mc_trials(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos ||
      std::stoll(s) < 1 || std::stoll(s) > 100000000)
    throw UsageError("--mc-trials: '" + s + "' is not accepted; accepted: " + kMcTrialsAccepted);
  return std::stoll(s);
}

int parse_jobs(const std::string& s) {
  if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(s) < 1 || std::stoi(s) > 256)
    throw UsageError("--jobs: '" + s + "' is not accepted; accepted: " + kJobsAccepted);
  return std::stoi(s);
}

// DPCHECK_STALL_SECONDS: how long a --jobs worker may use no CPU on a unit before the run
// fails; 0 turns the watchdog off (a debugger stopping a worker).
std::chrono::milliseconds parse_stall_seconds(const std::string& s) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(s) > 86400)
    throw UsageError("DPCHECK_STALL_SECONDS: '" + s +
                     "' is not accepted; accepted: an integer from 0 (no watchdog) to 86400 "
                     "(seconds)");
  return std::chrono::seconds(std::stoi(s));
}

// What determines the results, not where they go (--out, --summary-to, --pdf) or how the
// work is split (--jobs, --shard): a sharded run merged and an unsharded run record the
// same line.
std::string command_line(const VerifyFlags& f) {
  std::string c = "dpcheck verify";
  auto add = [&](const char* flag, const std::string& v) {
    if (!v.empty()) c += std::string(" ") + flag + " " + v;
  };
  add("--config", f.config);
  add("--candidate", f.candidate);
  add("--plan", f.plan);
  add("--baseline", f.baseline);
  add("--seed", f.seed);
  add("--cases", f.cases);
  add("--mc-trials", f.mc_trials);
  return c;
}

}  // namespace

Command make_verify_command() {
  return Command{
      "verify",
      "Run the whole verification and write DIR/summary.md, report.md, report.html, results.json, "
      "junit.xml, figures/*.svg (and report.pdf with --pdf). Exit 0: every gate passed; 1: a gate "
      "failed; 2: bad usage, bad config or internal error (nothing written)",
      [](CLI::App& sub) -> Action {
        auto f = std::make_shared<VerifyFlags>();
        non_empty(sub.add_option("--config", f->config,
                                 "JSON configuration file (default: the built-in memo "
                                 "configuration)")
                      ->type_name("FILE"),
                  "a readable JSON configuration file");
        non_empty(sub.add_option("--candidate", f->candidate,
                                 "the variant to gate (default cross_product, the memo's fix "
                                 "that meets every requirement in every plan)")
                      ->type_name("VARIANT"),
                  "a variant name (dpcheck variants) or a test candidate from mutants/");
        non_empty(sub.add_option("--plan", f->plan,
                                 "the arithmetic plan the candidate is gated in: SCALAR, DOUBLE, "
                                 "MIXED, SCALAR-WIDE, DOUBLE-WIDE (default: the candidate's own, "
                                 "SCALAR for the production variants)")
                      ->type_name("PLAN"),
                  "a plan name: " + verify::plan_names());
        add_output_flags(sub, f->output);
        add_baseline_flag(sub, f->baseline);
        non_empty(
            sub.add_option("--seed", f->seed, "run seed (default from the configuration, 19791001)")
                ->type_name("N"),
            kSeedAccepted);
        non_empty(sub.add_option("--cases", f->cases,
                                 "cases per property, variant and scalar (default 1000)")
                      ->type_name("N"),
                  kCasesAccepted);
        non_empty(sub.add_option("--mc-trials", f->mc_trials,
                                 "debris Monte Carlo trials, overrides system.trials (default "
                                 "from the configuration, 40000)")
                      ->type_name("N"),
                  kMcTrialsAccepted);
        non_empty(sub.add_option("--jobs", f->jobs,
                                 "worker processes for properties and the mutant self-check "
                                 "(default: the cores available); the results are identical "
                                 "for every count")
                      ->type_name("N"),
                  kJobsAccepted);
        non_empty(sub.add_option("--shard", f->shard,
                                 "I/N: compute only this machine's share of the units and write "
                                 "DIR/shard-I-of-N.json for `dpcheck merge` (0 <= I < N)")
                      ->type_name("I/N"),
                  "I/N with integers 0 <= I < N");
        sub.add_flag("-q,--quiet", f->quiet, "no progress on stderr");
        sub.add_flag("--progress", f->progress,
                     "progress lines on stderr when it is not a terminal (CI logs); a terminal "
                     "always shows the live bar");
        return [f](Io& io) {
          const RunOutput output = check_output(f->output, !f->shard.empty());
          verify::VerifyOptions o;
          if (!f->config.empty()) o.config_path = f->config;
          if (!f->candidate.empty()) o.candidate = f->candidate;
          if (!f->plan.empty()) o.plan = f->plan;
          if (!f->seed.empty()) o.seed = parse_seed(f->seed);
          if (!f->cases.empty()) o.cases = parse_cases(f->cases);
          if (!f->mc_trials.empty()) o.mc_trials = parse_mc_trials(f->mc_trials);
          o.command_line = command_line(*f);
          verify::Config config;
          try {
            config = verify::resolve_config(o);
          } catch (const std::exception& e) {
            throw UsageError(e.what());
          }
          load_baseline(f->baseline, config, o);
          o.jobs = f->jobs.empty() ? distribute::available_cores() : parse_jobs(f->jobs);
          if (const char* stall = std::getenv("DPCHECK_STALL_SECONDS"))
            o.stall_timeout = parse_stall_seconds(stall);
          verify::Progress progress(std::cerr, verify::Progress::detect(f->quiet, f->progress));
          if (!f->shard.empty()) {
            distribute::Shard shard;
            try {
              shard = distribute::parse_shard(f->shard);
            } catch (const std::invalid_argument& e) {
              throw UsageError(e.what());
            }
            if (o.baseline_record || output.chromium || output.summary_to)
              throw UsageError(
                  "--shard: not accepted with --baseline, --pdf or --summary-to; accepted: give "
                  "them to dpcheck merge");
            return write_shard(config, o, shard, f->output.out, progress, io);
          }
          reports::RunRecord record;
          try {
            record = verify::run_verify(config, o, progress);
          } catch (const std::exception& e) {
            throw UsageError(std::string("internal error: ") + e.what());
          }
          return write_run(record, output, io);
        };
      }};
}

}  // namespace dpcheck::cli
