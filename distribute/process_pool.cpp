#include "distribute/process_pool.hpp"

#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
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

constexpr std::uint64_t kStop = ~std::uint64_t{0};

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

// One message from a worker: the unit's position, ok or failed, and the payload.
struct Message {
  std::uint64_t position = 0;
  std::uint8_t failed = 0;
  std::string payload;
};

bool read_message(int fd, Message& m) {
  std::uint64_t len = 0;
  if (!read_all(fd, &m.position, sizeof m.position) || !read_all(fd, &m.failed, 1) ||
      !read_all(fd, &len, sizeof len))
    return false;
  m.payload.assign(len, '\0');
  return len == 0 || read_all(fd, m.payload.data(), len);
}

[[noreturn]] void worker(int tasks, int results, const std::vector<std::size_t>& indices,
                         const std::function<std::string(std::size_t)>& fn) {
  std::uint64_t position = 0;
  while (read_all(tasks, &position, sizeof position) && position != kStop) {
    Message m{position, 0, {}};
    try {
      m.payload = fn(indices[position]);
    } catch (const std::exception& e) {
      m.failed = 1;
      m.payload = e.what();
    } catch (...) {
      m.failed = 1;
      m.payload = "unknown exception";
    }
    const std::uint64_t len = m.payload.size();
    if (!write_all(results, &m.position, sizeof m.position) || !write_all(results, &m.failed, 1) ||
        !write_all(results, &len, sizeof len) || !write_all(results, m.payload.data(), len))
      break;
  }
  // _exit: the parent's buffered streams and static destructors are not the worker's.
  ::_exit(0);
}

struct Worker {
  pid_t pid = -1;
  int tasks = -1;    // parent writes positions
  int results = -1;  // parent reads messages
  bool busy = false;
  bool alive = true;
};

}  // namespace

std::vector<std::string> map_in_processes(const std::vector<std::size_t>& indices, int jobs,
                                          const std::function<std::string(std::size_t)>& fn,
                                          const std::function<void(std::size_t)>& on_done) {
  std::vector<std::string> out(indices.size());
  if (jobs > static_cast<int>(indices.size())) jobs = static_cast<int>(indices.size());
  if (jobs <= 1) {
    for (std::size_t k = 0; k < indices.size(); ++k) {
      try {
        out[k] = fn(indices[k]);
      } catch (const std::exception& e) {
        throw UnitError("unit " + std::to_string(indices[k]) + ": " + e.what());
      }
      if (on_done) on_done(indices[k]);
    }
    return out;
  }

  // A worker that dies must not kill the parent with SIGPIPE on its next task write.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);

  std::vector<Worker> workers(static_cast<std::size_t>(jobs));
  for (auto& w : workers) {
    int t[2], r[2];
    if (::pipe(t) != 0 || ::pipe(r) != 0)
      throw UnitError(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw UnitError(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(t[1]);
      ::close(r[0]);
      // Earlier workers' pipe ends were inherited too; a worker keeps only its own.
      for (const auto& other : workers)
        if (other.pid > 0) {
          ::close(other.tasks);
          ::close(other.results);
        }
      worker(t[0], r[1], indices, fn);
    }
    ::close(t[0]);
    ::close(r[1]);
    w.pid = pid;
    w.tasks = t[1];
    w.results = r[0];
  }

  std::uint64_t next = 0;
  const std::uint64_t n = indices.size();
  auto hand_out = [&](Worker& w) {
    if (!w.alive) return;
    if (next < n) {
      w.busy = write_all(w.tasks, &next, sizeof next);
      if (w.busy)
        ++next;
      else
        w.alive = false;
    } else {
      write_all(w.tasks, &kStop, sizeof kStop);
      w.busy = false;
    }
  };
  for (auto& w : workers) hand_out(w);

  std::string first_error;
  std::size_t received = 0;
  while (received < n) {
    std::vector<pollfd> fds;
    std::vector<Worker*> owners;
    for (auto& w : workers)
      if (w.busy) {
        fds.push_back(pollfd{w.results, POLLIN, 0});
        owners.push_back(&w);
      }
    if (fds.empty()) break;  // every worker died
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (fds[k].revents == 0) continue;
      Worker& w = *owners[k];
      Message m;
      if (!read_message(w.results, m) || m.position >= n) {
        w.busy = false;
        w.alive = false;
        if (first_error.empty()) first_error = "a worker process stopped without its result";
        continue;
      }
      ++received;
      if (m.failed) {
        if (first_error.empty())
          first_error = "unit " + std::to_string(indices[m.position]) + ": " + m.payload;
        next = n;  // no new work once one unit has failed
      } else {
        out[m.position] = std::move(m.payload);
        if (on_done) on_done(indices[m.position]);
      }
      hand_out(w);
    }
    if (!first_error.empty()) {
      bool any_busy = false;
      for (const auto& w : workers) any_busy = any_busy || w.busy;
      if (!any_busy) break;
    }
  }
  for (auto& w : workers) {
    if (w.alive && w.busy) ::kill(w.pid, SIGKILL);
    ::close(w.tasks);
    ::close(w.results);
    int status = 0;
    ::waitpid(w.pid, &status, 0);
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (first_error.empty() && received < n)
    first_error = "a worker process stopped without its result";
  if (!first_error.empty()) throw UnitError(first_error);
  return out;
}

}  // namespace dpcheck::distribute
