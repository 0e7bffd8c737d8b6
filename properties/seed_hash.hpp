#pragma once
// Seeds derived from the run seed by a stable hash, so every (property, variant, scalar)
// and every analysis is reproducible on its own and independent of the others.
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace dpcheck::properties {

/// SplitMix64's finaliser (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014): the one mixer of the harness (seeds here, the Monte Carlo's
/// counter-based streams in analysis/random_stream.hpp).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// splitmix64(run_seed ^ FNV-1a(parts joined by '|')): the same on every platform.
inline std::uint64_t mix_seed(std::uint64_t run_seed,
                              std::initializer_list<std::string_view> parts) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  bool first = true;
  for (std::string_view part : parts) {
    if (!first) {
      h ^= static_cast<unsigned char>('|');
      h *= 0x100000001b3ULL;
    }
    first = false;
    for (const unsigned char c : part) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
  }
  return mix64((run_seed ^ h) + 0x9e3779b97f4a7c15ULL);
}

}  // namespace dpcheck::properties
