#pragma once
// What `dpcheck verify --shard I/N` writes and `dpcheck merge` reads: one machine's unit
// results with everything needed to prove the shards belong to one run.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "distribute/shard.hpp"
#include "verify/config.hpp"
#include "verify/run_units.hpp"

namespace dpcheck::verify {

struct ShardRecord {
  distribute::Shard shard;
  std::string tool_version;
  std::string git_commit;
  bool git_dirty = false;
  std::string config_source;      ///< "built-in default" or the --config path
  std::string config_canonical;   ///< canonical_json of the effective configuration
  std::string command_line;       ///< the verify invocation, as an unsharded run records it
  std::size_t units_planned = 0;  ///< units of the whole run (every shard)
  UnitResults units;              ///< this shard's
  std::string file;               ///< where it was read from (messages); not in the record
};

/// The file name inside a shard's --out directory: shard-I-of-N.json.
std::string shard_file_name(const distribute::Shard& s);

/// The record as JSON text, and back. decode throws std::invalid_argument naming file.
/// The text carries the SHA-256 of every field and of every unit's result ("sha256"), and
/// decode refuses a record whose content does not match them, naming the field or unit.
/// The digests catch a record changed or corrupted after it was written, not a forger.
std::string encode(const ShardRecord& r);
ShardRecord decode_shard(const std::string& text, const std::string& file);

/// Writes text to file atomically and durably, with the report directory's synced write
/// (reports::write_file_durably: FILE.partial written, fsynced and renamed over file, the
/// directory created first and fsynced after). Throws std::runtime_error naming the step, the
/// file and the system's reason (strerror), with the partial file removed.
void write_shard_file(const std::filesystem::path& file, const std::string& text);

/// Reads a shard record from a file, or from the one shard-*.json in a directory.
ShardRecord read_shard(const std::filesystem::path& path);

/// The shards of one run put together: their configuration and every unit. Throws
/// std::invalid_argument (one line) when they are not exactly the N shards of one run of
/// this build: different configurations (naming the first field that differs, with both
/// values), commits or counts, a shard missing or given twice, a unit missing, not of the
/// run's plan or in the wrong shard, or a unit's result that no run could have computed
/// (UnitPlan::fault: counts outside the trials, cases run not the cases configured, ...).
struct MergedShards {
  Config config;
  std::string config_source;
  std::string command_line;
  UnitResults units;
};
MergedShards merge_shards(const std::vector<ShardRecord>& shards);

}  // namespace dpcheck::verify
