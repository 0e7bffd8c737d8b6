#pragma once
// The HAL/S run-time routines the variants' HAL/S form calls, emulated instruction by
// instruction on the AP-101's arithmetic (flight/hfp.hpp). Written from a reading of the
// run-time library's assembler sources (Virtual AGC, yaShuttle/Source Code/PASS.REL32V0/
// RUNASM/: SQRT, VV9S3, VV10S3, VX6S3, DSQRT, VV10D3 with its entry VV9D3, VX6D3); no code
// is taken from them.
//
//   SQRT    x = 16^(2P-Q) M, 1/16 <= M < 1. A fixed-point seed y0 = 16^P 4^-Q (A - B/(C+M))
//           formed in the general registers (LFXR, SLDL, SLL, SRA, A, L, DR, A, AR, LFLR;
//           the Q = 1 constants are A/4 and B/4), then y1 = (x/y0 + y0) 0.5 (DER, AER, MER),
//           q = x/y1 (DER), one unit of the last digit with y0's characteristic added to y1
//           (NHI, A ROUND, LFLR, AER), and y2 = q + ((y1 + unit) - q) 0.5 (SER, MER, AER).
//   VV9S3   ABVAL(V): x^2, y^2, z^2 by MER, summed short by AER in the order x, y, z, SQRT.
//   VV10S3  UNIT(V): z^2, y^2, x^2 by MER, summed long by AEDR from a cleared F0 (SEDR), SQRT
//           of the short part, then each component divided by the magnitude (DER, STE).
//   VX6S3   U*V (cross product): each component a long difference (SEDR) of two exact ME
//           products, stored short (STE).
//   DSQRT   (flight/halsrt_long.cpp) x = 16^e (M + ...), M the short part's fraction. A seed
//           (A M + B) M + C in halfword fixed point (LR, MH, AH, MR, AH; A, B, C by M below or
//           from 0.25), shifted by 5 or 7 (the count in R6) under the characteristic
//           64 + ceil(e/2) (AHI, SLDL, XHI, SLL, SRL, NHI, OR, LFLR); X2 = (x/X1 + X1) 0.5 short
//           (DER, AER, ME); X3 = X2 + (x - X2 X2) / (X2 + X2) (MER, SEDR long, AER, DER short
//           on the residual's leading word, its trailing word left in F1, AEDR long); the low
//           word ANDed with X'FFC00000' (LFXR, N, LFLR): 24 + 10 fraction bits.
//   VV9D3   ABVAL(V) of a long 3-vector: MEDR squares summed by AEDR from a cleared F0 in the
//           order z, y, x, DSQRT.
//   VV10D3  UNIT(V): VV9D3's magnitude, its long reciprocal (QDEDR), each component times it
//           (MEDR, STED).
//   VX6D3   U*V of long 3-vectors: long products (MED), long difference (SEDR), stored long.
//
// The selections (flight::Policy: sqrt, unit, cross) keep the idealized forms available as
// named alternatives; assumptions() lists what the emulation assumes where the sources
// leave an instruction's AP-101 meaning open.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "flight/hfp.hpp"
#include "flight/hfp_eigen.hpp"

namespace dpcheck::flight {

/// The AP-101 fixed-point divide DR as SQRT uses it: a 32-bit fraction dividend (binary
/// point after bit 0) over a 32-bit fraction divisor, the quotient a 32-bit fraction in the
/// dividend's register. How the quotient's last bit is formed is not in the sources read.
enum class FixedDivide {
  toward_zero,  ///< truncated toward zero, as S/360 D/DR (default)
  floor,        ///< toward minus infinity (a two's-complement quotient left uncorrected)
  nearest,      ///< rounded to nearest, half away from zero
};
std::string_view name(FixedDivide d);  ///< "toward-zero", "floor", "nearest"

/// SQRT's constants (ADATA), each pair indexed by Q (the characteristic's last bit): the
/// second word of a pair is reached by LA R1,2(R1) (two halfwords on: the AP-101 addresses
/// halfwords). Shared by the scalar routine and its lanes (flight/hfp_lanes.cpp).
namespace sqrt_data {
inline constexpr std::uint32_t kA[2] = {0x21AE7D00u, 0x206B9F40u};  // A, A/4 at bit 7, + X'20'
inline constexpr std::uint32_t kB[2] = {0xFF5B02F1u, 0xFFD6C0BDu};  // -B/2, -B/8 at bit 7
inline constexpr std::uint32_t kC[2] = {0x35CFC610u, 0x75CFC610u};  // C/2, C/2 + X'40'
inline constexpr std::uint32_t kFhalf = 0x40800000u;                // E'0.5'
inline constexpr std::uint32_t kRound = 0x00000001u;                // ROUND
}  // namespace sqrt_data

/// SQRT's intermediate words, for tests and traces.
struct SqrtSteps {
  std::uint32_t seed = 0;    ///< y0, the word LFLR F1,R6 loads
  std::uint32_t y1 = 0;      ///< after the first Newton pass (MER F0,F3, used short)
  std::uint32_t q = 0;       ///< x / y1 (DER F2,F0)
  std::uint32_t unit = 0;    ///< the ROUND word: y0's characteristic, fraction X'000001'
  std::uint32_t result = 0;  ///< y2 (AER F0,F2)
};

/// HAL/S SQRT as coded, every intermediate word. x = 0 gives 0 (the routine's exit for a
/// zero argument); a negative x throws InvalidOperand (the routine's AERROR 5).
SqrtSteps sqrt_steps(const hfp32& x, FixedDivide divide = FixedDivide::toward_zero);
/// HAL/S SQRT as coded with the fixed-point divide read as `divide`.
hfp32 sqrt_as_coded(const hfp32& x, FixedDivide divide);

/// How DSQRT's MR R5,R7 (R1 odd) multiplies: the AP-101 PoO's "only the most significant 32
/// bits of the product" of two 32-bit fractions, or bits 0-15 of each register only (as one
/// public AP-101S emulator does).
enum class FixedMultiply { full_word, halfword };
std::string_view name(FixedMultiply m);  ///< "full-word", "halfword"
/// What DSQRT's SEDR F0,F2 subtracts after MER F2,F4: the exact 12-digit product in the pair
/// F2:F3, or only its short part (F3 taken as zero).
enum class SquareProduct { long_pair, short_part };
std::string_view name(SquareProduct s);  ///< "long", "short"
/// A reading of DSQRT's instructions where the sources leave them open (RT-MR, RT-MER).
struct DsqrtReading {
  FixedMultiply mr = FixedMultiply::full_word;
  SquareProduct square = SquareProduct::long_pair;
};

/// DSQRT's intermediate words, for tests and traces.
struct DsqrtSteps {
  bool upper_range = false;     ///< the coefficients for M >= 0.25 (LA R2,1(R2) taken)
  std::uint32_t quadratic = 0;  ///< R5 after AH R5,C: (A M + B) M + C, a 32-bit fraction
  std::uint32_t seed = 0;       ///< X1, the word LFLR F2,R6 loads
  std::uint32_t x2 = 0;         ///< X2, after ME F4,HALF
  std::uint64_t residual = 0;   ///< F0:F1 after SEDR F0,F2: x - X2 X2
  std::uint32_t twice = 0;      ///< F2 after AER F2,F2: X2 + X2
  std::uint32_t quotient = 0;   ///< F0 after DER F0,F2
  std::uint64_t corrected = 0;  ///< F0:F1 after AEDR F0,F4, before the mask
  std::uint64_t result = 0;     ///< F0:F1 after LFLR F1,R6
};

/// HAL/S DSQRT as coded, every intermediate word. x = 0 gives 0; a negative x throws
/// InvalidOperand (the routine's AERROR 5, as SQRT: the flight routine's fixup would go on
/// with |x|, which is DSQRT(-x)).
DsqrtSteps dsqrt_steps(const hfp64& x, DsqrtReading reading = {});
/// HAL/S DSQRT as coded under `reading`.
hfp64 dsqrt_as_coded(const hfp64& x, DsqrtReading reading);

using Vec3s = Eigen::Matrix<hfp32, 3, 1>;
using Vec3d = Eigen::Matrix<hfp64, 3, 1>;

/// VV9S3, ABVAL(V) of a short 3-vector, with the thread's SqrtModel.
hfp32 vv9s3_abval(const Vec3s& v);
/// VV10S3, UNIT(V) of a short 3-vector, with the thread's SqrtModel. A zero magnitude
/// throws DivideByZero (the routine's AERROR 28).
Vec3s vv10s3_unit(const Vec3s& v);
/// VX6S3, the cross product U*V of short 3-vectors.
Vec3s vx6s3_cross(const Vec3s& u, const Vec3s& v);

// The forms the variants call (found by argument-dependent lookup for hfp32 vectors; every
// other scalar uses variants/building_blocks.hpp's generic forms). Each follows the thread's
// Policy: the run-time routine as coded by default, the idealized form as the alternative.
/// HAL/S UNIT(V): VV10S3, or V / sqrt(V.V) through VV6S3 (UnitModel::vv6_dot).
Vec3s hal_unit(const Vec3s& v);
/// HAL/S ABVAL(V): VV9S3 (its sum is the idealized form's, so only SqrtModel selects).
hfp32 hal_abval(const Vec3s& v);
/// HAL/S U*V: VX6S3, or short products and short subtract (CrossModel::short_ops).
Vec3s hal_cross(const Vec3s& u, const Vec3s& v);

/// VV9D3, ABVAL(V) of a long 3-vector, with the thread's SqrtModel.
hfp64 vv9d3_abval(const Vec3d& v);
/// VV10D3, UNIT(V) of a long 3-vector, with the thread's SqrtModel. A zero magnitude throws
/// DivideByZero (the routine's AERROR 28).
Vec3d vv10d3_unit(const Vec3d& v);
/// VX6D3, the cross product U*V of long 3-vectors.
Vec3d vx6d3_cross(const Vec3d& u, const Vec3d& v);
/// HAL/S UNIT(V) of a DOUBLE 3-vector: VV10D3, or V / sqrt(V.V) through VV6D3.
Vec3d hal_unit(const Vec3d& v);
/// HAL/S ABVAL(V): VV9D3 (only SqrtModel selects, as for SCALAR).
hfp64 hal_abval(const Vec3d& v);
/// HAL/S U*V: VX6D3 (the long products and difference of the idealized form as well).
Vec3d hal_cross(const Vec3d& u, const Vec3d& v);

/// One modelling assumption of the emulated routines, for the report's register.
struct RuntimeAssumption {
  std::string id;
  std::string what;
  std::string source;
  std::string alternatives;
};
/// The assumptions the routines rest on (ids RT-...).
std::vector<RuntimeAssumption> runtime_assumptions();

}  // namespace dpcheck::flight
