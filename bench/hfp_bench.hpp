#pragma once
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

/// Registers BM_LOS_HFP/<variant>/{float,hfp32} and /{double,hfp64}: one LOS test in the
/// AP-101's emulated arithmetic against the same variant in the IEEE type of its width; and,
/// where the processor has AVX2, BM_HfpOps/{add,mul}/{scalar,lanes}: the short operations
/// over arrays, scalar against lanes (flight/hfp_lanes.hpp).
std::vector<Comparison> register_hfp_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
