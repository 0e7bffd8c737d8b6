// Opens report.html in headless Chromium (Debian's `chromium`): the figures and tables must
// reach the rendered DOM, the page must paint, and the console must stay silent (a blocked
// resource or a CSP violation would log there). Skipped, not passed, without chromium.
//
// DPCHECK_REPORT_SCREENSHOT=<file.png> keeps a copy of the screenshot for review.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/report_dir.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// A fresh profile each time: a shared one would carry state between runs.
std::string chromium(const fs::path& profile, const std::string& args) {
  return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
         "--no-first-run --disable-background-networking --disable-component-update "
         "--disable-sync --enable-logging=stderr --v=0 --user-data-dir=" +
         testing::shell_quote(profile.string()) + " " + args;
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

class Chromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_program("chromium")) {
      GTEST_SKIP() << "chromium not installed (apt-get install chromium) — NOT checked";
    }
    write_report_dir(testing::fixture_record(), dir.path() / "report");
    url = "file://" + (dir.path() / "report" / "report.html").string();
  }
  testing::TempDir dir;
  std::string url;
};

TEST_F(Chromium, FiguresAndTablesReachTheDomWithoutConsoleErrors) {
  const auto dom_file = dir.path() / "dom.html", log_file = dir.path() / "log.txt";
  const int rc = std::system(
      (chromium(dir.path() / "profile-dom", "--dump-dom ") + testing::shell_quote(url) + " >" +
       testing::shell_quote(dom_file.string()) + " 2>" + testing::shell_quote(log_file.string()))
          .c_str());
  ASSERT_EQ(rc, 0) << testing::read_file(log_file);
  const std::string dom = testing::read_file(dom_file);
  const std::string log = testing::read_file(log_file);
  const auto r = testing::fixture_record();
  EXPECT_EQ(count(dom, "<svg "), r.figures.size());
  EXPECT_GE(count(dom, "<polyline "), 6u);  // the curves, not just empty frames
  EXPECT_GE(count(dom, "<table>"), 10u);
  EXPECT_GE(count(dom, "<td"), 100u);
  EXPECT_EQ(count(dom, "<script"), 0u);
  EXPECT_EQ(log.find("CONSOLE"), std::string::npos) << log;
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_EQ(log.find("Content Security Policy"), std::string::npos) << log;
}

TEST_F(Chromium, PaintsANonEmptyScreenshot) {
  const auto png = dir.path() / "shot.png", log_file = dir.path() / "log.txt";
  const int rc = std::system((chromium(dir.path() / "profile-shot",
                                       "--hide-scrollbars --window-size=1200,3000 --screenshot=" +
                                           testing::shell_quote(png.string()) + " ") +
                              testing::shell_quote(url) + " >" +
                              testing::shell_quote(log_file.string()) + " 2>&1")
                                 .c_str());
  ASSERT_EQ(rc, 0) << testing::read_file(log_file);
  const std::string data = testing::read_file(png);
  ASSERT_GE(data.size(), 24u);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(be32(data, 16), 1200u);  // IHDR width
  EXPECT_EQ(be32(data, 20), 3000u);  // IHDR height
  // A blank 1200×3000 page compresses to a few kB; text, tables and curves do not.
  EXPECT_GT(data.size(), 100000u) << "screenshot looks blank";
  if (const char* keep = std::getenv("DPCHECK_REPORT_SCREENSHOT"))
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
}

}  // namespace
}  // namespace dpcheck::reports
