// `dpcheck verify` as a person runs it: in a terminal, where stderr is a tty and the
// progress bar is drawn. Every other test redirects stderr, which draws plain lines, so
// only this one exercises the bar (it once crashed on a step that reported more units than
// it had announced). The real binary runs under a pseudo-terminal made with forkpty.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "verify/progress.hpp"

namespace {

namespace fs = std::filesystem;

struct TerminalRun {
  int status = -1;  // exit code, or -1 when it did not exit normally
  std::string screen;
};

TerminalRun run_in_terminal(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s{DPCHECK_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  winsize ws{};
  ws.ws_row = 24;
  ws.ws_col = 80;
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0) return {};
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  TerminalRun r;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) {
      r.screen.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;  // EIO once the child has closed the terminal
  }
  ::close(master);
  int wstatus = 0;
  ::waitpid(pid, &wstatus, 0);
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1;
  return r;
}

struct Dir {
  explicit Dir(const std::string& tag)
      : path(fs::temp_directory_path() /
             ("dpcheck-tty-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
  fs::path path;
};

// Every redraw of the bar fits one row of the 80-column terminal: a wrapped line would
// leave a row behind at each redraw.
void expect_rows_fit(const std::string& screen) {
  std::size_t longest = 0;
  for (std::size_t at = 0; at < screen.size();) {
    const std::size_t next = screen.find_first_of("\r\n", at);
    const std::size_t end = next == std::string::npos ? screen.size() : next;
    std::string row = screen.substr(at, end - at);
    if (row.rfind("\033[K", 0) == 0) row.erase(0, 3);
    const bool bar = row.size() > 31 && row[0] == '[' && row[31] == ']';
    if (bar) longest = std::max(longest, row.size());
    at = end + 1;
  }
  EXPECT_GT(longest, 0u) << "no bar row found";
  EXPECT_LT(longest, 80u) << "a progress row is wider than the terminal";
}

void expect_drawn_and_written(const TerminalRun& r, const fs::path& out) {
  expect_rows_fit(r.screen);
  EXPECT_EQ(r.status, 0) << r.screen.substr(r.screen.size() > 2000 ? r.screen.size() - 2000 : 0);
  EXPECT_NE(r.screen.find("\033[K["), std::string::npos) << "no progress bar was drawn";
  EXPECT_NE(r.screen.find("\r\033[K"), std::string::npos) << "the bar was not redrawn in place";
  EXPECT_EQ(r.screen.find("internal error"), std::string::npos) << r.screen;
  std::ifstream f(out / "results.json");
  ASSERT_TRUE(f) << "no results.json in " << out;
  const auto j = nlohmann::json::parse(f, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "results.json does not parse";
}

TEST(Terminal, DefaultConfigurationDrawsTheBarAndWritesTheReport) {
  Dir d("default");
  const auto r = run_in_terminal({"verify", "--cases", "40", "--out", (d.path / "r").string()});
  expect_drawn_and_written(r, d.path / "r");
}

// Step sizes other than the default's: an odd number of delta points (Figures 1-3 are
// drawn on that grid) and an odd number of Monte Carlo trials (enough that the candidate's
// 50 % rate through TNB_CL can be measured), so every sub-step has another count.
TEST(Terminal, OddStepCountsDrawTheBarAndWriteTheReport) {
  Dir d("odd");
  for (const int points : {7}) {
    const fs::path config = d.path / ("c" + std::to_string(points) + ".json");
    std::ofstream(config) << "{\"delta_points\": " << points
                          << ", \"simulation_pairs\": 30, \"system\": {\"trials\": 4007}}";
    const fs::path out = d.path / ("r" + std::to_string(points));
    const auto r = run_in_terminal(
        {"verify", "--cases", "40", "--config", config.string(), "--out", out.string()});
    expect_drawn_and_written(r, out);
  }
}

// The bar itself: a count past its total, a zero or negative total, and a negative count
// keep the fixed layout (30 cells between the brackets) and never throw.
TEST(Terminal, BarLineKeepsItsWidthForAnyCount) {
  using dpcheck::verify::Progress;
  for (const auto& [done, total] : std::vector<std::pair<int, int>>{
           {0, 63}, {31, 63}, {63, 63}, {66, 63}, {1000, 1}, {-1, 5}, {3, 0}, {0, -4}}) {
    const std::string line = Progress::bar_line("figures", done, total, "figure 3");
    const auto open = line.find('['), close = line.find(']');
    ASSERT_NE(open, std::string::npos) << line;
    ASSERT_NE(close, std::string::npos) << line;
    EXPECT_EQ(close - open - 1, 30u) << done << "/" << total << ": " << line;
  }
  EXPECT_NE(Progress::bar_line("s", 66, 63, "").find("[##############################]"),
            std::string::npos);
}

// Issue 22, item 5: the bar and the lines carry the step's own elapsed time and, once a unit
// is done, the time left at the rate so far.
TEST(Terminal, ProgressShowsElapsedAndTimeLeft) {
  using dpcheck::verify::Progress;
  EXPECT_EQ(Progress::timing(0, 40, 12.2), "12 s");
  EXPECT_EQ(Progress::timing(10, 40, 12), "12 s, ~36 s left");
  EXPECT_EQ(Progress::timing(40, 40, 48), "48 s");
  EXPECT_EQ(Progress::timing(3, 4, -1), "");
  EXPECT_NE(Progress::bar_line("units", 10, 40, "P-X", 12).find("10/40 (12 s, ~36 s left) units"),
            std::string::npos);
}

// Off a terminal nothing is printed unless asked: a CI log gets the lines with --progress.
TEST(Terminal, OffATerminalProgressIsSilentUnlessAsked) {
  using dpcheck::verify::Progress;
  if (::isatty(STDERR_FILENO)) GTEST_SKIP() << "stderr is a terminal here";
  EXPECT_EQ(Progress::detect(false), Progress::Mode::quiet);
  EXPECT_EQ(Progress::detect(false, true), Progress::Mode::lines);
  EXPECT_EQ(Progress::detect(true, true), Progress::Mode::quiet);
  std::ostringstream err;
  {
    Progress p(err, Progress::Mode::lines);
    p.begin("step", 2);
    p.tick("a");
    p.end();
  }
  EXPECT_NE(err.str().find("dpcheck verify: step done in "), std::string::npos) << err.str();
}

}  // namespace
