#include "distribute/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>

namespace dpcheck::distribute {

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  const int n = CPU_COUNT(&set);
  return n < 1 ? 1 : n;
}

namespace {

using Clock = std::chrono::steady_clock;

// Short writes and EINTR are retried; false when the other end has gone.
bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = ::read(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// A worker's message: the unit's position (8 bytes), failed (1), the payload's length (8),
// then the payload (the result, or the exception's text).
constexpr std::size_t kHeader = 8 + 1 + 8;

// The worker's loop: a position in, a message out, until the task pipe closes.
[[noreturn]] void worker(int tasks, int results, const std::vector<std::size_t>& indices,
                         const std::function<std::string(std::size_t)>& fn) {
  std::uint64_t position = 0;
  while (read_all(tasks, &position, sizeof position)) {
    std::uint8_t failed = 0;
    std::string payload;
    try {
      payload = fn(indices[position]);
    } catch (const std::exception& e) {
      failed = 1;
      payload = e.what();
    } catch (...) {
      failed = 1;
      payload = "unknown exception";
    }
    const std::uint64_t len = payload.size();
    if (!write_all(results, &position, sizeof position) || !write_all(results, &failed, 1) ||
        !write_all(results, &len, sizeof len) || !write_all(results, payload.data(), len))
      break;
  }
  // _exit: the parent's buffered streams and static destructors are not the worker's.
  ::_exit(0);
}

// The signals that end a run from outside. While workers run they are caught, so that the
// workers are killed and reaped before the process ends.
constexpr std::array<int, 3> kEndSignals{SIGTERM, SIGINT, SIGHUP};

// The write end of the pipe the handler reports a caught signal on; -1 outside a pool.
volatile sig_atomic_t g_signal_fd = -1;

void on_end_signal(int sig) {
  const int saved = errno;
  const int fd = g_signal_fd;
  const auto s = static_cast<unsigned char>(sig);
  if (fd >= 0 && ::write(fd, &s, 1) < 0) {
    // The pipe is full: a signal is already waiting there.
  }
  errno = saved;
}

std::string signal_name(int s) {
  const char* abbrev = ::sigabbrev_np(s);
  return abbrev != nullptr ? std::string("SIG") + abbrev : "signal " + std::to_string(s);
}

// How a reaped worker ended: "was killed by signal 11 (SIGSEGV, Segmentation fault)".
std::string how_it_ended(int status) {
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    return "was killed by signal " + std::to_string(s) + " (" + signal_name(s) + ", " +
           ::strsignal(s) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

std::string seconds_text(std::chrono::milliseconds d) {
  char buf[32];
  if (d.count() % 1000 == 0)
    std::snprintf(buf, sizeof buf, "%lld s", static_cast<long long>(d.count() / 1000));
  else
    std::snprintf(buf, sizeof buf, "%.1f s", static_cast<double>(d.count()) / 1000.0);
  return buf;
}

// The CPU time the process has used, in ns; -1 when it cannot be read.
long long cpu_time_ns(pid_t pid) {
  clockid_t clock{};
  timespec t{};
  if (::clock_getcpuclockid(pid, &clock) != 0 || ::clock_gettime(clock, &t) != 0) return -1;
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

std::string unit_text(const PoolOptions& options, std::size_t i) {
  return options.name ? "unit '" + options.name(i) + "'" : "unit " + std::to_string(i);
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

struct Worker {
  pid_t pid = -1;    // -1 once reaped
  int tasks = -1;    // parent writes positions
  int results = -1;  // parent reads messages (non-blocking)
  bool busy = false;
  std::uint64_t position = 0;  // the unit it holds while busy
  std::string inbox;           // the bytes of the message being received
  Clock::time_point last_progress{};
  long long cpu_ns = -1;
};

// The workers of one map_in_processes call. Every way out (results, a failure, a signal,
// an exception from on_done) passes through the destructor, which kills and reaps every
// worker, closes every descriptor and restores the signal dispositions.
class Pool {
 public:
  Pool(const std::vector<std::size_t>& indices, const std::function<std::string(std::size_t)>& fn,
       const PoolOptions& options)
      : indices_(indices), fn_(fn), options_(options) {}
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() { stop(); }

  void start(int jobs) {
    catch_signals();
    workers_.resize(static_cast<std::size_t>(jobs));
    for (auto& w : workers_) spawn(w);
  }

  std::vector<std::string> run(const std::function<void(std::size_t)>& on_done) {
    const std::size_t n = indices_.size();
    std::vector<std::string> out(n);
    for (auto& w : workers_) hand_out(w);
    const auto stall = options_.stall_timeout;
    const int period = stall.count() > 0
                           ? static_cast<int>(std::clamp<long long>(stall.count() / 4, 10, 1000))
                           : -1;
    period_ = std::chrono::milliseconds(period);
    last_watch_ = Clock::now();
    std::size_t received = 0;
    while (received < n) {
      std::vector<pollfd> fds{pollfd{signal_pipe_[0], POLLIN, 0}};
      std::vector<Worker*> owners;
      for (auto& w : workers_)
        if (w.busy) {
          fds.push_back(pollfd{w.results, POLLIN, 0});
          owners.push_back(&w);
        }
      if (owners.empty()) fail("no worker holds a unit, " + std::to_string(n - received) + " left");
      if (::poll(fds.data(), fds.size(), period) < 0 && errno != EINTR)
        fail(std::string("poll: ") + std::strerror(errno));
      check_signal();
      const auto now = Clock::now();
      for (std::size_t k = 0; k < owners.size(); ++k)
        if (fds[k + 1].revents != 0 && receive(*owners[k], now, out, on_done)) ++received;
      if (period > 0) watch(now);
    }
    return out;
  }

 private:
  std::string unit(std::uint64_t position) const { return unit_text(options_, indices_[position]); }

  [[noreturn]] static void fail(const std::string& what) { throw UnitError(what); }

  void catch_signals() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    // A worker that dies must not kill the parent with SIGPIPE on its next task write.
    ::sigaction(SIGPIPE, &ignore, &previous_pipe_);
    if (::pipe2(signal_pipe_, O_CLOEXEC | O_NONBLOCK) != 0)
      fail(std::string("pipe: ") + std::strerror(errno));
    g_signal_fd = signal_pipe_[1];
    struct sigaction handle {};
    handle.sa_handler = on_end_signal;
    handle.sa_flags = SA_RESTART;  // poll is interrupted all the same
    ::sigemptyset(&handle.sa_mask);
    for (std::size_t k = 0; k < kEndSignals.size(); ++k) {
      ::sigaction(kEndSignals[k], nullptr, &previous_[k]);
      // A signal the caller ignores (nohup) stays ignored.
      if (previous_[k].sa_handler == SIG_IGN) continue;
      ::sigaction(kEndSignals[k], &handle, nullptr);
      installed_[k] = true;
    }
  }

  void spawn(Worker& w) {
    int t[2], r[2];
    if (::pipe2(t, O_CLOEXEC) != 0) fail(std::string("pipe: ") + std::strerror(errno));
    if (::pipe2(r, O_CLOEXEC) != 0) {
      ::close(t[0]);
      ::close(t[1]);
      fail(std::string("pipe: ") + std::strerror(errno));
    }
    // Blocked across fork, so that a signal meant for the parent is never taken by the
    // child's copy of the handler before the child has reset it.
    sigset_t block, old;
    ::sigemptyset(&block);
    for (int s : kEndSignals) ::sigaddset(&block, s);
    ::sigprocmask(SIG_BLOCK, &block, &old);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (std::size_t k = 0; k < kEndSignals.size(); ++k)
        if (installed_[k]) ::signal(kEndSignals[k], SIG_DFL);
      // A worker keeps only its own two pipe ends: not the signal pipe, not the parent's
      // ends of the earlier workers' pipes.
      ::close(signal_pipe_[0]);
      ::close(signal_pipe_[1]);
      for (const auto& other : workers_)
        if (other.pid > 0) {
          ::close(other.tasks);
          ::close(other.results);
        }
      ::close(t[1]);
      ::close(r[0]);
      // The worker dies with the parent, even by SIGKILL; if the parent died before the
      // prctl, the worker has already been re-parented.
      if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(1);
      ::sigprocmask(SIG_SETMASK, &old, nullptr);
      worker(t[0], r[1], indices_, fn_);
    }
    const int fork_errno = errno;
    ::sigprocmask(SIG_SETMASK, &old, nullptr);
    ::close(t[0]);
    ::close(r[1]);
    if (pid < 0) {
      ::close(t[1]);
      ::close(r[0]);
      fail(std::string("fork: ") + std::strerror(fork_errno));
    }
    w.pid = pid;
    w.tasks = t[1];
    w.results = r[0];
    ::fcntl(w.results, F_SETFL, ::fcntl(w.results, F_GETFL) | O_NONBLOCK);
  }

  void hand_out(Worker& w) {
    w.busy = false;
    if (next_ >= indices_.size()) return;
    if (!write_all(w.tasks, &next_, sizeof next_)) died(w);
    w.busy = true;
    w.position = next_++;
    w.last_progress = Clock::now();
    w.cpu_ns = cpu_time_ns(w.pid);
  }

  // Reads what w has sent; true when that completed its unit's result.
  bool receive(Worker& w, Clock::time_point now, std::vector<std::string>& out,
               const std::function<void(std::size_t)>& on_done) {
    char buf[65536];
    bool eof = false;
    for (;;) {
      const ssize_t k = ::read(w.results, buf, sizeof buf);
      if (k > 0) {
        w.inbox.append(buf, static_cast<std::size_t>(k));
        w.last_progress = now;
        continue;
      }
      if (k == 0) {
        eof = true;
        break;
      }
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      fail("worker pid " + std::to_string(w.pid) + ": read: " + std::strerror(errno));
    }
    bool completed = false;
    std::uint64_t position = 0, len = 0;
    if (w.busy && w.inbox.size() >= kHeader) {
      std::memcpy(&position, w.inbox.data(), 8);
      std::memcpy(&len, w.inbox.data() + 9, 8);
    }
    if (w.busy && w.inbox.size() >= kHeader && w.inbox.size() - kHeader >= len) {
      if (position != w.position || w.inbox.size() - kHeader != len)
        fail("worker pid " + std::to_string(w.pid) + " sent a malformed result for " +
             unit(w.position));
      const bool failed = w.inbox[8] != 0;
      std::string payload = w.inbox.substr(kHeader);
      w.inbox.clear();
      if (failed) fail(unit(position) + ": " + payload);
      out[position] = std::move(payload);
      if (on_done) on_done(indices_[position]);
      completed = true;
      if (eof)
        w.busy = false;
      else
        hand_out(w);
    }
    if (eof) died(w);
    return completed;
  }

  // w's pipe reached its end: the worker has ended. Reaps it and fails naming the unit.
  [[noreturn]] void died(Worker& w) {
    const pid_t pid = w.pid;
    int status = 0;
    pid_t got = -1;
    while ((got = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
    }
    if (got == pid) w.pid = -1;
    // Ctrl-C reaches the workers too: the signal meant for this process comes first.
    check_signal();
    const std::string how = got == pid
                                ? how_it_ended(status)
                                : "ended (waitpid: " + std::string(std::strerror(errno)) + ")";
    fail("worker pid " + std::to_string(pid) + " " + how +
         (w.busy ? " on " + unit(w.position) + " before sending its result" : " between units"));
  }

  // A busy worker whose CPU time has not moved for the stall timeout is stopped, blocked
  // or deadlocked: it is killed and the call fails. Where the CPU clock cannot be read,
  // nothing is judged.
  //
  // Time this process did not watch (it was stopped too, as by Ctrl-Z and fg, or not
  // scheduled) does not count: a worker continued after its parent has not yet run again.
  void watch(Clock::time_point now) {
    const bool away = now - last_watch_ > 2 * period_;
    last_watch_ = now;
    for (auto& w : workers_) {
      if (!w.busy) continue;
      const long long cpu = cpu_time_ns(w.pid);
      if (away || cpu < 0 || cpu != w.cpu_ns) {
        w.cpu_ns = cpu;
        w.last_progress = now;
        continue;
      }
      if (now - w.last_progress < options_.stall_timeout) continue;
      ::kill(w.pid, SIGKILL);
      fail("worker pid " + std::to_string(w.pid) + " made no progress for " +
           seconds_text(options_.stall_timeout) + " on " + unit(w.position) + "; killed");
    }
  }

  void check_signal() {
    unsigned char s = 0;
    while (caught_ == 0 && ::read(signal_pipe_[0], &s, 1) == 1) caught_ = s;
    if (caught_ != 0)
      throw Interrupted("interrupted by " + signal_name(caught_) + "; every worker killed");
  }

  void stop() {
    for (const auto& w : workers_)
      if (w.pid > 0) ::kill(w.pid, SIGKILL);
    for (auto& w : workers_) {
      close_fd(w.tasks);
      close_fd(w.results);
      if (w.pid > 0)
        while (::waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {
        }
      w.pid = -1;
    }
    for (std::size_t k = 0; k < kEndSignals.size(); ++k)
      if (installed_[k]) ::sigaction(kEndSignals[k], &previous_[k], nullptr);
    ::sigaction(SIGPIPE, &previous_pipe_, nullptr);
    g_signal_fd = -1;
    unsigned char s = 0;
    if (signal_pipe_[0] >= 0)
      while (caught_ == 0 && ::read(signal_pipe_[0], &s, 1) == 1) caught_ = s;
    close_fd(signal_pipe_[0]);
    close_fd(signal_pipe_[1]);
    // The signal was held back only until the workers were gone: now it has its effect.
    if (caught_ != 0) ::raise(caught_);
  }

  const std::vector<std::size_t>& indices_;
  const std::function<std::string(std::size_t)>& fn_;
  const PoolOptions& options_;
  std::vector<Worker> workers_;
  std::uint64_t next_ = 0;
  std::chrono::milliseconds period_{0};  // between two looks at the workers
  Clock::time_point last_watch_{};
  int signal_pipe_[2] = {-1, -1};
  struct sigaction previous_pipe_ {};
  std::array<struct sigaction, kEndSignals.size()> previous_{};
  std::array<bool, kEndSignals.size()> installed_{};
  int caught_ = 0;
};

}  // namespace

std::vector<std::string> map_in_processes(const std::vector<std::size_t>& indices, int jobs,
                                          const std::function<std::string(std::size_t)>& fn,
                                          const std::function<void(std::size_t)>& on_done,
                                          const PoolOptions& options) {
  if (jobs > static_cast<int>(indices.size())) jobs = static_cast<int>(indices.size());
  if (jobs <= 1) {
    std::vector<std::string> out(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
      try {
        out[k] = fn(indices[k]);
      } catch (const std::exception& e) {
        throw UnitError(unit_text(options, indices[k]) + ": " + e.what());
      }
      if (on_done) on_done(indices[k]);
    }
    return out;
  }
  Pool pool(indices, fn, options);
  pool.start(jobs);
  return pool.run(on_done);
}

}  // namespace dpcheck::distribute
