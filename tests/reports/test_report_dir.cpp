// write_report_dir: every file, byte-identical across runs, atomic replacement of a previous
// report, and nothing written or destroyed when it fails.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/report_dir.hpp"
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

}  // namespace
}  // namespace dpcheck::reports
