#pragma once
// A counter-based random stream: every draw is a function of (seed, trial, stream, draw
// index) alone, so trial i of a Monte Carlo run sees the same numbers whichever shard or
// thread runs it, and in whatever order. SplitMix64's finaliser (properties::mix64) mixes
// the key; the
// transforms to uniform and normal deviates are written here, so no standard-library
// distribution (whose algorithms are implementation-defined) enters a result.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "properties/seed_hash.hpp"

namespace dpcheck::analysis {

using properties::mix64;

/// The stream of one trial (and one sub-stream: the attitude, a sample's noise, ...).
class TrialStream {
 public:
  TrialStream(std::uint64_t seed, std::uint64_t trial, std::uint64_t stream)
      : key_(mix64(mix64(seed ^ 0x16238ULL) + trial * 0x9e3779b97f4a7c15ULL) ^
             mix64(stream + 0x5851f42d4c957f2dULL)) {}

  std::uint64_t next() { return mix64(key_ + 0x9e3779b97f4a7c15ULL * ++count_); }
  /// Uniform in [0, 1) on a 2^-53 grid.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1]: safe under a logarithm.
  double uniform_open() { return (static_cast<double>(next() >> 11) + 1) * 0x1.0p-53; }
  /// A standard normal deviate (Box-Muller, cosine branch).
  double normal() {
    const double r = std::sqrt(-2 * std::log(uniform_open()));
    return r * std::cos(2 * std::numbers::pi * uniform());
  }

 private:
  std::uint64_t key_;
  std::uint64_t count_ = 0;
};

}  // namespace dpcheck::analysis
