#pragma once
// The analyses' random inputs and their truth: a deterministic sampler of directions and
// star pairs in mp50, and the angle between two stored vectors from the oracle at 80
// digits. Shared by Figure 2's simulation and the variant comparison (verify/); no
// configuration, no variant.
#include <array>
#include <cstdint>
#include <random>
#include <string_view>

#include "oracle/backends.hpp"
#include "oracle/real_vec.hpp"
#include "variants/types.hpp"

namespace dpcheck::analysis {

using variants::Mp;

/// A direction in mp50: the analyses draw in Mp and round into each scalar type once.
using MpVec = std::array<Mp, 3>;

/// The analyses' random numbers. Same seed → same numbers on every platform: the engine is
/// std::mt19937_64 (fully specified by the standard), uniforms are built from its bits by
/// hand (std::uniform_real_distribution is implementation-defined), and everything after
/// is IEEE-exact double arithmetic or Boost's software arithmetic in Mp.
class PairSampler {
 public:
  explicit PairSampler(std::uint64_t seed) : gen_(seed) {}
  /// Uniform on [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform on the unit sphere: a point drawn uniformly in the ball (rejection from the
  /// cube, in double), normalised in Mp.
  MpVec unit_vector();
  /// Uniform among the unit vectors perpendicular to unit vector u (in Mp).
  MpVec perpendicular(const MpVec& u);
  /// cos ρ·u + sin ρ·w (u, w orthonormal), in Mp.
  static MpVec turned(const MpVec& u, const MpVec& w, const Mp& rho);

 private:
  std::mt19937_64 gen_;
};

/// v with each component rounded once to double.
std::array<double, 3> to_double(const MpVec& v);

/// A seed for one analysis, derived from the run seed by a stable hash of its name.
std::uint64_t analysis_seed(std::uint64_t run_seed, std::string_view analysis);

/// The angle between two vectors, in radians, from the oracle's atan2(|a×b|, a·b) at its
/// 80-digit MPFR rung (oracle::MpfrRung<1>), inputs taken exactly.
/// Far more digits than any variant's error needs; oracle::pair certifies the same
/// quantity at ~1 ms per pair, which the analyses use only for their worst cases.
using TruthReal = oracle::MpfrRung<1>;
inline constexpr int kTruthDigits = 80;
TruthReal true_angle(const std::array<double, 3>& u, const std::array<double, 3>& v);
TruthReal true_angle(const oracle::RVec3<TruthReal>& u, const oracle::RVec3<TruthReal>& v);

/// x exactly in TruthReal (its 268 bits hold Mp's mantissa). Mp's str() prints max_digits10
/// digits, which read back to x but are not its exact value.
TruthReal to_truth(const Mp& x);

}  // namespace dpcheck::analysis
