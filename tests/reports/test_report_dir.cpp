// write_report_dir: every file, byte-identical across runs, atomic replacement of a previous
// report, and nothing written or destroyed when it fails.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/report_dir.hpp"
#include "reports/report_text.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> read_tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file())
      out[fs::relative(e.path(), dir).string()] = testing::read_file(e.path());
  }
  return out;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReportDir, WritesEveryFile) {
  testing::TempDir tmp;
  const auto r = testing::fixture_record();
  write_report_dir(r, tmp.path() / "out");
  const auto tree = read_tree(tmp.path() / "out");
  EXPECT_EQ(tree, render_report_files(r));
  for (const char* f : {"report.md", "report.html", "results.json", "junit.xml",
                        "figures/figure-1.svg", "figures/figure-2.svg", "figures/figure-3.svg"}) {
    EXPECT_TRUE(tree.contains(f)) << f;
  }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});  // no temporary left behind
}

TEST(ReportDir, TwoRunsAreByteIdentical) {
  testing::TempDir tmp;
  write_report_dir(testing::fixture_record(), tmp.path() / "a");
  write_report_dir(testing::fixture_record(), tmp.path() / "b");
  EXPECT_EQ(read_tree(tmp.path() / "a"), read_tree(tmp.path() / "b"));
}

TEST(ReportDir, ReplacesAPreviousReportWhole) {
  testing::TempDir tmp;
  auto r = testing::fixture_record();
  write_report_dir(r, tmp.path() / "out");
  r.case_name = "second run";
  r.figures.pop_back();  // a stale figure-3.svg must not survive into the new report
  write_report_dir(r, tmp.path() / "out/");
  EXPECT_EQ(read_tree(tmp.path() / "out"), render_report_files(r));
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
}

TEST(ReportDir, CreatesParentsAndAcceptsAnEmptyDirectory) {
  testing::TempDir tmp;
  fs::create_directories(tmp.path() / "empty");
  write_report_dir(testing::fixture_record(), tmp.path() / "empty");
  write_report_dir(testing::fixture_record(), tmp.path() / "deep/er/out");
  EXPECT_TRUE(fs::exists(tmp.path() / "empty/results.json"));
  EXPECT_TRUE(fs::exists(tmp.path() / "deep/er/out/results.json"));
}

TEST(ReportDir, RefusesToReplaceSomethingThatIsNotAReport) {
  testing::TempDir tmp;
  const auto dir = tmp.path() / "home";
  fs::create_directories(dir);
  std::ofstream(dir / "precious.txt") << "keep me";
  EXPECT_THROW(write_report_dir(testing::fixture_record(), dir), std::runtime_error);
  EXPECT_EQ(testing::read_file(dir / "precious.txt"), "keep me");
  std::ofstream(tmp.path() / "file") << "a file";
  EXPECT_THROW(write_report_dir(testing::fixture_record(), tmp.path() / "file"),
               std::runtime_error);
  EXPECT_EQ(testing::read_file(tmp.path() / "file"), "a file");
  // Both failures happened after the temporary report was built: it was removed.
  EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"file", "home"}));
}

TEST(ReportDir, ARejectedRecordWritesNothingAndKeepsTheOldReport) {
  testing::TempDir tmp;
  write_report_dir(testing::fixture_record(), tmp.path() / "out");
  const auto before = read_tree(tmp.path() / "out");
  auto bad = testing::fixture_record();
  bad.figures[0].series[0].points[0].second = -1;  // on a log y axis
  EXPECT_THROW(write_report_dir(bad, tmp.path() / "out"), std::invalid_argument);
  EXPECT_EQ(read_tree(tmp.path() / "out"), before);
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
}

TEST(ReportDir, RejectsDotAndRoot) {
  EXPECT_THROW(write_report_dir(testing::fixture_record(), "."), std::invalid_argument);
  EXPECT_THROW(write_report_dir(testing::fixture_record(), "/"), std::invalid_argument);
}

// The pid of a process that has exited and been reaped: no process has it now.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(ReportDir, TheTemporaryIsNamedForItsProcess) {
  testing::TempDir tmp;
  std::string seen;
  write_report_dir(testing::fixture_record(), tmp.path() / "out",
                   [&](const fs::path& t) { seen = t.filename().string(); });
  const std::string prefix = "out.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_EQ(seen.rfind(prefix, 0), 0u) << seen;
  EXPECT_EQ(seen.size(), prefix.size() + 6) << seen;
}

TEST(ReportDir, TheNextReportRemovesWhatKilledRunsLeft) {
  testing::TempDir tmp;
  const std::string dead = std::to_string(dead_pid());
  const std::string live = std::to_string(::getppid());
  auto report_files = [&](const std::string& name) {
    fs::create_directories(tmp.path() / name / "figures");
    std::ofstream(tmp.path() / name / "results.json") << "{\"cut sho";
    std::ofstream(tmp.path() / name / "figures" / "figure-1.svg") << "<svg";
  };
  report_files("out.tmp-" + dead + "-aB3dE9");  // killed while writing
  report_files("out.old-" + dead + "-x0Y1z2");  // killed between the two renames
  std::ofstream(tmp.path() / (".out.tmp-" + dead + "-Qq7Rr8")) << "# a staged summary";
  // Left alone: a live process's, one that holds something else, other name forms.
  report_files("out.tmp-" + live + "-aB3dE9");
  fs::create_directories(tmp.path() / ("out.tmp-" + dead + "-keepme"));
  std::ofstream(tmp.path() / ("out.tmp-" + dead + "-keepme") / "precious.txt") << "mine";
  report_files("out.tmp-aB3dE9");
  report_files("other.tmp-" + dead + "-aB3dE9");
  write_report_dir(testing::fixture_record(), tmp.path() / "out");
  std::vector<std::string> kept{"other.tmp-" + dead + "-aB3dE9", "out",
                                "out.tmp-" + dead + "-keepme", "out.tmp-" + live + "-aB3dE9",
                                "out.tmp-aB3dE9"};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(entries(tmp.path()), kept);
}

TEST(ReportDir, AFailedCommitPutsThePreviousReportBack) {
  testing::TempDir tmp;
  write_report_dir(testing::fixture_record(), tmp.path() / "out");
  const auto before = read_tree(tmp.path() / "out");
  auto r = testing::fixture_record();
  r.case_name = "second run";
  bool ran = false;
  EXPECT_THROW(write_report_dir(r, tmp.path() / "out", {},
                                [&] {
                                  ran = true;
                                  EXPECT_NE(read_tree(tmp.path() / "out"), before);
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_TRUE(ran);
  EXPECT_EQ(read_tree(tmp.path() / "out"), before);
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
  // Where there was no report, there is none again, and the parents made for it are gone.
  EXPECT_THROW(write_report_dir(r, tmp.path() / "new/er/out", {},
                                [] { throw std::runtime_error("disk full"); }),
               std::runtime_error);
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"out"});
}

TEST(ReportDir, AFailedWriteRemovesTheParentsItCreated) {
  testing::TempDir tmp;
  EXPECT_THROW(write_report_dir(testing::fixture_record(), tmp.path() / "deep/er/out",
                                [](const fs::path&) { throw std::runtime_error("no chromium"); }),
               std::runtime_error);
  EXPECT_TRUE(entries(tmp.path()).empty());
}

TEST(ReportDir, TheTargetIsCheckedBeforeAnyWork) {
  testing::TempDir tmp;
  write_report_dir(testing::fixture_record(), tmp.path() / "report");
  fs::create_directories(tmp.path() / "empty");
  fs::create_directories(tmp.path() / "home");
  std::ofstream(tmp.path() / "home" / "precious.txt") << "keep me";
  std::ofstream(tmp.path() / "file") << "a file";
  fs::create_directory_symlink(tmp.path() / "report", tmp.path() / "link");
  const auto before = entries(tmp.path());
  for (const char* ok : {"report", "empty", "new", "new/deeper/still"})
    EXPECT_NO_THROW(check_report_target(tmp.path() / ok)) << ok;
  for (const char* bad : {"file", "home", "link", "file/out", "file/deeper/out"})
    EXPECT_ANY_THROW(check_report_target(tmp.path() / bad)) << bad;
  EXPECT_THROW(check_report_target("/"), std::invalid_argument);
  EXPECT_THROW(check_report_target(".."), std::invalid_argument);
  // Root passes every permission check; /proc takes no directory even from root.
  if (fs::is_directory("/proc/self")) {
    EXPECT_ANY_THROW(check_report_target("/proc/dpcheck-out"));
    EXPECT_ANY_THROW(check_directory_target("/proc/dpcheck-out"));
  }
  EXPECT_NO_THROW(check_directory_target(tmp.path() / "home"));
  EXPECT_NO_THROW(check_directory_target(tmp.path() / "new/shards"));
  EXPECT_ANY_THROW(check_directory_target(tmp.path() / "file"));
  EXPECT_ANY_THROW(check_directory_target(tmp.path() / "file/shards"));
  EXPECT_EQ(entries(tmp.path()), before);  // the probes are gone
}

TEST(StagedAppend, AppendsWholeOnCommitAndNothingWithout) {
  testing::TempDir tmp;
  const fs::path f = tmp.path() / "step.md";
  std::ofstream(f) << "# earlier";
  ::chmod(f.c_str(), 0640);
  {
    StagedAppend s(f, "\n", "# summary\n");
    EXPECT_EQ(testing::read_file(f), "# earlier");  // staged, not yet published
    EXPECT_EQ(entries(tmp.path()).size(), 2u);
  }
  EXPECT_EQ(testing::read_file(f), "# earlier");
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"step.md"});
  {
    StagedAppend s(f, "\n", "# summary\n");
    s.commit();
  }
  EXPECT_EQ(testing::read_file(f), "# earlier\n# summary\n");
  EXPECT_EQ(fs::status(f).permissions(), fs::perms(0640));
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"step.md"});
  // A missing file is created, without the separator; through a symlink the target is
  // replaced and the symlink kept.
  StagedAppend(tmp.path() / "new.md", "\n", "text").commit();
  EXPECT_EQ(testing::read_file(tmp.path() / "new.md"), "text");
  fs::create_symlink("step.md", tmp.path() / "link.md");
  StagedAppend(tmp.path() / "link.md", "\n", "more\n").commit();
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "link.md"));
  EXPECT_EQ(testing::read_file(f), "# earlier\n# summary\n\nmore\n");
  EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"link.md", "new.md", "step.md"}));
  EXPECT_THROW(StagedAppend(tmp.path(), "\n", "text"), std::runtime_error);
}

TEST(StagedAppend, ADeviceIsAppendedToOnCommitAndItsErrorThrownThere) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full: NOT checked";
  StagedAppend s("/dev/full", "\n", "text");
  EXPECT_THROW(s.commit(), std::runtime_error);
}

TEST(StagedAppend, AFileBindMountedAloneIsAppendedToInPlace) {
  testing::TempDir tmp;
  const fs::path host = tmp.path() / "host.md", seen = tmp.path() / "seen.md";
  std::ofstream(host) << "# earlier";
  std::ofstream(seen) << "";
  if (::mount(host.c_str(), seen.c_str(), nullptr, MS_BIND, nullptr) != 0)
    GTEST_SKIP() << "no bind mount permitted: the EBUSY fallback NOT checked";
  try {
    StagedAppend(seen, "\n", "# summary\n").commit();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  ::umount(seen.c_str());
  EXPECT_EQ(testing::read_file(host), "# earlier\n# summary\n");
  EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"host.md", "seen.md"}));
}

TEST(StagedAppend, RemoveTemporariesRemovesWhatIsStaged) {
  testing::TempDir tmp;
  StagedAppend s(tmp.path() / "step.md", "\n", "text");
  EXPECT_EQ(entries(tmp.path()).size(), 1u);
  EXPECT_GE(remove_temporaries(), 1u);
  EXPECT_TRUE(entries(tmp.path()).empty());
}

}  // namespace
}  // namespace dpcheck::reports
