#pragma once
// The Wilson score interval for a binomial proportion (E. B. Wilson, JASA 22, 1927): unlike
// the normal approximation it stays inside [0, 1] and is honest at 0 and n successes.
#include <cmath>
#include <cstdint>

namespace dpcheck::analysis {

/// z for a two-sided 95 % interval: the 0.975 quantile of the standard normal.
inline constexpr double kZ95 = 1.959963984540054;

struct Proportion {
  double p = 0, lo = 0, hi = 0;
};

inline Proportion wilson(std::int64_t k, std::int64_t n, double z = kZ95) {
  if (n <= 0) return {0, 0, 1};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {p, std::fmax(0.0, centre - half), std::fmin(1.0, centre + half)};
}

}  // namespace dpcheck::analysis
