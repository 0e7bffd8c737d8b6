// dpcheck eval on large inputs, run as the real binary (issue 18): memory does not grow
// with the number of input lines, and each pair's answer leaves as soon as it is computed,
// from a regular file (after the validation pass) and from a pipe (before the input ends).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

const std::string kLine = "0.002,1,0,0,0.999999,0.001,0\n";

struct Child {
  pid_t pid = -1;
  int in = -1;   ///< its stdin, written here (-1 when stdin is a file)
  int out = -1;  ///< its stdout, read here
};

/// Starts dpcheck with args; stdin from file, or from a pipe when file is empty.
Child start(const std::vector<std::string>& args, const std::string& file) {
  int to[2] = {-1, -1}, from[2];
  if (file.empty() && pipe(to) != 0) ADD_FAILURE() << "pipe";
  if (pipe(from) != 0) ADD_FAILURE() << "pipe";
  const pid_t pid = fork();
  if (pid == 0) {
    const int in = file.empty() ? to[0] : open(file.c_str(), O_RDONLY);
    dup2(in, 0);
    if (file.empty()) close(to[1]);  // the parent holds the only write end
    close(from[0]);
    dup2(from[1], 1);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    std::vector<char*> argv{const_cast<char*>(DPCHECK_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(DPCHECK_EXE, argv.data());
    _exit(127);
  }
  close(from[1]);
  if (file.empty()) close(to[0]);
  return Child{pid, file.empty() ? to[1] : -1, from[0]};
}

/// The first line the child prints, or "" when none arrives within the timeout.
std::string first_line(const Child& c, std::chrono::seconds timeout) {
  std::string got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.find('\n') == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return "";
    pollfd p{c.out, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return "";
    char buf[4096];
    const ssize_t n = read(c.out, buf, sizeof buf);
    if (n <= 0) return "";
    got.append(buf, static_cast<std::size_t>(n));
  }
  return got.substr(0, got.find('\n'));
}

/// Kills the child and returns its peak resident set, in kB.
long kill_and_peak_kb(Child& c) {
  kill(c.pid, SIGKILL);
  int status = 0;
  rusage usage{};
  wait4(c.pid, &status, 0, &usage);
  if (c.in >= 0) close(c.in);
  close(c.out);
  return usage.ru_maxrss;
}

std::string write_csv(const std::string& name, std::size_t lines) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream f(path, std::ios::binary);
  for (std::size_t i = 0; i < lines; ++i) f << kLine;
  return path;
}

const std::vector<std::string> kArgs = {"eval", "--lambda-ideal", "0.041", "--input",
                                        "-",    "--json"};

// An 8 MB file is validated whole, then evaluated: the first answer arrives, and the peak
// memory by then exceeds a one-pair run's by less than a quarter of the input's size (the
// whole input held once would exceed it; it used to be held 37 times, with every answer).
TEST(EvalStream, MemoryDoesNotGrowWithTheInputAndTheFirstAnswerArrivesEarly) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed blocks in a quarantine (256 MB by default) to catch a use
  // after free, and the peak RSS counts them: an 8 MB input's per-line temporaries grew it
  // by 439 MB. The children run without the quarantine, so the peak measures what eval
  // holds, as in the other builds (measured: under 2 MB growth).
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string options =
      (asan != nullptr && *asan != '\0' ? std::string(asan) + ":" : std::string()) +
      "quarantine_size_mb=0:thread_local_quarantine_size_kb=0";
  setenv("ASAN_OPTIONS", options.c_str(), 1);
#endif
  const std::string one = write_csv("dpcheck_eval_one.csv", 1);
  Child small = start(kArgs, one);
  ASSERT_NE(first_line(small, std::chrono::seconds(60)), "");
  const long base_kb = kill_and_peak_kb(small);

  const std::size_t lines = (8u << 20) / kLine.size();
  const std::string big = write_csv("dpcheck_eval_big.csv", lines);
  const long input_kb = static_cast<long>(lines * kLine.size() / 1024);
  Child c = start(kArgs, big);
  const std::string first = first_line(c, std::chrono::seconds(60));
  const long peak_kb = kill_and_peak_kb(c);
  std::remove(one.c_str());
  std::remove(big.c_str());
  ASSERT_NE(first, "") << "no answer within 60 s for " << lines << " lines";
  EXPECT_NE(first.find("\"line\":1"), std::string::npos) << first;
  EXPECT_LT(peak_kb - base_kb, input_kb / 4) << "peak " << peak_kb << " kB, one-pair run "
                                             << base_kb << " kB, input " << input_kb << " kB";
}

// Through a pipe, the first answer arrives while the write end is still open.
TEST(EvalStream, FromAPipeTheFirstAnswerArrivesBeforeTheInputEnds) {
  Child c = start(kArgs, "");
  ASSERT_EQ(write(c.in, kLine.data(), kLine.size()), static_cast<ssize_t>(kLine.size()));
  const std::string first = first_line(c, std::chrono::seconds(60));
  kill_and_peak_kb(c);
  EXPECT_NE(first.find("\"line\":1"), std::string::npos) << "[" << first << "]";
}

}  // namespace
