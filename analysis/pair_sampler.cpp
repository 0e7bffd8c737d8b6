#include "analysis/pair_sampler.hpp"

#include <limits>

#include "oracle/oracle.hpp"
#include "properties/seed_hash.hpp"

namespace dpcheck::analysis {

namespace sampler_detail {
double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}  // namespace sampler_detail

double PairSampler::uniform01() { return static_cast<double>(gen_() >> 11) * 0x1p-53; }

MpVec PairSampler::unit_vector() {
  for (;;) {
    const std::array<double, 3> p{2 * uniform01() - 1, 2 * uniform01() - 1, 2 * uniform01() - 1};
    const double r2 =
        sampler_detail::dot3(p, p);  // exact enough to decide: it only selects, never scales
    // Inside the ball the direction is uniform; the inner cut keeps it away from the
    // origin and, being spherical, keeps it uniform.
    if (r2 > 1 || r2 < 1.0 / 16) continue;
    const MpVec m{Mp(p[0]), Mp(p[1]), Mp(p[2])};
    const Mp n = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    return {m[0] / n, m[1] / n, m[2] / n};
  }
}

MpVec PairSampler::perpendicular(const MpVec& u) {
  for (;;) {
    // The projection of a uniform direction onto u's normal plane is uniform in angle
    // around u by symmetry; rejecting short projections is symmetric too.
    const MpVec w = unit_vector();
    const Mp d = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
    const MpVec p{w[0] - d * u[0], w[1] - d * u[1], w[2] - d * u[2]};
    const Mp n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    if (n2 < Mp(1) / 16) continue;
    const Mp n = sqrt(n2);
    return {p[0] / n, p[1] / n, p[2] / n};
  }
}

MpVec PairSampler::turned(const MpVec& u, const MpVec& w, const Mp& rho) {
  const Mp c = cos(rho), s = sin(rho);
  return {c * u[0] + s * w[0], c * u[1] + s * w[1], c * u[2] + s * w[2]};
}

std::array<double, 3> to_double(const MpVec& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}

std::uint64_t analysis_seed(std::uint64_t run_seed, std::string_view analysis) {
  return properties::mix_seed(run_seed, {analysis});
}

TruthReal to_truth(const Mp& x) {
  // Mp's mantissa (std::numeric_limits<Mp>::digits bits) in 64-bit chunks: scaling by
  // powers of two and removing an integer part are exact in binary floating point.
  static_assert(std::numeric_limits<Mp>::digits <= 4 * 64);
  if (x == 0) return TruthReal(0);
  int e = 0;
  Mp m = frexp(abs(x), &e);  // [1/2, 1)
  TruthReal r = 0;
  for (int i = 1; i <= 4 && m != 0; ++i) {
    m = ldexp(m, 64);
    const Mp chunk = trunc(m);
    m -= chunk;
    r += ldexp(TruthReal(chunk.convert_to<unsigned long long>()), -64 * i);
  }
  r = ldexp(r, e);
  return x < 0 ? TruthReal(-r) : r;
}

TruthReal true_angle(const oracle::RVec3<TruthReal>& u, const oracle::RVec3<TruthReal>& v) {
  return oracle::angle_between(u, v);
}

TruthReal true_angle(const std::array<double, 3>& u, const std::array<double, 3>& v) {
  return true_angle(oracle::RVec3<TruthReal>{TruthReal(u[0]), TruthReal(u[1]), TruthReal(u[2])},
                    oracle::RVec3<TruthReal>{TruthReal(v[0]), TruthReal(v[1]), TruthReal(v[2])});
}

}  // namespace dpcheck::analysis
