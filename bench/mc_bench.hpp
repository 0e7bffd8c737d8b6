#pragma once
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

/// Registers BM_MonteCarlo/{double,hfp32}: debris Monte Carlo trials (analysis::run_trials,
/// every production variant through TNB_CL in one arithmetic, plus the ideal test) on one
/// thread, reported as trials per second per core (items_per_second).
std::vector<Comparison> register_mc_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
