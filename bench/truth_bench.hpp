#pragma once
// The properties' per-case truth (properties/truth.hpp): one evaluation on Arb balls that
// proves every quantity to 1e-60, against the former method it replaced (issue 23), the
// same quantities in MPFR at 80 and at 160 digits taken as certified when they agree.
#include <cstdint>
#include <vector>

#include "bench/ratio_reporter.hpp"

namespace dpcheck::bench {

std::vector<Comparison> register_truth_benchmarks(std::uint64_t seed);

}  // namespace dpcheck::bench
