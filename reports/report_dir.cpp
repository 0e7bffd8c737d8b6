#include "reports/report_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "reports/json_writer.hpp"
#include "reports/junit_writer.hpp"
#include "reports/report_text.hpp"
#include "reports/svg_writer.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;

const std::set<std::string> kTopLevel = {"summary.md", "report.md",  "report.html", "results.json",
                                         "junit.xml",  "report.pdf", "figures"};

[[noreturn]] void fail_errno(const char* who, const std::string& what, const fs::path& p, int err) {
  throw std::runtime_error(who + what + " '" + p.string() + "': " + std::strerror(err));
}

[[noreturn]] void sys_fail(const std::string& what, const fs::path& p, int err = errno) {
  fail_errno("report: ", what, p, err);
}

// The temporaries this process has made and not yet published or removed, for
// remove_temporaries().
std::mutex& pending_mutex() {
  static std::mutex m;
  return m;
}
std::vector<fs::path>& pending() {
  static std::vector<fs::path> v;
  return v;
}
void track(const fs::path& p) {
  const std::lock_guard lock(pending_mutex());
  pending().push_back(p);
}
void untrack(const fs::path& p) {
  const std::lock_guard lock(pending_mutex());
  std::erase(pending(), p);
}
void remove_tracked(const fs::path& p) noexcept {
  if (p.empty()) return;
  std::error_code ec;
  fs::remove_all(p, ec);
  untrack(p);
}

// "NAME.tmp-PID-XXXXXX": the pid says whose it is, so that the next run can tell a killed
// run's leftover from a live run's work in progress.
std::string temp_template(const std::string& stem, const char* kind) {
  return stem + kind + std::to_string(::getpid()) + "-XXXXXX";
}

fs::path make_temp_dir(const fs::path& target, const char* kind) {
  std::string tmpl = temp_template(target.string(), kind);
  if (::mkdtemp(tmpl.data()) == nullptr) sys_fail("cannot create temporary directory", tmpl);
  track(tmpl);
  return tmpl;
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  void close(const fs::path& p) {
    const int rc = ::close(fd);
    fd = -1;
    if (rc != 0) sys_fail("cannot close", p);
  }
};

void write_all(int fd, const char* data, std::size_t size, const fs::path& p,
               const char* who = "report: ") {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail_errno(who, "cannot write", p, errno);
    done += static_cast<std::size_t>(n);
  }
}

void write_synced(const fs::path& p, const std::string& content) {
  Fd f{::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644)};
  if (f.fd < 0) sys_fail("cannot create", p);
  write_all(f.fd, content.data(), content.size(), p);
  // Data on disk before the rename publishes it; otherwise a power cut after the rename
  // could leave a complete-looking directory of empty files.
  if (::fsync(f.fd) != 0) sys_fail("cannot fsync", p);
  f.close(p);
}

void fsync_file(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) sys_fail("cannot open", p);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) sys_fail("cannot fsync", p, err);
}

void fsync_dir(const fs::path& p, const char* who = "report: ") {
  const int fd = ::open(p.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail_errno(who, "cannot open directory", p, errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) fail_errno(who, "cannot fsync directory", p, err);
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

// The checks publish() makes on an existing target, also made before any work.
void check_replaceable(const fs::path& target) {
  const auto st = fs::symlink_status(target);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) {
    throw std::runtime_error("report: '" + target.string() +
                             "' exists and is not a directory; refusing to replace it");
  }
  if (!replaceable(target)) {
    throw std::runtime_error("report: '" + target.string() +
                             "' exists and holds files that are not a dpcheck report; "
                             "refusing to replace it");
  }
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

// How publish() put the new report in place, so that unpublish() can undo it.
struct Published {
  enum class How { renamed, exchanged, moved_aside } how;
  fs::path backup;  ///< moved_aside: where the old report is
};

// Moves the finished temporary directory to target; afterwards `tmp` holds the old report
// (or nothing) and may be deleted.
Published publish(const fs::path& tmp, const fs::path& target) {
  if (!fs::exists(fs::symlink_status(target))) {
    if (std::rename(tmp.c_str(), target.c_str()) != 0) sys_fail("cannot rename into", target);
    return {Published::How::renamed, {}};
  }
  check_replaceable(target);
  if (exchange(tmp, target)) return {Published::How::exchanged, {}};
  const fs::path backup = make_temp_dir(target, ".old-");
  // rename(2) replaces an empty directory, which is what mkdtemp just reserved.
  if (std::rename(target.c_str(), backup.c_str()) != 0) {
    const int err = errno;
    remove_tracked(backup);
    sys_fail("cannot move aside", target, err);
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    std::rename(backup.c_str(), target.c_str());  // put the old report back
    untrack(backup);
    sys_fail("cannot rename into", target, err);
  }
  return {Published::How::moved_aside, backup};
}

// Puts back what publish() replaced: the new report goes back to `tmp` (to be deleted).
void unpublish(const Published& p, const fs::path& tmp, const fs::path& target) {
  if (p.how == Published::How::exchanged) {
    if (!exchange(tmp, target)) sys_fail("cannot exchange back", target, EINVAL);
    return;
  }
  if (std::rename(target.c_str(), tmp.c_str()) != 0) sys_fail("cannot move back", target);
  if (p.how == Published::How::moved_aside) {
    if (std::rename(p.backup.c_str(), target.c_str()) != 0) sys_fail("cannot put back", target);
    untrack(p.backup);
  }
}

// "out/" → "out"; '.', '..' and '/' are refused.
fs::path report_target(const fs::path& out_dir) {
  fs::path target = out_dir.lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  const std::string leaf = target.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw std::invalid_argument("report: output directory '" + out_dir.string() +
                                "' must name a directory (not '.', '..' or '/')");
  }
  return target;
}

fs::path parent_of(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// Creates dir and its missing parents; returns the ones it created, outermost first. On
// failure what it created is removed again.
std::vector<fs::path> create_missing(const fs::path& dir) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec));
       p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  try {
    fs::create_directories(dir);
  } catch (...) {
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) fs::remove(*it, ec);
    throw;
  }
  return missing;
}

// Tries to create a directory where `path` would be created (in its nearest existing
// ancestor) and removes it again: what access(2) does not see (a read-only mount seen by
// root, an immutable directory, /proc) is found before the run instead of after it.
void probe_create(const fs::path& path) {
  std::error_code ec;
  fs::path below = path;
  fs::path at = parent_of(path);
  while (!fs::exists(fs::symlink_status(at, ec)) && at != below) {
    below = at;
    at = parent_of(at);
  }
  if (!fs::is_directory(at, ec))
    throw std::runtime_error("report: '" + at.string() + "' is not a directory");
  std::string tmpl = temp_template((at / below.filename()).string(), ".tmp-");
  if (::mkdtemp(tmpl.data()) == nullptr) sys_fail("cannot create a directory in", at);
  ::rmdir(tmpl.c_str());
}

// What remove_stale_temporaries() removes: "PREFIX" + pid + "-" + 6 characters, the pid of
// a process that is gone.
bool stale(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() + 7 || name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == 0 || dash > 9 || dash == std::string::npos || rest.size() != dash + 7 ||
      rest.find_first_not_of("0123456789") != dash)
    return false;
  const pid_t pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
  return pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

mode_t current_umask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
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
                      const std::function<void(const fs::path&)>& finish,
                      const std::function<void()>& commit) {
  // Render before touching the disk: a record the writers reject writes nothing.
  const auto files = render_report_files(r);
  const fs::path target = report_target(out_dir);
  const fs::path parent = parent_of(target);

  // Removes, on every way out, the temporary directory (after a publish: the old report)
  // and, unless the report was published, the parent directories made for it.
  struct Guard {
    std::vector<fs::path> created;
    fs::path tmp;
    bool published = false;
    ~Guard() {
      remove_tracked(tmp);
      if (published) return;
      std::error_code ec;
      for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
    }
  } guard{create_missing(parent), {}};
  guard.tmp = make_temp_dir(target, ".tmp-");
  const fs::path& tmp = guard.tmp;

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
  const Published pub = publish(tmp, target);
  try {
    fsync_dir(parent);  // make the rename itself durable
    if (commit) commit();
  } catch (const std::exception& e) {
    try {
      unpublish(pub, tmp, target);
    } catch (const std::exception& u) {
      guard.published = true;
      throw std::runtime_error(std::string(e.what()) +
                               "; and the new report could not be taken back: " + u.what());
    }
    throw;
  }
  guard.published = true;
  if (pub.how == Published::How::moved_aside) remove_tracked(pub.backup);
  try {
    remove_stale_temporaries(target);
  } catch (const std::exception&) {
    // A leftover that cannot be removed now is tried again by the next report.
  }
}

void write_file_durably(const fs::path& file, const std::string& text) {
  const fs::path staged = file.string() + ".partial";
  const fs::path dir = parent_of(file);
  try {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) fail_errno("", "cannot create directory", dir, ec.value());
    track(staged);
    Fd f{::open(staged.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (f.fd < 0) fail_errno("", "cannot create", staged, errno);
    write_all(f.fd, text.data(), text.size(), staged, "");
    // Data on disk before the rename publishes it, as for the report directory's files.
    if (::fsync(f.fd) != 0) fail_errno("", "cannot write", staged, errno);
    const int rc = ::close(f.fd);
    f.fd = -1;
    if (rc != 0) fail_errno("", "cannot write", staged, errno);
    if (::rename(staged.c_str(), file.c_str()) != 0)
      fail_errno("", "cannot rename to " + file.filename().string() + ":", staged, errno);
  } catch (...) {
    remove_tracked(staged);
    throw;
  }
  untrack(staged);
  fsync_dir(dir, "");  // make the rename itself durable
}

void check_report_target(const fs::path& out_dir) {
  const fs::path target = report_target(out_dir);
  check_replaceable(target);
  probe_create(target);
}

void check_directory_target(const fs::path& dir) {
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  fs::path d = dir.lexically_normal();
  if (!d.has_filename()) d = d.parent_path();
  if (!fs::exists(st)) return probe_create(d);
  if (!fs::is_directory(st))
    throw std::runtime_error("report: '" + dir.string() + "' exists and is not a directory");
  probe_create(dir / "shard");
}

StagedAppend::StagedAppend(const fs::path& file, const std::string& separator,
                           const std::string& text)
    : target_(fs::is_symlink(fs::symlink_status(file)) ? fs::weakly_canonical(file) : file) {
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode))
    throw std::runtime_error("'" + file.string() + "' is a directory");
  if (exists && !S_ISREG(st.st_mode)) {
    text_ = text;  // a device or a FIFO: appended in place by commit()
    return;
  }
  std::string tmpl =
      temp_template((parent_of(target_) / ("." + target_.filename().string())).string(), ".tmp-");
  Fd out{::mkostemp(tmpl.data(), O_CLOEXEC)};
  if (out.fd < 0) fail_errno("", "cannot create a file beside", file, errno);
  staged_ = tmpl;
  track(staged_);
  try {
    const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
    if (::fchmod(out.fd, mode) != 0) fail_errno("", "cannot set the mode for", file, errno);
    if (exists && ::geteuid() == 0 && ::fchown(out.fd, st.st_uid, st.st_gid) != 0) {
      // Then owned by root: the content is what matters, and it is whole.
    }
    std::size_t copied = 0;
    if (exists) {
      Fd in{::open(target_.c_str(), O_RDONLY | O_CLOEXEC)};
      if (in.fd < 0) fail_errno("", "cannot read", target_, errno);
      std::vector<char> buf(1 << 16);
      for (;;) {
        const ssize_t n = ::read(in.fd, buf.data(), buf.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail_errno("", "cannot read", target_, errno);
        if (n == 0) break;
        write_all(out.fd, buf.data(), static_cast<std::size_t>(n), file, "");
        copied += static_cast<std::size_t>(n);
      }
    }
    text_ = (copied > 0 ? separator : std::string()) + text;  // for a mount point, see commit()
    write_all(out.fd, text_.data(), text_.size(), file, "");
    if (::fsync(out.fd) != 0) fail_errno("", "cannot fsync", file, errno);
    if (::close(out.fd) != 0) {
      out.fd = -1;
      fail_errno("", "cannot write", file, errno);
    }
    out.fd = -1;
  } catch (...) {
    remove_tracked(staged_);
    staged_.clear();
    throw;
  }
}

StagedAppend::~StagedAppend() {
  if (!committed_) remove_tracked(staged_);
}

void StagedAppend::commit() {
  if (committed_) return;
  if (staged_.empty()) {
    Fd f{::open(target_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOCTTY)};
    if (f.fd < 0) fail_errno("", "cannot open", target_, errno);
    write_all(f.fd, text_.data(), text_.size(), target_, "");
    const int rc = ::close(f.fd);
    f.fd = -1;
    if (rc != 0) fail_errno("", "cannot close", target_, errno);
    committed_ = true;
    return;
  }
  if (std::rename(staged_.c_str(), target_.c_str()) != 0) {
    if (errno != EBUSY) fail_errno("", "cannot rename over", target_, errno);
    // A mount point (a file bind-mounted into a container) cannot be renamed over: append
    // in place, and cut what was written off again if the write fails.
    Fd f{::open(target_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)};
    struct stat st {};
    if (f.fd < 0 || ::fstat(f.fd, &st) != 0) fail_errno("", "cannot open", target_, errno);
    try {
      write_all(f.fd, text_.data(), text_.size(), target_, "");
      if (::fsync(f.fd) != 0) fail_errno("", "cannot write", target_, errno);
    } catch (...) {
      if (::ftruncate(f.fd, st.st_size) != 0) {
        // Nothing more can be done; the error thrown names the file.
      }
      throw;
    }
    remove_tracked(staged_);
  }
  untrack(staged_);
  committed_ = true;
  // Best effort from here: the file is whole either way.
  try {
    fsync_dir(parent_of(target_));
    remove_stale_temporaries(target_);
  } catch (const std::exception&) {
  }
}

std::size_t remove_temporaries() noexcept {
  std::vector<fs::path> all;
  {
    const std::lock_guard lock(pending_mutex());
    all.swap(pending());
  }
  std::error_code ec;
  for (const auto& p : all) fs::remove_all(p, ec);
  return all.size();
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& target) {
  fs::path t = target.lexically_normal();
  if (!t.has_filename()) t = t.parent_path();
  const std::string leaf = t.filename().string();
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent_of(t), ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_symlink(ec)) continue;
    const bool dir = (stale(name, leaf + ".tmp-") || stale(name, leaf + ".old-")) &&
                     e.is_directory(ec) && replaceable(e.path());
    const bool file = stale(name, "." + leaf + ".tmp-") && e.is_regular_file(ec);
    if (dir || file) found.push_back(e.path());
  }
  for (const auto& p : found) fs::remove_all(p, ec);
  return found;
}

}  // namespace dpcheck::reports
