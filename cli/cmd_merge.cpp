// dpcheck merge: puts the shard records of one `dpcheck verify --shard I/N` run back
// together and writes the same report directory, and decides the same gates, as the
// unsharded run.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/command.hpp"
#include "cli/run_output.hpp"
#include "verify/run_verify.hpp"
#include "verify/shard_record.hpp"

namespace dpcheck::cli {

namespace {

struct MergeFlags {
  std::vector<std::string> shards;
  OutputFlags output;
  std::string baseline;
  bool quiet = false;
  bool progress = false;
};

}  // namespace

Command make_merge_command() {
  return Command{
      "merge",
      "Merge the shard records of one `dpcheck verify --shard I/N` run (every I once) into the "
      "report directory the unsharded run writes. Exit 0: every gate passed; 1: a gate failed; "
      "2: bad usage or shards that do not form one run (nothing written)",
      [](CLI::App& sub) -> Action {
        auto f = std::make_shared<MergeFlags>();
        sub.add_option("shards", f->shards, "shard directories (or shard-I-of-N.json files)")
            ->required();
        add_output_flags(sub, f->output);
        add_baseline_flag(sub, f->baseline);
        sub.add_flag("-q,--quiet", f->quiet, "no progress on stderr");
        sub.add_flag("--progress", f->progress,
                     "progress lines on stderr when it is not a terminal (CI logs); a terminal "
                     "always shows the live bar");
        return [f](Io& io) {
          const RunOutput output = check_output(f->output);
          std::vector<verify::ShardRecord> records;
          verify::MergedShards merged;
          try {
            for (const auto& s : f->shards) records.push_back(verify::read_shard(s));
            merged = verify::merge_shards(records);
          } catch (const std::exception& e) {
            throw UsageError(e.what());
          }
          verify::VerifyOptions o;
          if (merged.config_source != "built-in default") o.config_path = merged.config_source;
          o.command_line = merged.command_line;
          o.units = &merged.units;
          load_baseline(f->baseline, merged.config, o);
          reports::RunRecord record;
          try {
            verify::Progress progress(std::cerr, verify::Progress::detect(f->quiet, f->progress));
            record = verify::run_verify(merged.config, o, progress);
          } catch (const std::exception& e) {
            throw UsageError(std::string("internal error: ") + e.what());
          }
          return write_run(record, output, io);
        };
      }};
}

}  // namespace dpcheck::cli
