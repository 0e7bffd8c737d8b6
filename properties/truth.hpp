#pragma once
// Ground truth for one pass case, derived from the oracle's formulas (oracle/memo_equations.hpp,
// oracle/real_vec.hpp) for the exact input values of the case (already rounded into the
// scalar under test, so truth and variant see the same numbers).
//
// Precision and proof. Certifying every quantity of every case through oracle::certify (to
// a decimal) would cost milliseconds per case, so each truth is evaluated once on Arb balls
// (oracle/ball.hpp) at kProofBits, which enclose the exact value of every quantity; a truth
// is `certified` when every enclosure is finite and its radius at most kProofRadius = 1e-60
// (all quantities are at most 4 in magnitude), and each quantity is then stored in
// Hi = MpfrRung<1> (80 decimal digits, ~268 bits) as its ball's midpoint rounded to nearest:
// within 1e-60 + 2^-269 * 4 of the exact value, proven. An enclosure that is too wide gets
// one more evaluation at 4 * kProofBits; a truth still not certified is discarded by the
// properties, not judged. The smallest tolerance any property compares against is of the
// order of the unit roundoff of Mp (cpp_bin_float<50>, ~1e-50), so a certified truth is
// exact to ten orders of magnitude below every tolerance. (Until issue 23 the truth was
// evaluated in MPFR at 80 and at 160 digits and "certified" when the two agreed to 1e-60:
// an agreement, not a proof, and ten times the cost.)
//
// Caching. Each truth is computed once per distinct input and kept in a process-wide
// cache keyed by the exact bits of the inputs (so float-rounded cases, whose bits differ,
// get their own entries), shared by every property, variant and scalar in the process.
// The caches are guarded by a mutex: safe to call from several threads, though the
// driver is single-threaded. A cache is cleared when it reaches kCacheLimit entries;
// callers hold shared_ptrs, so clearing never invalidates a truth in use.
#include <array>
#include <cstddef>
#include <memory>
#include <string>

#include "oracle/backends.hpp"
#include "oracle/real_vec.hpp"
#include "properties/pass_case.hpp"
#include "variants/types.hpp"

namespace dpcheck::properties::truth {

using Hi = oracle::MpfrRung<1>;
using HiVec = oracle::RVec3<Hi>;
inline constexpr int kHiDigits = 80;
/// The largest enclosure radius of a certified quantity (absolute).
inline constexpr double kProofRadius = 1e-60;
/// The balls' working precision: Hi's 268 bits and 32 guard bits, so that a midpoint carries
/// more bits than Hi keeps and the radius (about 2^-290 per operation, times the operations'
/// conditioning) stays far below kProofRadius.
inline constexpr long kProofBits = 300;
inline constexpr std::size_t kCacheLimit = 1 << 16;

/// Truth about the pair (U, V) = samples 1 and 21 and the test limit.
struct PairTruth {
  bool certified = false;
  std::string note;   ///< which quantity failed to certify
  Hi delta, d2;       ///< δ, δ²
  Hi t, one_minus_t;  ///< TOL12 and 1 − TOL12 (exact: Sterbenz)
  Hi nu, nv;          ///< |U|, |V| (the inputs are unit only to their rounding)
  Hi dot, xy;         ///< U·V and U1V1 + U2V2
  Hi theta;           ///< the true LOS angle ρ̄ = angle(U, V) = atan2(|U×V|, U·V)
  Hi cos_theta, sin_theta;
  Hi theta_tol;   ///< acos(TOL12): the ideal test accepts iff ρ̄ < theta_tol (eq. (4))
  Hi sin_tol;     ///< sin(acos TOL12) = sqrt((1 − t)(1 + t))
  Hi theta_eq5;   ///< acos(TOL12/(1 + δ²)): eq. (5)'s limiting angle (memo: the largest accepted)
  Hi theta_max5;  ///< acos((TOL12 − δ²/2)/(1 + δ²/2)): the true largest angle approx_dp
                  ///< accepts, reached by mirror pairs (finding F-2, see props_decisions.cpp)
};

/// Truth that depends on δ only.
struct DeltaTruth {
  bool certified = false;
  std::string note;
  Hi delta;
  Hi eq1;         ///< eq. (1), stable form |δ| − atan|δ|
  Hi sphere_max;  ///< the largest direction error over all unit vectors (finding F-1)
  Hi eq3;         ///< eq. (3), stable form atan(|δ|·sqrt(2 + δ²))
  Hi los_max;     ///< the largest LOS error over all pairs: 2·atan(|δ|/√2) (finding F-2)
};

/// Truth about one measured vector v through the two DP matrices.
struct VectorTruth {
  bool certified = false;
  std::string note;
  HiVec v;             ///< the input, exactly
  HiVec exact;         ///< Δ̄·v, the exact rotation
  Hi norm;             ///< |v|
  Hi approx_norm;      ///< |Δ·v| = sqrt(|v|² + δ²(v1² + v2²)) (memo 2.2, un-unitized)
  Hi direction_error;  ///< angle(Δ·v, Δ̄·v): the memo's ε for this vector
};

std::shared_ptr<const PairTruth> pair(const PassCase& c);
std::shared_ptr<const DeltaTruth> delta(double d);
std::shared_ptr<const VectorTruth> vector(double delta, const std::array<double, 3>& v);

/// The same truths evaluated once at a given ball precision, uncached (for tests: a
/// precision too low to prove kProofRadius gives a truth that is not certified).
PairTruth pair_at(const PassCase& c, long bits);
DeltaTruth delta_at(double d, long bits);
VectorTruth vector_at(double delta, const std::array<double, 3>& v, long bits);

/// A value of a variant's scalar type in Hi, exactly (Hi holds every float, double,
/// long double, Mp and hfp value: 80 digits are ~266 bits, Mp has ~168, hfp64 56).
template <class T>
Hi widen(const T& x);
template <class T>
HiVec widen(const variants::Vec3<T>& v) {
  return {widen(v(0)), widen(v(1)), widen(v(2))};
}
HiVec widen(const std::array<double, 3>& v);

extern template Hi widen<float>(const float&);
extern template Hi widen<double>(const double&);
extern template Hi widen<long double>(const long double&);
extern template Hi widen<variants::Mp>(const variants::Mp&);
extern template Hi widen<variants::hfp32>(const variants::hfp32&);
extern template Hi widen<variants::hfp64>(const variants::hfp64&);

/// Hi rendered with n significant digits, for messages.
std::string str(const Hi& x, int digits = 17);

}  // namespace dpcheck::properties::truth
