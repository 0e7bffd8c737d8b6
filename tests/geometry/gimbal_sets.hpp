#pragma once
// The gimbal sets the chain tests run over: uniform attitudes with the inner roll near
// null (as flight software holds it), both gimbal-lock neighbourhoods, exact quadrant
// angles and wrapped angles, each with a δ from the memo's range and beyond it.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace dpcheck::tests {

struct GimbalSet {
  double delta;
  std::array<double, 4> angles;  ///< outer roll, pitch, inner roll, azimuth
  std::string region;
};

inline std::vector<GimbalSet> gimbal_sets(int per_region = 200, std::uint64_t seed = 19791001) {
  std::mt19937_64 rng(seed);
  const double pi = std::numbers::pi;
  // Uniform [0, 1) from 53 random bits: the same sets on every platform.
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto angle = [&] { return pi * (2 * unit() - 1); };
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit()); };
  auto sign = [&] { return (rng() & 1) ? -1.0 : 1.0; };
  auto near_null = [&] { return (rng() % 4 == 0) ? 0.0 : sign() * log_uniform(1e-12, 1e-2); };
  auto near_lock = [&] { return sign() * (pi / 2 + sign() * log_uniform(1e-12, 1e-1)); };
  const double deltas[] = {0.002, -0.002, 0.0, 1e-7, 0.01};
  auto delta = [&] { return deltas[rng() % 5]; };
  std::vector<GimbalSet> out;
  for (int i = 0; i < per_region; ++i) {
    out.push_back({delta(), {angle(), angle(), near_null(), angle()}, "uniform, inner roll null"});
    out.push_back({delta(), {angle(), near_lock(), near_null(), angle()}, "pitch near lock"});
    out.push_back({delta(), {angle(), angle(), near_lock(), angle()}, "inner roll near lock"});
    out.push_back({delta(), {angle(), angle(), angle(), angle()}, "uniform"});
    const double q = pi / 2 * static_cast<double>(rng() % 4);
    out.push_back({delta(),
                   {q, pi / 2 * static_cast<double>(rng() % 4), 0.0, angle()},
                   "quadrants, inner roll 0"});
  }
  for (int i = 0; i < per_region / 4; ++i) {
    const double k = 2 * pi * static_cast<double>(static_cast<int>(rng() % 2001) - 1000);
    out.push_back({delta(), {angle() + k, angle() - k, near_null() + k, angle() + k}, "wrapped"});
  }
  return out;
}

}  // namespace dpcheck::tests
