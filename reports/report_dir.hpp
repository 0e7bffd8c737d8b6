#pragma once
// The report directory, written atomically: a pipeline that finds DIR/results.json finds a
// whole report, never one cut short by a crash, a kill or a full disk. And the temporaries
// that make it atomic: named for the process that made them, removed on every exit path,
// and removed by the next report when a killed run left them behind.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// Every file of the report, relative path → content: summary.md, report.md, report.html,
/// results.json, junit.xml, figures/<id>.svg. Pure; throws std::invalid_argument on a
/// record the writers reject (bad figure, bad date).
std::map<std::string, std::string> render_report_files(const RunRecord& r);

/// Writes render_report_files(r) to out_dir (creating its parent directories).
///
/// Everything is rendered first, then written into a temporary sibling directory
/// out_dir + ".tmp-PID-XXXXXX" (same filesystem, so the final rename is atomic; PID is this
/// process), each file and directory fsynced, then moved into place. An existing out_dir is
/// replaced only if it is empty or holds nothing but a previous report's files: it is
/// swapped with the new one in one renameat2(RENAME_EXCHANGE) and then deleted. Where the
/// filesystem cannot exchange, the old directory is renamed aside (out_dir + ".old-PID-XXXXXX")
/// and the new one renamed in; in the instant between the two renames out_dir does not exist
/// (a reader sees no report, never a partial one).
///
/// `finish`, when given, runs on the temporary directory after the files are written and
/// before it is published (report.pdf is printed there); what it throws aborts the write.
/// `commit`, when given, runs once the new report is in place and before the old one is
/// deleted (--summary-to is published there); what it throws puts the old report back (or
/// removes the new one where there was none) and is rethrown.
///
/// On any failure the temporary directory and the parent directories this call created are
/// removed, an existing out_dir is left as it was, and std::runtime_error (or
/// std::invalid_argument, std::filesystem::filesystem_error) is thrown. After a successful
/// publish, the temporaries that killed runs left beside out_dir are removed
/// (remove_stale_temporaries). A process killed mid-write leaves only a ".tmp-PID-" sibling.
void write_report_dir(const RunRecord& r, const std::filesystem::path& out_dir,
                      const std::function<void(const std::filesystem::path&)>& finish = {},
                      const std::function<void()>& commit = {});

/// Checks, before any work, that write_report_dir(out_dir) can succeed as far as can be told
/// without the report: out_dir names a directory (not '.', '..' or '/'), is not a file or a
/// symlink, is new, empty or a previous report, and its nearest existing ancestor is a
/// directory in which a directory can be created (tried: one is created and removed, so a
/// read-only mount, an immutable directory or /proc is found even by root). Throws
/// std::runtime_error or std::invalid_argument naming what is wrong.
void check_report_target(const std::filesystem::path& out_dir);

/// One file published durably: text written to "FILE.partial" (truncated first), fsynced,
/// renamed over file, then file's directory fsynced (created first when missing), so a reader
/// finds the old file or the whole new one, also after a power cut. The same synced write as
/// the report directory's files. Throws std::runtime_error "cannot write '<FILE.partial>':
/// <errno text>" (or create, rename, fsync directory), the partial file removed.
void write_file_durably(const std::filesystem::path& file, const std::string& text);

/// The same for a directory that files are written into (a shard's --out): an existing
/// directory in which a file can be created, or one that can be created.
void check_directory_target(const std::filesystem::path& dir);

/// A file's new content, `separator` + `text` appended to what it holds, staged beside it
/// and published by commit(): the file is never seen half-appended, and a full disk is found
/// before commit. A regular file (or a missing one, created) is copied with the text into
/// "DIR/.NAME.tmp-PID-XXXXXX" (same directory; mode and, for root, owner of the original),
/// fsynced, and renamed over it by commit(); a symlink is resolved first, so its target is
/// replaced. Anything else that is not a directory (a character device like /dev/stdout,
/// a FIFO) cannot be replaced: commit() appends `text` to it (no separator), and a write
/// error is thrown from there. A regular file that is a mount point (bind-mounted alone into
/// a container; rename fails with EBUSY) is appended to in place by commit(), and cut back to
/// its old size if that fails. The separator is written only when the file is not empty.
/// Throws std::runtime_error naming the file and the errno. The destructor removes an
/// uncommitted staged copy.
class StagedAppend {
 public:
  StagedAppend(const std::filesystem::path& file, const std::string& separator,
               const std::string& text);
  ~StagedAppend();
  StagedAppend(const StagedAppend&) = delete;
  StagedAppend& operator=(const StagedAppend&) = delete;
  void commit();

 private:
  std::filesystem::path target_;  ///< the file replaced (symlinks resolved)
  std::filesystem::path staged_;  ///< empty: appended in place by commit()
  std::string text_;              ///< what commit() appends in place (when it must)
  bool committed_ = false;
};

/// Removes the temporaries (report directories, staged files) this process has made and not
/// yet published or removed; returns how many. For a SIGTERM/SIGINT path that ends the run:
/// call it from ordinary code once the signal has been noted (it allocates, so it is not
/// async-signal-safe). A run killed outright leaves them to remove_stale_temporaries.
std::size_t remove_temporaries() noexcept;

/// Removes what killed runs left beside `target`: the directories "LEAF.tmp-PID-XXXXXX" and
/// "LEAF.old-PID-XXXXXX" that hold nothing but report files, and the files
/// ".LEAF.tmp-PID-XXXXXX", whose process PID no longer exists on this machine
/// (kill(PID, 0) fails with ESRCH). Returns what it removed. Anything else is left alone:
/// the temporaries of live runs and names of other forms. A run in another PID namespace
/// (another container or machine sharing the directory) is not seen from here: its live
/// temporaries look stale, so such runs must not share one parent directory at once.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& target);

}  // namespace dpcheck::reports
