#pragma once
// The expensive, independent units of a verify run, planned and computed apart from the
// checks that read them: the analyses, every (property, variant, scalar) run, every
// candidate of the mutant self-check, and the debris Monte Carlo in blocks of trials. Their
// keys and results are data (verify/unit_results.hpp), so the units can be computed in
// worker processes (--jobs) or on other machines (--shard) and give the same run record.
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "distribute/shard.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/progress.hpp"
#include "verify/requirements.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

/// Every unit of a run, in a fixed order (the shard split deals them out by position).
struct UnitPlan {
  std::vector<std::string> keys;
  /// Computes unit i of keys; the result is what check_properties/check_mutants decode.
  std::function<std::string(std::size_t)> compute;
  /// What is wrong with text as unit i's result ("field ...: why"), empty when a run could
  /// have computed it (verify/unit_checks.hpp): what dpcheck merge checks of every unit.
  std::function<std::string(std::size_t, const std::string&)> fault;
};

/// The units of a full run of config over reg (run_registry(config.candidate)).
UnitPlan plan_units(const Config& config, const std::vector<Requirement>& reqs,
                    const variants::Registry& reg);

/// Computes the plan's units in `jobs` processes: all of them, or with shard only the
/// shard's own. Progress counts units as they finish. A worker that uses no CPU for
/// stall_timeout while it holds a unit fails the call (distribute::map_in_processes).
UnitResults compute_units(const UnitPlan& plan, int jobs, std::chrono::milliseconds stall_timeout,
                          const distribute::Shard* shard, Progress& progress);

}  // namespace dpcheck::verify
