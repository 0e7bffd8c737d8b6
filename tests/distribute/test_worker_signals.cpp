// The real `dpcheck verify --jobs 2` under faults from outside: SIGTERM to the parent, a
// worker stopped (SIGSTOP) or killed (SIGKILL) mid-run. Each run is long (10^6 cases), so
// the fault always lands while the workers compute. This process is a subreaper: a worker
// its parent did not reap would become this process's child, and is counted as left over.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// `dpcheck verify ARGS` with extra environment, stdout and stderr to files in logs.
pid_t start_verify(const std::vector<std::string>& args, const std::vector<std::string>& env,
                   const fs::path& logs) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    if (!std::freopen((logs / "stdout").c_str(), "w", stdout) ||
        !std::freopen((logs / "stderr").c_str(), "w", stderr))
      ::_exit(120);
    std::vector<std::string> all{DPCHECK_EXE, "verify"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(121);
  }
  return pid;
}

// The processes whose parent is pid (from /proc/*/stat).
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = slurp(e.path() / "stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == pid) out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

// Waits until pid has n children (its workers); empty if it ended first or took too long.
std::vector<pid_t> wait_for_workers(pid_t pid, std::size_t n) {
  const auto until = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < until) {
    const auto c = children_of(pid);
    if (c.size() >= n) return c;
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {};
}

std::optional<int> wait_exit(pid_t pid, std::chrono::seconds limit) {
  const auto until = Clock::now() + limit;
  int status = 0;
  while (Clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // Still running: it and its workers are killed, so that a failing test leaves nothing.
  const auto workers = children_of(pid);
  for (pid_t w : workers) ::kill(w, SIGKILL);
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  for (pid_t w : workers) ::waitpid(w, nullptr, 0);  // adopted by this subreaper
  return std::nullopt;
}

// s is one line: head, then a unit name, then tail.
bool is_line(const std::string& s, const std::string& head, const std::string& tail) {
  return s.size() > head.size() + tail.size() && s.rfind(head, 0) == 0 &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0 && s.find('\n') == s.size() - 1;
}

// Workers its parent left behind: adopted by this process (a subreaper) or still running.
// They are killed and reaped, so that no test leaves a process behind.
int leftover(const std::vector<pid_t>& workers) {
  int n = 0;
  for (pid_t w : workers) {
    errno = 0;
    const bool adopted = ::waitpid(w, nullptr, WNOHANG) != -1 || errno != ECHILD;
    const bool exists = ::kill(w, 0) == 0;
    if (adopted || exists) {
      ++n;
      ::kill(w, SIGKILL);
      ::waitpid(w, nullptr, 0);
    }
  }
  return n;
}

class WorkerFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    ::setenv("SOURCE_DATE_EPOCH", "307584000", 1);
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root = fs::temp_directory_path() /
           ("dpcheck-workers-" + std::to_string(::getpid()) + "-" + test->name());
    fs::remove_all(root);
    fs::create_directories(root / "logs");
    out = root / "report";
    fs::create_directories(out);
    std::ofstream(out / "summary.md") << "the previous report\n";
  }
  void TearDown() override { fs::remove_all(root); }

  // The report directory is as it was, and nothing was left beside it.
  void expect_disk_unchanged() {
    std::set<std::string> in_out, beside;
    for (const auto& e : fs::directory_iterator(out)) in_out.insert(e.path().filename().string());
    for (const auto& e : fs::directory_iterator(root)) beside.insert(e.path().filename().string());
    EXPECT_EQ(in_out, std::set<std::string>{"summary.md"});
    EXPECT_EQ(slurp(out / "summary.md"), "the previous report\n");
    EXPECT_EQ(beside, (std::set<std::string>{"logs", "report"}));
  }

  std::vector<std::string> long_run(bool quiet) {
    std::vector<std::string> a{"--cases", "1000000", "--jobs", "2", "--out", out.string()};
    // Not quiet: the progress lines a CI log asks for, so that "done" lines could show.
    a.insert(a.begin(), quiet ? "-q" : "--progress");
    return a;
  }

  fs::path root, out;
};

// SIGTERM to the parent: the workers are killed and reaped within a second, the process
// dies of SIGTERM (status 143 in a shell), and the report directory is untouched.
TEST_F(WorkerFaults, SigtermToTheParentEndsTheWorkersAndChangesNothing) {
  const pid_t pid = start_verify(long_run(true), {}, root / "logs");
  const auto workers = wait_for_workers(pid, 2);
  ASSERT_EQ(workers.size(), 2u) << slurp(root / "logs" / "stderr");
  ::kill(pid, SIGTERM);
  const auto t0 = Clock::now();
  const auto status = wait_exit(pid, std::chrono::seconds(10));
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_TRUE(status) << "still running 10 s after SIGTERM";
  EXPECT_TRUE(WIFSIGNALED(*status) && WTERMSIG(*status) == SIGTERM) << *status;
  EXPECT_LT(s, 1.0);
  EXPECT_EQ(leftover(workers), 0);
  expect_disk_unchanged();
}

// A stopped worker: with DPCHECK_STALL_SECONDS=2 the run fails with exit 2 within a few
// seconds, naming the worker and its unit, and leaves no worker behind.
TEST_F(WorkerFaults, AStoppedWorkerFailsTheRunNamingItsUnit) {
  const pid_t pid = start_verify(long_run(true), {"DPCHECK_STALL_SECONDS=2"}, root / "logs");
  const auto workers = wait_for_workers(pid, 2);
  ASSERT_EQ(workers.size(), 2u) << slurp(root / "logs" / "stderr");
  ::kill(workers[0], SIGSTOP);
  const auto status = wait_exit(pid, std::chrono::seconds(30));
  ASSERT_TRUE(status) << "still running 30 s after a worker was stopped";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2) << *status;
  const std::string err = slurp(root / "logs" / "stderr");
  EXPECT_TRUE(is_line(err,
                      "dpcheck verify: internal error: worker pid " + std::to_string(workers[0]) +
                          " made no progress for 2 s on unit '",
                      "'; killed\n"))
      << err;
  EXPECT_EQ(slurp(root / "logs" / "stdout"), "");
  EXPECT_EQ(leftover(workers), 0);
  expect_disk_unchanged();
}

// A worker killed by a signal: exit 2, the error line names the unit and the signal, and
// the step it cut short is not reported as done.
TEST_F(WorkerFaults, AKilledWorkerIsNamedWithItsSignalAndItsStepIsNotDone) {
  const pid_t pid = start_verify(long_run(false), {}, root / "logs");
  const auto workers = wait_for_workers(pid, 2);
  ASSERT_EQ(workers.size(), 2u) << slurp(root / "logs" / "stderr");
  ::kill(workers[1], SIGKILL);  // a sanitizer would catch SIGSEGV and exit with 1
  const auto status = wait_exit(pid, std::chrono::seconds(30));
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2) << *status;
  const std::string err = slurp(root / "logs" / "stderr");
  const auto last = err.rfind('\n', err.size() - 2);
  const std::string last_line = err.substr(last == std::string::npos ? 0 : last + 1);
  EXPECT_TRUE(is_line(last_line,
                      "dpcheck verify: internal error: worker pid " + std::to_string(workers[1]) +
                          " was killed by signal 9 (SIGKILL, Killed) on unit '",
                      "' before sending its result\n"))
      << err;
  EXPECT_NE(err.find("dpcheck verify: memo reproduction (oracle) done in"), std::string::npos)
      << err;  // the lines were on: the next check can fail
  EXPECT_EQ(err.find("processes) done in"), std::string::npos) << err;
  EXPECT_EQ(leftover(workers), 0);
  expect_disk_unchanged();
}

TEST_F(WorkerFaults, ABadStallTimeoutIsRefusedBeforeAnyWork) {
  for (const char* bad : {"", "x", "-1", "1.5", "86401", "999999"}) {
    const pid_t pid =
        start_verify(long_run(true), {std::string("DPCHECK_STALL_SECONDS=") + bad}, root / "logs");
    const auto status = wait_exit(pid, std::chrono::seconds(30));
    ASSERT_TRUE(status) << bad;
    EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2) << bad;
    EXPECT_EQ(slurp(root / "logs" / "stderr"),
              "dpcheck verify: DPCHECK_STALL_SECONDS: '" + std::string(bad) +
                  "' is not accepted; accepted: an integer from 0 (no watchdog) to 86400 "
                  "(seconds)\n")
        << bad;
    expect_disk_unchanged();
  }
}

}  // namespace
