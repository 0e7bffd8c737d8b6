#pragma once
// Independent units of work computed in forked worker processes. Processes, not threads:
// rapidcheck keeps its generation state in process-wide statics, so two properties cannot
// run at once in one process. Each unit's result depends on its index alone, never on which
// worker ran it or when, so the results are identical for every number of jobs.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dpcheck::distribute {

/// A unit failed in its worker: the unit's index and its exception text.
struct UnitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The number of cores this process may use (sched_getaffinity), at least 1.
int available_cores();

/// fn(i) for each i of indices, in `jobs` worker processes (jobs <= 1, or a single index:
/// in this process, no fork). Units are handed out one at a time as workers come free, and
/// the results are returned in the order of indices. on_done(i) runs in this process as
/// each result arrives. A unit that throws makes the whole call throw UnitError once every
/// worker has stopped; a worker that dies throws UnitError too.
std::vector<std::string> map_in_processes(const std::vector<std::size_t>& indices, int jobs,
                                          const std::function<std::string(std::size_t)>& fn,
                                          const std::function<void(std::size_t)>& on_done = {});

}  // namespace dpcheck::distribute
