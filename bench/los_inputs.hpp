#pragma once
// Deterministic end-point pairs for the LOS benchmarks. Directions come from raw
// mt19937_64 words mapped by hand, not from <random> distributions, whose output differs
// between standard libraries: the same seed gives the same batch on every build.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dpcheck::bench {

/// One measured pair (nav-base frame, before the DP matrix), unit vectors in double.
struct PairD {
  std::array<double, 3> u;
  std::array<double, 3> v;
};

/// n pairs with u uniform on the sphere and the angle between u and v uniform in
/// [0, max_angle_rad], about a uniformly random axis perpendicular to u.
std::vector<PairD> make_pairs(std::uint64_t seed, std::size_t n, double max_angle_rad);

}  // namespace dpcheck::bench
