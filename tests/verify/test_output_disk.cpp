// What `dpcheck verify` and `dpcheck merge` leave on disk when they exit 2 (issue 18): an
// unusable --out or --summary-to is refused before any work, and a summary that cannot be
// written (a full disk, a device) leaves the report directory and the summary file as they
// were.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "tests/verify/whole_run.hpp"

namespace output_disk {

namespace fs = std::filesystem;
using dpcheck::testing_support::CliOutput;
using dpcheck::testing_support::run_dpcheck;
using dpcheck::testing_support::Scratch;
using dpcheck::testing_support::slurp;

// `dpcheck ARGS...` without -q, with file descriptor 2 sent to a file: the progress goes
// to std::cerr, not to the run's error stream, and as that file is not a terminal each
// compute step would print a line there. Those lines are appended to err, so one line on err
// and none on stdout is a refusal before any work.
CliOutput loud(const std::vector<std::string>& args) {
  std::string name = (fs::temp_directory_path() / "dpcheck-fd2-XXXXXX").string();
  const int fd = ::mkstemp(name.data());
  std::cerr.flush();
  const int saved = ::dup(2);
  ::dup2(fd, 2);
  CliOutput r = run_dpcheck(args);
  std::cerr.flush();
  ::dup2(saved, 2);
  ::close(saved);
  ::close(fd);
  r.err += slurp(name);
  fs::remove(name);
  return r;
}

CliOutput verify_loud(std::vector<std::string> extra) {
  extra.insert(extra.begin(), {"verify", "--cases", "40"});
  return loud(extra);
}

::testing::AssertionResult refused_before_work(const CliOutput& r, const std::string& mentions) {
  if (r.status != 2) return ::testing::AssertionFailure() << "status " << r.status << ": " << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout: " << r.out;
  if (std::count(r.err.begin(), r.err.end(), '\n') != 1 || r.err.back() != '\n')
    return ::testing::AssertionFailure() << "stderr is not one line: " << r.err;
  if (r.err.find(mentions) == std::string::npos)
    return ::testing::AssertionFailure()
           << "stderr does not mention '" << mentions << "': " << r.err;
  return ::testing::AssertionSuccess();
}

// Every file under dir (and dir's own entries), path → content.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    t[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
  return t;
}

// A previous report, as far as write_report_dir can tell.
void previous_report(const fs::path& out) {
  fs::create_directories(out / "figures");
  std::ofstream(out / "results.json") << "{\"previous\": true}\n";
  std::ofstream(out / "summary.md") << "# previous\n";
}

TEST(OutputDisk, AnUnusableOutIsRefusedBeforeAnyWork) {
  const Scratch s("output-disk");
  std::ofstream(s.dir / "file") << "a file";
  fs::create_directories(s.dir / "home");
  std::ofstream(s.dir / "home" / "precious.txt") << "keep me";
  const auto before = tree(s.dir);
  // Not a place for a file either: a file, under a file, where no directory can be created
  // even by root (who passes every permission check).
  std::vector<std::string> no_place{(s.dir / "file").string(), (s.dir / "file" / "out").string(),
                                    (s.dir / "file" / "deeper" / "out").string()};
  if (fs::is_directory("/proc/self")) no_place.push_back("/proc/dpcheck-out");
  for (const auto& out : no_place) {
    EXPECT_TRUE(refused_before_work(verify_loud({"--shard", "0/2", "--out", out}), "--out: " + out))
        << out;
  }
  // Not a report's place: also the root and a directory that holds something else.
  no_place.push_back("/");
  no_place.push_back((s.dir / "home").string());
  for (const auto& out : no_place) {
    EXPECT_TRUE(refused_before_work(verify_loud({"--out", out}), "--out: " + out)) << out;
    const CliOutput m = loud({"merge", (s.dir / "no-shards").string(), "--out", out});
    EXPECT_TRUE(refused_before_work(m, "--out: " + out)) << out;
  }
  EXPECT_EQ(tree(s.dir), before);
}

TEST(OutputDisk, AReadOnlyOutIsRefusedBeforeAnyWork) {
  const Scratch s("output-disk");
  const fs::path ro = s.dir / "ro";
  fs::create_directories(ro);
  if (::geteuid() != 0) {
    fs::permissions(ro, fs::perms(0555));
  } else if (::mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0) {
    GTEST_SKIP() << "root, and no read-only tmpfs could be mounted: a read-only --out NOT "
                    "checked (root ignores permission bits)";
  }
  const CliOutput r = verify_loud({"--out", (ro / "out").string()});
  const CliOutput shard = verify_loud({"--shard", "1/2", "--out", (ro / "shards").string()});
  if (::geteuid() == 0) ::umount(ro.c_str());
  fs::permissions(ro, fs::perms(0755));
  EXPECT_TRUE(refused_before_work(r, "--out"));
  EXPECT_TRUE(refused_before_work(shard, "--out"));
  EXPECT_TRUE(fs::is_empty(ro));
}

TEST(OutputDisk, ASummaryInsideOutIsRefused) {
  const Scratch s("output-disk");
  const fs::path out = s.dir / "out";
  previous_report(out);
  fs::create_directory_symlink(out, s.dir / "link");
  fs::create_symlink(out / "results.json", s.dir / "step.md");
  const auto before = tree(s.dir);
  for (const fs::path& summary : {out / "results.json", out / "new.md", out / "figures" / "x.md",
                                  s.dir / "link" / "results.json", s.dir / "step.md",
                                  s.dir / "." / "out" / ".." / "out" / "summary.md"}) {
    const CliOutput r = verify_loud({"--summary-to", summary.string(), "--out", out.string()});
    EXPECT_TRUE(refused_before_work(r, "--summary-to: '" + summary.string() + "' is inside"))
        << summary;
    const CliOutput m = loud({"merge", (s.dir / "no-shards").string(), "--summary-to",
                              summary.string(), "--out", out.string()});
    EXPECT_TRUE(refused_before_work(m, "is inside")) << summary;
  }
  EXPECT_EQ(tree(s.dir), before);
}

TEST(OutputDisk, ASummaryToADeviceThatFailsLeavesThePreviousReport) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full: NOT checked";
  const Scratch s("output-disk");
  previous_report(s.dir / "out");
  const auto before = tree(s.dir);
  const CliOutput r = dpcheck::testing_support::run_verify(
      {"--summary-to", "/dev/full", "--out", (s.dir / "out").string()}, "10");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "dpcheck verify: --summary-to: cannot write '/dev/full': No space left on device; "
            "nothing written, the report directory left as it was\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(tree(s.dir), before);
}

// A full disk for the summary file, the report itself fitting: RLIMIT_FSIZE fails the write
// of any file past the limit with EFBIG, as a full disk fails it with ENOSPC, and needs no
// privilege. The summary file already holds more than the limit allows after the append; the
// report's files are far smaller.
TEST(OutputDisk, ASummaryThatDoesNotFitChangesNothing) {
  const Scratch s("output-disk");
  previous_report(s.dir / "out");
  const fs::path step = s.dir / "step.md";
  const std::size_t limit = 8u << 20;
  std::ofstream(step) << std::string(limit - 100, 'x') << "\n";
  const auto before = tree(s.dir);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit low = saved;
  low.rlim_cur = limit;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &low), 0);
  const CliOutput r = dpcheck::testing_support::run_verify(
      {"--summary-to", step.string(), "--out", (s.dir / "out").string()}, "10");
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("dpcheck verify: --summary-to: cannot write"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("File too large; nothing written, the report directory left as it was\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(tree(s.dir), before);
}

}  // namespace output_disk
