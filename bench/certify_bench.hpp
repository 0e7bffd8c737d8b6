#pragma once
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

/// Registers BM_Certify/{angle,pair,memo}/{certified,fixed512}: the oracle's certified
/// evaluation by precision escalation against one fixed 513-bit MPFR evaluation of the
/// same quantities, after checking both give the same digits (aborts otherwise).
std::vector<Comparison> register_certify_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
