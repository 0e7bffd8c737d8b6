#pragma once
// What the benchmarks share: the memo's operating point, and how a benchmark refuses to
// time a loop whose results are wrong.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace dpcheck::bench {

/// TOL12 for STS-1, cos(0.041 deg/s x 3.2 s) (FACTS.md), and the memo's largest |δ|.
inline constexpr const char* kTol12 = "0.999997378244306";
inline constexpr const char* kDelta = "0.002";

/// Stops the run: a figure timed on wrong results must not be printed.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "dpcheck_bench: %s\n", what.c_str());
  std::abort();
}

}  // namespace dpcheck::bench
