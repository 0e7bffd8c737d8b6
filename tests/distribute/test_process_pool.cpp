// The process pool and the shard split: results independent of the number of workers,
// failures reported rather than lost, and the --shard grammar.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "distribute/process_pool.hpp"
#include "distribute/shard.hpp"

namespace dd = dpcheck::distribute;

namespace {

std::vector<std::size_t> first(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

// Uneven costs and sizes, including an empty result and one larger than a pipe's buffer,
// so that finishing order differs from index order.
std::string unit(std::size_t i) {
  if (i % 7 == 3) ::usleep(2000);
  if (i == 5) return "";
  if (i == 11) return std::string(200000, static_cast<char>('a' + i % 26));
  return "unit " + std::to_string(i * i) + std::string(i % 5, '\0');
}

// Units named "u<i>", with the stall timeout given.
dd::PoolOptions named(std::chrono::milliseconds stall) {
  dd::PoolOptions o;
  o.stall_timeout = stall;
  o.name = [](std::size_t i) { return "u" + std::to_string(i); };
  return o;
}

// The message of the UnitError the pool throws for 12 units of fn; "" if none.
std::string pool_error(const std::function<std::string(std::size_t)>& fn, int jobs,
                       std::chrono::milliseconds stall) {
  try {
    dd::map_in_processes(first(12), jobs, fn, {}, named(stall));
  } catch (const dd::UnitError& e) {
    return e.what();
  }
  return "";
}

// m is "worker pid N" then tail, N a number.
bool is_worker_message(const std::string& m, const std::string& tail) {
  const std::string head = "worker pid ";
  if (m.rfind(head, 0) != 0) return false;
  const std::size_t end = m.find_first_not_of("0123456789", head.size());
  return end != std::string::npos && end > head.size() && m.substr(end) == tail;
}

// This process has no child left: none running, none a zombie.
void expect_no_child() {
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

std::size_t open_fds() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

// What became of the two workers of a parent ended by a signal.
struct Orphans {
  bool parent_died_of_signal = false;
  int adopted = 0;         // workers re-parented to the observer (the parent did not reap them)
  int adopted_killed = 0;  // of those, how many had died of SIGKILL
  int alive = 0;           // workers still running 3 s after the parent's end
  std::string detail;
};

// An observer process (a subreaper, so that orphans become its children) forks a parent
// that runs a pool of two workers, each of which reports its pid and sleeps. The observer
// then sends the signal to the parent and reports what became of the workers.
Orphans end_parent_of_sleeping_workers(int sig) {
  int report[2];
  if (::pipe(report) != 0) return {false, 0, 0, 0, "pipe failed"};
  const pid_t observer = ::fork();
  if (observer == 0) {
    ::close(report[0]);
    ::prctl(PR_SET_CHILD_SUBREAPER, 1);
    int pids[2];
    if (::pipe(pids) != 0) ::_exit(10);
    const pid_t parent = ::fork();
    if (parent == 0) {
      ::close(pids[0]);
      const int to = pids[1];
      auto fn = [to](std::size_t) -> std::string {
        const pid_t me = ::getpid();
        if (::write(to, &me, sizeof me) != sizeof me) ::_exit(11);
        ::sleep(30);
        return "";
      };
      dd::map_in_processes(first(2), 2, fn);
      ::_exit(12);
    }
    ::close(pids[1]);
    pid_t workers[2];
    for (pid_t& w : workers)
      if (::read(pids[0], &w, sizeof w) != sizeof w) ::_exit(13);
    ::kill(parent, sig);
    int status = 0;
    ::waitpid(parent, &status, 0);
    int r[4] = {WIFSIGNALED(status) && WTERMSIG(status) == sig, 0, 0, 0};
    for (pid_t w : workers) {
      int ws = 0;
      pid_t got = 0;
      for (int k = 0; k < 300 && (got = ::waitpid(w, &ws, WNOHANG)) == 0; ++k) ::usleep(10000);
      if (got == w) {
        ++r[1];
        r[2] += WIFSIGNALED(ws) && WTERMSIG(ws) == SIGKILL;
      } else if (got == 0) {
        ++r[3];
        ::kill(w, SIGKILL);
        ::waitpid(w, nullptr, 0);
      }
    }
    if (::write(report[1], r, sizeof r) != sizeof r) ::_exit(14);
    ::_exit(0);
  }
  ::close(report[1]);
  int r[4] = {0, 0, 0, 0};
  const bool got = ::read(report[0], r, sizeof r) == sizeof r;
  ::close(report[0]);
  int status = 0;
  ::waitpid(observer, &status, 0);
  Orphans o{r[0] != 0, r[1], r[2], r[3], ""};
  o.detail = got ? "observer status " + std::to_string(status)
                 : "no report; observer status " + std::to_string(status);
  return o;
}

}  // namespace

TEST(ProcessPool, ResultsAreInIndexOrderForEveryJobCount) {
  const auto idx = first(40);
  std::vector<std::string> expected;
  for (std::size_t i : idx) expected.push_back(unit(i));
  for (int jobs : {1, 2, 3, 8, 64}) {
    std::multiset<std::size_t> done;
    const auto got = dd::map_in_processes(idx, jobs, unit, [&](std::size_t i) { done.insert(i); });
    EXPECT_EQ(got, expected) << jobs << " jobs";
    EXPECT_EQ(done, std::multiset<std::size_t>(idx.begin(), idx.end())) << jobs << " jobs";
  }
}

TEST(ProcessPool, ASubsetOfIndicesIsComputedAndReturnedInItsOrder) {
  const std::vector<std::size_t> idx{9, 2, 30};
  const auto got = dd::map_in_processes(idx, 2, unit);
  EXPECT_EQ(got, (std::vector<std::string>{unit(9), unit(2), unit(30)}));
  EXPECT_TRUE(dd::map_in_processes({}, 2, unit).empty());
}

TEST(ProcessPool, AUnitThatThrowsFailsTheCallWithItsIndexAndText) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 13) throw std::runtime_error("thirteen");
    return std::to_string(i);
  };
  for (int jobs : {1, 2, 4}) {
    try {
      dd::map_in_processes(first(30), jobs, fn);
      ADD_FAILURE() << "no error with " << jobs << " jobs";
    } catch (const dd::UnitError& e) {
      EXPECT_STREQ(e.what(), "unit 13: thirteen") << jobs << " jobs";
    }
  }
}

TEST(ProcessPool, AThrownErrorNamesTheUnitByItsName) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 13) throw std::runtime_error("thirteen");
    return std::to_string(i);
  };
  for (int jobs : {1, 2}) {
    try {
      dd::map_in_processes(first(30), jobs, fn, {}, named(std::chrono::seconds(60)));
      ADD_FAILURE() << "no error with " << jobs << " jobs";
    } catch (const dd::UnitError& e) {
      EXPECT_STREQ(e.what(), "unit 'u13': thirteen") << jobs << " jobs";
    }
  }
}

TEST(ProcessPool, AWorkerThatExitsFailsTheCallNamingTheUnitAndTheStatus) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 4) ::_exit(3);
    return std::to_string(i);
  };
  const std::string m = pool_error(fn, 2, std::chrono::seconds(60));
  EXPECT_TRUE(is_worker_message(m, " exited with status 3 on unit 'u4' before sending its result"))
      << m;
  expect_no_child();
}

TEST(ProcessPool, AWorkerKilledByASignalFailsTheCallNamingTheUnitAndTheSignal) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 6) {
      ::signal(SIGSEGV, SIG_DFL);  // not a sanitizer's handler
      ::raise(SIGSEGV);
    }
    return std::to_string(i);
  };
  const std::string m = pool_error(fn, 3, std::chrono::seconds(60));
  EXPECT_TRUE(is_worker_message(m,
                                " was killed by signal 11 (SIGSEGV, Segmentation fault) on unit "
                                "'u6' before sending its result"))
      << m;
  expect_no_child();
}

// A stopped worker uses no CPU: after the stall timeout it is killed, every worker is
// reaped, and the call fails naming the worker, the timeout and the unit.
TEST(ProcessPool, AStoppedWorkerIsKilledAfterTheStallTimeoutAndNamed) {
  auto fn = [](std::size_t i) -> std::string {
    if (i == 3) ::raise(SIGSTOP);
    if (i > 3) ::usleep(20000);
    return std::to_string(i);
  };
  ::alarm(60);  // on a pool without a watchdog, this test would hang
  const auto t0 = std::chrono::steady_clock::now();
  const std::string m = pool_error(fn, 2, std::chrono::milliseconds(300));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::alarm(0);
  EXPECT_TRUE(is_worker_message(m, " made no progress for 0.3 s on unit 'u3'; killed")) << m;
  EXPECT_GE(s, 0.3);
  EXPECT_LT(s, 10.0);
  expect_no_child();
}

// Units that sleep, wait in a system call or compute are not stalled: they use CPU or
// finish within the timeout.
TEST(ProcessPool, BusyUnitsLongerThanTheStallTimeoutAreNotStalled) {
  auto fn = [](std::size_t i) -> std::string {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(400);
    volatile unsigned long long x = 0;
    while (std::chrono::steady_clock::now() < until) x = x + 1;
    return std::to_string(i);
  };
  const auto got = dd::map_in_processes(first(4), 2, fn, {}, named(std::chrono::milliseconds(200)));
  EXPECT_EQ(got, (std::vector<std::string>{"0", "1", "2", "3"}));
  expect_no_child();
}

// Ctrl-Z stops the parent with its workers: the time all were stopped is not a stall. Here
// the workers are stopped 300 ms before the parent and continued 150 ms after it: each
// stretch the parent sees is within the 1000 ms timeout, with 700 ms to spare for a loaded
// machine's scheduling (at 500 ms it failed once under a load of 8 on 2 cores); counted, the
// 2 s the parent was stopped would make it 2.45 s, beyond the timeout.
TEST(ProcessPool, TimeTheParentWasStoppedDoesNotCountAsAStall) {
  int pids[2];
  ASSERT_EQ(::pipe(pids), 0);
  const pid_t parent = ::fork();
  if (parent == 0) {
    ::close(pids[0]);
    const int to = pids[1];
    auto fn = [to](std::size_t i) -> std::string {
      const pid_t me = ::getpid();
      if (::write(to, &me, sizeof me) != sizeof me) ::_exit(3);
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
      while (std::chrono::steady_clock::now() < until) {
      }
      return std::to_string(i);
    };
    try {
      dd::map_in_processes(first(2), 2, fn, {}, named(std::chrono::milliseconds(1000)));
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  ::close(pids[1]);
  pid_t workers[2] = {0, 0};
  for (pid_t& w : workers) ASSERT_EQ(::read(pids[0], &w, sizeof w), sizeof w);
  ::close(pids[0]);
  for (pid_t w : workers) ::kill(w, SIGSTOP);
  ::usleep(300000);  // the parent sees them stopped, for less than the timeout
  ::kill(parent, SIGSTOP);
  ::usleep(2000000);
  ::kill(parent, SIGCONT);
  ::usleep(150000);
  for (pid_t w : workers) ::kill(w, SIGCONT);
  int status = 0;
  ASSERT_EQ(::waitpid(parent, &status, 0), parent);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

// A worker holds its own two pipe ends and what the parent had open before the call,
// nothing else (not the other workers' pipes, not the parent's signal pipe); the parent
// holds no more descriptors afterwards than before.
TEST(ProcessPool, WorkersInheritNoDescriptorOfThePool) {
  const std::size_t before = open_fds();
  auto fn = [](std::size_t) { return std::to_string(open_fds()); };
  for (int jobs : {2, 5}) {
    const auto got = dd::map_in_processes(first(10), jobs, fn);
    for (const auto& n : got) EXPECT_EQ(n, std::to_string(before + 2)) << jobs << " jobs";
    EXPECT_EQ(open_fds(), before) << jobs << " jobs";
  }
}

// SIGTERM while the workers run: with the caller's own handler the process survives the
// signal, which is passed on once the workers are reaped, and the call throws Interrupted.
TEST(ProcessPool, SigtermKillsAndReapsTheWorkersThenReachesTheCallersHandler) {
  static volatile sig_atomic_t handled = 0;
  handled = 0;
  struct sigaction count {
  }, previous{};
  count.sa_handler = [](int) { handled = handled + 1; };
  ::sigaction(SIGTERM, &count, &previous);
  auto fn = [](std::size_t i) -> std::string {
    if (i == 1) ::kill(::getppid(), SIGTERM);
    ::pause();
    return "";
  };
  ::alarm(60);  // on a pool that does not catch SIGTERM, this test would hang
  try {
    dd::map_in_processes(first(4), 2, fn);
    ADD_FAILURE() << "no error";
  } catch (const dd::Interrupted& e) {
    EXPECT_STREQ(e.what(), "interrupted by SIGTERM; every worker killed");
  }
  ::alarm(0);
  ::sigaction(SIGTERM, &previous, nullptr);
  EXPECT_EQ(handled, 1);
  expect_no_child();
}

// A parent killed by SIGTERM (default disposition) first kills and reaps its workers: none
// is left to be adopted. The observer is a subreaper, so an orphaned worker would be its child.
TEST(ProcessPool, AParentEndedBySigtermReapsItsWorkersFirst) {
  const Orphans o = end_parent_of_sleeping_workers(SIGTERM);
  EXPECT_TRUE(o.parent_died_of_signal) << o.detail;
  EXPECT_EQ(o.adopted, 0) << o.detail;
  EXPECT_EQ(o.alive, 0) << o.detail;
}

// A parent killed by SIGKILL cannot clean up: its workers die with it (PR_SET_PDEATHSIG).
TEST(ProcessPool, WorkersDieWithAParentKilledBySigkill) {
  const Orphans o = end_parent_of_sleeping_workers(SIGKILL);
  EXPECT_TRUE(o.parent_died_of_signal) << o.detail;
  EXPECT_EQ(o.alive, 0) << o.detail;
  EXPECT_EQ(o.adopted, 2) << o.detail;
  EXPECT_EQ(o.adopted_killed, 2) << o.detail;
}

TEST(ProcessPool, AvailableCoresIsPositive) { EXPECT_GE(dd::available_cores(), 1); }

TEST(Shard, ParsesIOfN) {
  const dd::Shard s = dd::parse_shard("2/7");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 7);
  EXPECT_EQ(s.text(), "2/7");
  EXPECT_TRUE(s.owns(2));
  EXPECT_TRUE(s.owns(9));
  EXPECT_FALSE(s.owns(3));
  EXPECT_EQ(dd::parse_shard("0/1").count, 1);
}

TEST(Shard, EveryUnitBelongsToExactlyOneShard) {
  for (int n : {1, 3, 7})
    for (std::size_t u = 0; u < 100; ++u) {
      int owners = 0;
      for (int i = 0; i < n; ++i) owners += dd::Shard{i, n}.owns(u) ? 1 : 0;
      EXPECT_EQ(owners, 1) << u << " of " << n;
    }
}

TEST(Shard, MalformedSpecificationsAreRejectedWithTheAcceptedForm) {
  for (const char* bad : {"", "3", "3/3", "4/3", "0/0", "-1/3", "a/b", "1/", "/2", "1/2/3", "1 /2",
                          "0/10001", "999999/1000000"}) {
    try {
      dd::parse_shard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'" + std::string(bad) + "'"), std::string::npos) << m;
      EXPECT_NE(m.find("accepted: I/N with 0 <= I < N"), std::string::npos) << m;
    }
  }
}
