#include "cli/run_output.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <ostream>

#include "reports/report_dir.hpp"
#include "verify/provenance.hpp"
#include "verify/requirements.hpp"
#include "verify/run_units.hpp"
#include "verify/shard_record.hpp"

namespace dpcheck::cli {

int write_run(const reports::RunRecord& record, const std::string& out, Io& io) {
  try {
    reports::write_report_dir(record, out);
  } catch (const std::exception& e) {
    throw UsageError("--out: " + out + ": " + e.what());
  }
  for (const auto& g : record.gates)
    io.out << fmt::format("{:<6} {}: {}\n", g.passed ? "PASS" : "FAIL", g.id, g.detail);
  io.out << fmt::format("{} report in {}/ (report.md, report.html, results.json, junit.xml)\n",
                        record.passed ? "PASSED:" : "FAILED:", out);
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
    r.units = verify::compute_units(plan, options.jobs, &shard, progress);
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
  const fs::path dir(out);
  const fs::path file = dir / verify::shard_file_name(shard);
  const fs::path tmp = dir / (verify::shard_file_name(shard) + ".partial");
  std::error_code ec;
  fs::create_directories(dir, ec);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << verify::encode(r);
    f.close();
    if (ec || !f) {
      fs::remove(tmp, ec);
      throw UsageError("--out: " + out + ": cannot write " + file.filename().string());
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw UsageError("--out: " + out + ": cannot write " + file.filename().string());
  }
  io.out << fmt::format("shard {}: {} of {} units in {}\n", shard.text(), r.units.size(),
                        r.units_planned, file.string());
  return 0;
}

}  // namespace dpcheck::cli
