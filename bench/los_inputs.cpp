#include "bench/los_inputs.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace dpcheck::bench {
namespace {

using V3 = std::array<double, 3>;

/// Uniform in [0, 1) from the top 53 bits of one word.
double unit_interval(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

V3 on_sphere(std::mt19937_64& g) {
  const double z = 2.0 * unit_interval(g) - 1.0;
  const double phi = 2.0 * std::numbers::pi * unit_interval(g);
  const double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

V3 unitized(const V3& a) {
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / n, a[1] / n, a[2] / n};
}

}  // namespace

std::vector<PairD> make_pairs(std::uint64_t seed, std::size_t n, double max_angle_rad) {
  std::mt19937_64 g(seed);
  std::vector<PairD> out;
  out.reserve(n);
  while (out.size() < n) {
    const V3 u = on_sphere(g);
    const V3 c = cross(u, on_sphere(g));
    // A second direction almost parallel to u gives a badly conditioned axis: draw again.
    if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] < 1e-6) continue;
    const V3 w = unitized(c);
    const double rho = max_angle_rad * unit_interval(g);
    const double cr = std::cos(rho);
    const double sr = std::sin(rho);
    out.push_back({u, {u[0] * cr + w[0] * sr, u[1] * cr + w[1] * sr, u[2] * cr + w[2] * sr}});
  }
  return out;
}

}  // namespace dpcheck::bench
