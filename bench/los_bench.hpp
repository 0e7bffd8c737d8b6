#pragma once
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

/// Registers BM_LOS/<variant>/<scalar>/{eigen,registry,plain} for every variant in float
/// and double, after checking
/// that all paths give bit-identical LOS values and the same accepted count on the batch
/// (aborts with a message otherwise).
std::vector<Comparison> register_los_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
