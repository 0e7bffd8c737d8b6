#pragma once
// The report directory, written atomically: a pipeline that finds DIR/results.json finds a
// whole report, never one cut short by a crash, a kill or a full disk.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// Every file of the report, relative path → content: summary.md, report.md, report.html,
/// results.json, junit.xml, figures/<id>.svg. Pure; throws std::invalid_argument on a
/// record the writers reject (bad figure, bad date).
std::map<std::string, std::string> render_report_files(const RunRecord& r);

/// Writes render_report_files(r) to out_dir (creating its parent directories).
///
/// Everything is rendered first, then written into a temporary sibling directory
/// out_dir + ".tmp-XXXXXX" (same filesystem, so the final rename is atomic), each file and
/// directory fsynced, then moved into place. An existing out_dir is replaced only if it is
/// empty or holds nothing but a previous report's files: it is swapped with the new one in
/// one renameat2(RENAME_EXCHANGE) and then deleted. Where the filesystem cannot exchange,
/// the old directory is renamed aside and the new one renamed in; in the instant between the
/// two renames out_dir does not exist (a reader sees no report, never a partial one).
///
/// On any failure the temporary directory is removed, an existing out_dir is left as it
/// was, and std::runtime_error (or std::invalid_argument, std::filesystem::filesystem_error)
/// is thrown. A process killed mid-write leaves only a stale ".tmp-" sibling.
///
/// `finish`, when given, runs on the temporary directory after the files are written and
/// before it is published (report.pdf is printed there); what it throws aborts the write.
void write_report_dir(const RunRecord& r, const std::filesystem::path& out_dir,
                      const std::function<void(const std::filesystem::path&)>& finish = {});

}  // namespace dpcheck::reports
