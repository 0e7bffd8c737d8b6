#pragma once
// Independent units of work computed in forked worker processes. Processes, not threads:
// rapidcheck keeps its generation state in process-wide statics, so two properties cannot
// run at once in one process. Each unit's result depends on its index alone, never on which
// worker ran it or when, so the results are identical for every number of jobs.
#include <chrono>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dpcheck::distribute {

/// A unit failed in its worker, or its worker died or stalled: the message names the unit.
struct UnitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The call was interrupted by SIGTERM, SIGINT or SIGHUP and the signal's previous
/// disposition did not end the process (see map_in_processes).
struct Interrupted : UnitError {
  using UnitError::UnitError;
};

/// The number of cores this process may use (sched_getaffinity), at least 1.
int available_cores();

/// A worker that holds a unit and uses no CPU time for this long is taken as stalled.
inline constexpr std::chrono::seconds kDefaultStallTimeout{60};

/// How map_in_processes watches its workers and names their units.
struct PoolOptions {
  /// A worker that holds a unit and uses no CPU time for this long (stopped by SIGSTOP,
  /// blocked, deadlocked) is killed and the call fails. Zero: never.
  std::chrono::milliseconds stall_timeout = kDefaultStallTimeout;
  /// The name of unit i in messages ("unit 'NAME'"); without it, "unit i".
  std::function<std::string(std::size_t)> name;
};

/// fn(i) for each i of indices, in `jobs` worker processes (jobs <= 1, or a single index:
/// in this process, no fork). Units are handed out one at a time as workers come free, and
/// the results are returned in the order of indices. on_done(i) runs in this process as
/// each result arrives.
///
/// A unit that throws, a worker that dies (by a signal or an exit) and a worker that stalls
/// (options.stall_timeout) make the call throw UnitError naming the unit, after every
/// worker has been killed and reaped. Workers die with this process (PR_SET_PDEATHSIG).
/// SIGTERM, SIGINT or SIGHUP received while the workers run kills and reaps them, restores
/// the signal's previous disposition and raises the signal again: by default the process
/// then dies of it; if it survives (a handler of the caller's), the call throws Interrupted.
std::vector<std::string> map_in_processes(const std::vector<std::size_t>& indices, int jobs,
                                          const std::function<std::string(std::size_t)>& fn,
                                          const std::function<void(std::size_t)>& on_done = {},
                                          const PoolOptions& options = {});

}  // namespace dpcheck::distribute
