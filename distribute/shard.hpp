#pragma once
// One machine's share of a run split across N machines (`dpcheck verify --shard I/N`).
#include <cstddef>
#include <string>
#include <string_view>

namespace dpcheck::distribute {

struct Shard {
  int index = 0;  ///< 0-based, below count
  int count = 1;

  /// Units are dealt round-robin: unit i belongs to shard i mod N, which spreads the
  /// expensive scalars (mp50, hfp) over every shard.
  bool owns(std::size_t unit) const {
    return static_cast<int>(unit % static_cast<std::size_t>(count)) == index;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "I/N" (0 <= I < N, 1 <= N <= 10000). Throws std::invalid_argument with a line
/// naming the value and what is accepted.
Shard parse_shard(std::string_view text);

}  // namespace dpcheck::distribute
