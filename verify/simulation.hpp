#pragma once
// The inputs every verify analysis shares (TOL12 per case, the δ grids, a deterministic
// pair sampler) and the simulation behind Figure 2's ε_mean, which the memo does not
// describe (FACTS.md, "Not in the memo"): its definition is simulation_definition().
#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "oracle/backends.hpp"
#include "oracle/oracle.hpp"
#include "oracle/real_vec.hpp"
#include "variants/types.hpp"
#include "verify/config.hpp"

namespace dpcheck::verify {

using variants::Mp;

/// Called between the steps of a long analysis: step name, steps done, steps in all.
using AnalysisProgress = std::function<void(std::string_view step, int done, int total)>;

/// Digits requested from the oracle by the analyses: 45 so that TOL12 handed to an mp50
/// variant, and the references its results are compared with, carry more digits than it.
inline constexpr int kOracleDigits = 45;

/// The oracle's tolerance for a configured case (TOL12 or λ_ideal, exactly as written).
oracle::Tolerance tolerance_of(const TolCaseConfig& tc);

/// TOL12 as an exact decimal for the variants: the configured text, or for a case given as
/// λ_ideal the oracle's certified cos(λ_ideal · interval) to kOracleDigits digits.
std::string tol12_decimal(const TolCaseConfig& tc, const std::string& interval_s);

/// The oracle's eqs. (1)-(5) at δ (decimal text) for one case, kOracleDigits digits.
oracle::MemoAnswer memo_at(const std::string& delta_decimal, const TolCaseConfig& tc,
                           const std::string& interval_s);

/// n decimals from 0 to delta_max inclusive, evenly spaced (Figure 3's linear axis). Each
/// text, rounded to 15 significant digits, is the exact δ handed to oracle and variants.
std::vector<std::string> linear_delta_grid(const std::string& delta_max, int n);

/// Decades the log-scaled figures span below delta_max.
inline constexpr int kLogDecades = 3;
/// n decimals from delta_max·10^-kLogDecades to delta_max, evenly spaced in log δ
/// (Figures 1 and 2), 15 significant digits each.
std::vector<std::string> log_delta_grid(const std::string& delta_max, int n);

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

/// The simulation's star pairs, independent of δ (the same pairs are run at every δ, so
/// the Figure 2 curve is free of sampling noise between its points).
struct StarPair {
  std::array<double, 3> u;  ///< first end point, nav base, before the DP matrix
  std::array<double, 3> v;  ///< last end point
  double true_angle_rad;    ///< the angle between u and v as stored (see true_angle)
};

/// Angle ρ_ref below which the simulation draws true LOS angles: the reference case's ideal
/// limit acos(TOL12) = λ_ideal · interval (eq. (4)), from the oracle.
Mp simulation_rho_ref(const Config& c);

/// simulation_pairs pairs: u uniform on the sphere, direction of motion uniform around u,
/// true angle uniform on [0, rho_ref]; drawn in Mp, stored rounded to double.
std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref);

/// Figure 2's simulated LOS-rate test error at one δ.
struct SimulationPoint {
  std::string delta_decimal;
  double delta_rad = 0;
  int pairs = 0;
  double mean_error_rad = 0;  ///< ε_mean
  double max_error_rad = 0;
  int cosines_above_one = 0;  ///< pairs whose computed cosine exceeded 1 (angle read as 0)
  double fraction_above_one = 0;
  /// ε_mean over the pairs whose computed cosine stayed <= 1 (0 when there are none).
  double mean_error_unclamped_rad = 0;
};

/// The variant the simulation runs: the flight software as built.
inline constexpr std::string_view kAsBuiltVariant = "approx_dp";

/// Runs the pairs through approx_dp in double at each δ (decimal text).
std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress = {});

/// The simulation's definition in words, with its parameters, for the caption of Figure 2.
std::string simulation_definition(const Config& c, const Mp& rho_ref);

}  // namespace dpcheck::verify
