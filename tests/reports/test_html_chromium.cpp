// Opens report.html in headless Chromium (Debian's `chromium`): the figures and tables must
// reach the rendered DOM, the page must paint, and the console must stay silent (a blocked
// resource, a CSP violation or a script error would log there). Skipped, not passed,
// without chromium.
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

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// Console messages reach stderr as "...:INFO:CONSOLE(n)] "message", source: ..." lines.
bool console_output(const std::string& log) {
  return log.find(":CONSOLE") != std::string::npos || log.find("Uncaught") != std::string::npos;
}

class Chromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_program("chromium")) {
      GTEST_SKIP() << "chromium not installed (apt-get install chromium) — NOT checked";
    }
    write_report_dir(testing::fixture_record(), dir.path() / "report");
  }

  struct Run {
    int rc = -1;
    std::string out, log;
  };

  // A fresh profile per run: a shared one would carry state between runs.
  Run chromium(const std::string& name, const std::string& args, const fs::path& page) {
    const auto out = dir.path() / (name + ".out"), log = dir.path() / (name + ".log");
    const std::string cmd =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--no-first-run --disable-background-networking --disable-component-update "
        "--disable-sync --enable-logging=stderr --v=0 --user-data-dir=" +
        testing::shell_quote((dir.path() / ("profile-" + name)).string()) + " " + args + " " +
        testing::shell_quote("file://" + page.string()) + " >" +
        testing::shell_quote(out.string()) + " 2>" + testing::shell_quote(log.string());
    Run r;
    r.rc = std::system(cmd.c_str());
    r.out = testing::read_file(out);
    r.log = testing::read_file(log);
    return r;
  }

  fs::path report() const { return dir.path() / "report" / "report.html"; }
  testing::TempDir dir;
};

TEST_F(Chromium, FiguresAndTablesReachTheDomWithoutConsoleErrors) {
  const Run r = chromium("dom", "--dump-dom", report());
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(count(r.out, "<svg "), testing::fixture_record().figures.size());
  EXPECT_GE(count(r.out, "<polyline "), 6u);  // the curves, not just empty frames
  EXPECT_GE(count(r.out, "<table>"), 10u);
  EXPECT_GE(count(r.out, "<td"), 100u);
  EXPECT_EQ(count(r.out, "<script"), 0u);
  EXPECT_FALSE(console_output(r.log)) << r.log;
}

TEST_F(Chromium, TheConsoleCheckSeesAScriptError) {
  // The negative control: without it a silent console could mean a blind check.
  const auto page = dir.path() / "broken.html";
  std::ofstream(page) << "<!DOCTYPE html><html><body><script>undefinedFn()</script></body></html>";
  const Run r = chromium("broken", "--dump-dom", page);
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_TRUE(console_output(r.log)) << r.log;
}

TEST_F(Chromium, PaintsANonEmptyScreenshot) {
  const auto png = dir.path() / "shot.png";
  const Run r = chromium("shot",
                         "--hide-scrollbars --window-size=1200,3000 --screenshot=" +
                             testing::shell_quote(png.string()),
                         report());
  ASSERT_EQ(r.rc, 0) << r.log;
  const std::string data = testing::read_file(png);
  ASSERT_GE(data.size(), 24u);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(be32(data, 16), 1200u);  // IHDR width
  EXPECT_EQ(be32(data, 20), 3000u);  // IHDR height
  // A blank 1200×3000 page compresses to a few kB; text, tables and curves do not.
  EXPECT_GT(data.size(), 100000u) << "screenshot looks blank";
  if (const char* keep = std::getenv("DPCHECK_REPORT_SCREENSHOT")) {
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
  }
}

}  // namespace
}  // namespace dpcheck::reports
