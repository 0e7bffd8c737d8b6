#pragma once
// The end of a verify or merge run: the report directory written atomically and the gate
// lines on stdout; and a shard's record written for dpcheck merge.
#include <string>

#include "cli/command.hpp"
#include "distribute/shard.hpp"
#include "reports/run_record.hpp"
#include "verify/progress.hpp"
#include "verify/run_verify.hpp"

namespace dpcheck::cli {

/// Writes record's report directory to out and the gate lines to io.out; returns the exit
/// status (0 every gate passed, 1 one failed). A directory that cannot be written is a
/// UsageError naming --out.
int write_run(const reports::RunRecord& record, const std::string& out, Io& io);

/// Computes the shard's units of the run and writes out/shard-I-of-N.json atomically.
int write_shard(const verify::Config& config, const verify::VerifyOptions& options,
                const distribute::Shard& shard, const std::string& out, verify::Progress& progress,
                Io& io);

}  // namespace dpcheck::cli
