#include "reports/report_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "reports/html_writer.hpp"
#include "reports/json_writer.hpp"
#include "reports/junit_writer.hpp"
#include "reports/markdown_writer.hpp"
#include "reports/summary_document.hpp"
#include "reports/svg_writer.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kTopLevel = {"summary.md", "report.md",  "report.html", "results.json",
                                         "junit.xml",  "report.pdf", "figures"};

[[noreturn]] void sys_fail(const std::string& what, const fs::path& p, int err = errno) {
  throw std::runtime_error("report: " + what + " '" + p.string() + "': " + std::strerror(err));
}

void write_synced(const fs::path& p, const std::string& content) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) sys_fail("cannot create", p);
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      sys_fail("cannot write", p, err);
    }
    done += static_cast<std::size_t>(n);
  }
  // Data on disk before the rename publishes it; otherwise a power cut after the rename
  // could leave a complete-looking directory of empty files.
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    sys_fail("cannot fsync", p, err);
  }
  if (::close(fd) != 0) sys_fail("cannot close", p);
}

void fsync_file(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) sys_fail("cannot open", p);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) sys_fail("cannot fsync", p, err);
}

void fsync_dir(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) sys_fail("cannot open directory", p);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) sys_fail("cannot fsync directory", p, err);
}

fs::path make_temp_dir(const fs::path& target, const char* suffix) {
  std::string tmpl = target.string() + suffix;
  if (::mkdtemp(tmpl.data()) == nullptr) sys_fail("cannot create temporary directory", tmpl);
  return tmpl;
}

// Only an empty directory or a previous report may be replaced: `--out ~` must not delete
// a home directory.
bool replaceable(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!kTopLevel.contains(name)) return false;
    if (name == "figures") {
      if (!e.is_directory() || e.is_symlink()) return false;
      for (const auto& f : fs::directory_iterator(e.path())) {
        if (!f.is_regular_file() || f.path().extension() != ".svg") return false;
      }
    } else if (!e.is_regular_file() || e.is_symlink()) {
      return false;
    }
  }
  return true;
}

bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS) sys_fail("cannot exchange with", b);
#else
  (void)a, (void)b;
#endif
  return false;
}

// Moves the finished temporary directory to target; afterwards `tmp` holds the old report
// (or nothing) and may be deleted.
void publish(const fs::path& tmp, const fs::path& target) {
  const auto st = fs::symlink_status(target);
  if (!fs::exists(st)) {
    if (std::rename(tmp.c_str(), target.c_str()) != 0) sys_fail("cannot rename into", target);
    return;
  }
  if (!fs::is_directory(st)) {
    throw std::runtime_error("report: '" + target.string() +
                             "' exists and is not a directory; refusing to replace it");
  }
  if (!replaceable(target)) {
    throw std::runtime_error("report: '" + target.string() +
                             "' exists and holds files that are not a dpcheck report; "
                             "refusing to replace it");
  }
  if (exchange(tmp, target)) return;
  const fs::path backup = make_temp_dir(target, ".old-XXXXXX");
  // rename(2) replaces an empty directory, which is what mkdtemp just reserved.
  if (std::rename(target.c_str(), backup.c_str()) != 0) {
    const int err = errno;
    fs::remove(backup);
    sys_fail("cannot move aside", target, err);
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    std::rename(backup.c_str(), target.c_str());  // put the old report back
    sys_fail("cannot rename into", target, err);
  }
  std::error_code ec;
  fs::remove_all(backup, ec);  // the new report is in place; a leftover backup is harmless
}

}  // namespace

std::map<std::string, std::string> render_report_files(const RunRecord& r) {
  std::map<std::string, std::string> files;
  files["summary.md"] = to_summary_markdown(r);
  files["report.md"] = to_markdown(r);
  files["report.html"] = to_html(r);
  files["results.json"] = to_results_json(r);
  files["junit.xml"] = to_junit_xml(r);
  for (const auto& f : r.figures) files["figures/" + figure_file_name(f)] = to_svg(f);
  return files;
}

void write_report_dir(const RunRecord& r, const fs::path& out_dir,
                      const std::function<void(const fs::path&)>& finish) {
  // Render before touching the disk: a record the writers reject writes nothing.
  const auto files = render_report_files(r);

  fs::path target = out_dir.lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/" → "out"
  const std::string leaf = target.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw std::invalid_argument("report: output directory '" + out_dir.string() +
                                "' must name a directory (not '.', '..' or '/')");
  }
  fs::path parent = target.parent_path();
  if (parent.empty()) parent = ".";
  fs::create_directories(parent);

  const fs::path tmp = make_temp_dir(target, ".tmp-XXXXXX");
  try {
    fs::permissions(tmp, fs::perms(0755));  // mkdtemp makes it private (0700)
    fs::create_directory(tmp / "figures");
    for (const auto& [name, content] : files) write_synced(tmp / name, content);
    if (finish) {
      finish(tmp);
      // What finish added (report.pdf) is as durable as the rest before the rename.
      for (const auto& e : fs::directory_iterator(tmp)) {
        if (e.is_regular_file() && !files.contains(e.path().filename().string()))
          fsync_file(e.path());
      }
    }
    fsync_dir(tmp / "figures");
    fsync_dir(tmp);
    publish(tmp, target);
    fsync_dir(parent);  // make the rename itself durable
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);  // the previous report, swapped out; harmless if it lingers
}

}  // namespace dpcheck::reports
