#pragma once
// The AP-101's short arithmetic over arrays in AVX2 lanes, chosen at run time, each function
// held to the scalar emulator it replaces: the add, subtract and multiply, eight words an
// instruction; and the LOS test's stages over arrays of 3-vectors, which the variants'
// batched decision (Ops::decide, variants/building_blocks.hpp) composes: MV6S3 (matvec, and
// matvec_each with a matrix a vector), VV6S3 against a limit (dot_exceeds), SQRT as coded,
// VV9S3 (abval), VV10S3 (unit), VX6S3 (cross) and the cross-product test fused (cross_test);
// and the 3x3 product with a matrix pair an element (matmul_each), for the Monte Carlo's
// chains. The add, subtract and multiply alone serve tests and benchmarks.
//
// The contract is the scalar loop's: add(x, y, out) leaves out[i] == x[i] + y[i] for every i,
// bit for bit as hfp32's own operator gives it, counts the same underflow and significance
// events, and takes the same program interrupt (ExponentOverflow) at the same element, with
// the elements before it written and their events counted; so for every stage. How: blocks
// of eight in lanes (32 for SQRT, ABVAL, UNIT and the fused test, whose four chains run side
// by side); a block in which any lane underflows, overflows, has an operand that is neither
// normalized nor a true zero, or (the stages decided in binary64) cannot be settled within
// its margin is done again by the scalar routine, from its start, before anything of it is
// stored or counted; so is the tail after the last whole block, and every element under a
// policy the lanes do not model (AddPolicy::wide for the short adds; the idealized SQRT,
// UNIT and cross product). out may be x or y (each block is read before it is written), not
// a partial overlap of them.
//
// Held to the scalar routines over 10^6 (10^7, label flight-long) operands an operation or
// stage and every directed case, on both paths (tests/flight/test_hfp_lanes.cpp,
// test_hfp_lanes_los.cpp).
#include <cstdint>
#include <span>

#include "flight/hfp.hpp"
#include "flight/hfp_eigen.hpp"

namespace dpcheck::flight::lanes {

/// automatic: the widest lanes the processor has (AVX2 for the short format; AVX-512 or AVX2
/// for the long format's decisions, flight/hfp_long_lanes.hpp), the scalar operator otherwise;
/// avx2: the AVX2 lanes even where wider ones exist (for the short format the same as
/// automatic), so that tests hold both; scalar: the scalar operator always (the reference the
/// lanes are held to).
enum class Path { automatic, avx2, scalar };

/// Whether this processor runs the lanes (AVX2).
bool avx2_available();

/// This thread's blocks, counted in eights (a block of 32 is four): done in lanes, and redone
/// by the scalar routine because a lane was special. (The tail and Path::scalar are not
/// blocks.)
struct Counts {
  std::uint64_t lane_blocks = 0, scalar_blocks = 0;
  /// Single elements of a lanes block left to the scalar path (cross_test: a pair whose
  /// decision the lanes could not settle).
  std::uint64_t patched = 0;
  /// The long format's decisions (flight/hfp_long_lanes.hpp), counted in elements: settled in
  /// lanes, and left open to the scalar routine.
  std::uint64_t long_settled = 0, long_open = 0;
};
Counts& counts();

/// out[i] = x[i] + y[i] for i < out.size(); x and y at least as long as out.
void add(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);
/// out[i] = x[i] - y[i].
void sub(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);
/// out[i] = x[i] * y[i].
void mul(std::span<const hfp32> x, std::span<const hfp32> y, std::span<hfp32> out,
         Path path = Path::automatic);

/// Short 3-vectors and 3x3 matrices, as the variants hold them.
using Vec3s = Eigen::Matrix<hfp32, 3, 1>;
using Mat3s = Eigen::Matrix<hfp32, 3, 3>;

/// 3-vectors held as three columns of words, element i being (x[i], y[i], z[i]): how the
/// variants' batched stages pass end points on (variants/building_blocks.hpp), so that no
/// stage re-interleaves them. Each stage below that takes Columns computes exactly what its
/// Vec3s form computes (the same blocks, loaded and stored by column).
struct Columns {
  hfp32* x;
  hfp32* y;
  hfp32* z;
};

/// out[i] = m * in[i] for i < out.size(), bit for bit as the scalar product gives it
/// (flight/hfp_eigen.hpp: MV6S3, row i = (m_i0 v0 + m_i1 v1) + m_i2 v2, short multiplies and
/// guard-digit adds), with the same events and the same interrupt at the same element. Lanes:
/// eight vectors a block under AddPolicy::guard_digit; a block with a special lane (a matrix
/// entry or component neither normalized nor a true zero, an exponent out of range) is done
/// again by the scalar product. out may be in. A matrix entry that is a true zero or the unit
/// X'41100000' (six of the nine in either DP matrix) takes its product by the format's
/// identities, 0 v = 0 and 1 v = v, and a sum with a zero product by x + 0 = x, the zero
/// sums among them counted as significance events as the full sum counts them: the same
/// words and events for fewer operations.
void matvec(const Mat3s& m, std::span<const Vec3s> in, std::span<Vec3s> out,
            Path path = Path::automatic);
/// The same into columns, for in.size() vectors.
void matvec(const Mat3s& m, std::span<const Vec3s> in, Columns out, Path path = Path::automatic);

/// The same with a matrix a vector: out[i] = m[i] * in[i] for in.size() vectors (m at least
/// as long), each the scalar product with its events, the interrupt at the same element. Lanes:
/// eight vectors a block, each lane's matrix entries gathered, every product and sum formed (no
/// identities: the entries differ from lane to lane), under AddPolicy::guard_digit; a block
/// with a special lane is done again by the scalar product. For the Monte Carlo's end points,
/// each trial with its own TNB_CL chain (analysis/monte_carlo.cpp).
void matvec_each(std::span<const Mat3s> m, std::span<const Vec3s> in, Columns out,
                 Path path = Path::automatic);

/// out[i] = a[i] * b[i] for i < out.size(): the scalar 3x3 product (flight/hfp_eigen.hpp,
/// coefficient (r, c) = (a_r0 b_0c + a_r1 b_1c) + a_r2 b_2c), bit for bit, with its events
/// and the interrupt at the same element. Lanes: eight products a block under
/// AddPolicy::guard_digit, a block with a special lane redone by the scalar product. out may
/// be a or b. For the Monte Carlo's gimbal chains, one a trial.
void matmul_each(std::span<const Mat3s> a, std::span<const Mat3s> b, std::span<Mat3s> out,
                 Path path = Path::automatic);

/// out[i] = 1 if u[i].dot(v[i]) > t else 0, as hfp32's dot product (VV6S3: exact products,
/// long adds under the thread's AddPolicy, stored short) and comparison decide it, with the
/// same events (a long sum of zero: significance) and the same interrupt at the same element.
///
/// Lanes, without forming the long sums: the products are exact in binary64, and for t > 0
/// the stored-short sum exceeds t exactly when the long sum L reaches t+ = t.next_up() (the
/// truncation is monotone and t+ has six digits). L differs from the exact sum S by less
/// than 2^-46.9 P, P the largest product magnitude, 16^(e-1) <= P < 16^e: two long adds,
/// each of operands below 16^(e+1) and a result below 16^(e+1), lose under one unit of the
/// guard digit in the alignment (16^(e-15), then 16^(e-14)) and under one unit of the 14th
/// digit in the truncation (16^(e-13) each; policy wide loses only this), in all under
/// 2.07 * 16^(e-13) <= 2.07 * 16^-12 P. Binary64's two roundings of S add under 2^-50.6 P,
/// and the comparisons' own rounding under 2^-51.4 P. A lane is decided when S, less or more
/// than B = 2^-44 P (six times the sum of these), lies on one side of t+; it is left to the
/// scalar path when it lies within B of t+ or of zero (where a long sum may vanish). Components
/// need characteristics X'30'..X'50' (magnitudes 16^-17 .. 16^16) or a true zero, so no product or
/// sum leaves the exponent range; t needs the same and t > 0, or t = 0 (t+ is then the least
/// positive value, 16^-65, and the decision whether L > 0).
void dot_exceeds(std::span<const Vec3s> u, std::span<const Vec3s> v, hfp32 t,
                 std::span<std::uint8_t> out, Path path = Path::automatic);
/// The same on vectors held in columns (out.size() of them).
void dot_exceeds(Columns u, Columns v, hfp32 t, std::span<std::uint8_t> out,
                 Path path = Path::automatic);

/// out[i] = sqrt(x[i]) under the thread's SqrtModel: HAL/S SQRT as coded (flight/halsrt.hpp)
/// in lanes, instruction by instruction (its fixed-point seed with DR toward zero, the two
/// short divides through binary64 settled exactly, the unit added by the rule for any
/// operands), bit for bit with the same events and interrupt; SqrtModel::exact_truncated
/// and blocks (32 arguments) with a special lane (a negative argument, one neither
/// normalized nor a true zero) by the scalar routine.
void sqrt(std::span<const hfp32> x, std::span<hfp32> out, Path path = Path::automatic);

/// out[i] = hal_abval(v[i]) (VV9S3: squares by MER, short sums in the order x, y, z, SQRT):
/// lanes under SqrtModel::as_coded and AddPolicy::guard_digit, the scalar routine otherwise.
void abval(std::span<const Vec3s> v, std::span<hfp32> out, Path path = Path::automatic);

/// out[i] = hal_unit(v[i]) (VV10S3 under UnitModel::as_coded: exact squares summed long in
/// the order z, y, x, SQRT of the short part, each component divided by it): lanes, 32
/// vectors a block, under UnitModel::as_coded, SqrtModel::as_coded and AddPolicy::guard_digit
/// (flight/hfp_lanes.cpp, unit_block: the long sum decided in binary64 as dot_exceeds's is);
/// the scalar routine otherwise and for a block it cannot settle. out may be v.
void unit(std::span<const Vec3s> v, std::span<Vec3s> out, Path path = Path::automatic);
/// The same in place on n vectors held in columns.
void unit(Columns v, std::size_t n, Path path = Path::automatic);

/// out[i] = hal_cross(u[i], v[i]) (VX6S3 under CrossModel::as_coded: each component the long
/// difference of two exact ME products, stored short). Lanes: the products are exact in
/// binary64 and the stored word is the truncation of their rounded difference d when d - B,
/// d and d + B truncate alike, B = 2^-45 P for the larger product P (one long add errs by
/// under 1.01 * 16^-12 P, binary64 by 2^-52 P); a block with a lane where they do not, with
/// |d| <= B, or with a component outside X'30'..X'50' (and not a true zero) is done by the
/// scalar routine. Equal products give a true zero and a significance event, as the long
/// subtract does. CrossModel::short_ops: the scalar routine. (B is needed: for 1 - X'3B281000'
/// X'40663D81' = 1 - (16^8 + 1) 16^-14 the long difference is X'40FFFFFE...' and binary64's rounded
/// one 1 - 2^-24, whose word is X'40FFFFFF'; tests/flight/test_hfp_lanes_los.cpp holds that pair,
/// and a zero margin fails it.)
void cross(std::span<const Vec3s> u, std::span<const Vec3s> v, std::span<Vec3s> out,
           Path path = Path::automatic);

/// out[i] = 1 if hal_abval(hal_cross(u[i], v[i])) < sin_tol && u[i].dot(v[i]) > 0, else 0:
/// the cross-product LOS test's routines (VX6S3, VV9S3, VV6S3), with the dot product's
/// events only where the sine passed, as && evaluates it. Lanes, 32 pairs a block, fused
/// (the components converted once for the cross and the dot products), under
/// CrossModel::as_coded, SqrtModel::as_coded, AddPolicy::guard_digit and a sin_tol with a
/// characteristic in X'30'..X'50'; each routine decided as cross, abval and dot_exceeds
/// decide it. A pair the lanes cannot settle is the scalar test's alone (Counts::patched),
/// a block with a special lane the scalar test's whole.
void cross_test(std::span<const Vec3s> u, std::span<const Vec3s> v, hfp32 sin_tol,
                std::span<std::uint8_t> out, Path path = Path::automatic);
/// The same on vectors held in columns (out.size() of them).
void cross_test(Columns u, Columns v, hfp32 sin_tol, std::span<std::uint8_t> out,
                Path path = Path::automatic);

}  // namespace dpcheck::flight::lanes
