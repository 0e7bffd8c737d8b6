#pragma once
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

/// Registers BM_Angle/<bits>/{cpp_bin_float,mpfr_backend,mpfr_backend_stack,mpfr_c,
/// mpfr_c_fused}: the oracle's LOS angle atan2(|u×v|, u·v) per backend against MPFR's C
/// API, after checking the results agree (aborts with a message otherwise).
std::vector<Comparison> register_angle_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
