// The HAL/S run-time routines DSQRT, VV9D3, VV10D3 and VX6D3 (flight/halsrt.hpp), each step
// named by the instruction it emulates, as halsrt.cpp does for the short routines. The general
// registers are 32-bit words; the floating registers are hfp32 words (F0 ... F5 each 32 bits,
// a long value in an even/odd pair).
#include "flight/halsrt.hpp"

namespace dpcheck::flight {

std::string_view name(FixedMultiply m) {
  return m == FixedMultiply::halfword ? "halfword" : "full-word";
}
std::string_view name(SquareProduct s) { return s == SquareProduct::short_part ? "short" : "long"; }

namespace halsrt_long {

// DSQRT's coefficients (ADATA), halfword fractions; the second of each pair, for a mantissa of
// 0.25 or more, is reached by LA R2,1(R2) (one halfword on).
constexpr std::uint16_t kCoefA[2] = {0xAF76u, 0xF5EFu};
constexpr std::uint16_t kCoefB[2] = {0x433Eu, 0x219Fu};
constexpr std::uint16_t kCoefC[2] = {0x0427u, 0x084Du};
constexpr std::uint32_t kHalfWord = 0x40800000u;         // HALF, E'0.5'
constexpr std::uint64_t kLowMask = 0xFFFFFFFFFFC00000u;  // F0 kept whole, F1 AND MSK X'FFC00000'

constexpr std::int32_t signed_word(std::uint32_t w) { return static_cast<std::int32_t>(w); }

/// MH R1,D2: bits 0-15 of R1 times the halfword, both signed fractions; the 32-bit fraction
/// product (exact: 15 + 15 bits and a sign) replaces R1 (AP-101 PoO, Multiply Halfword).
std::uint32_t multiply_halfword(std::uint32_t r1, std::uint16_t h) {
  const std::int64_t p = std::int64_t(signed_word(r1) >> 16) * std::int16_t(h);
  return static_cast<std::uint32_t>(p * 2);
}

/// MR R1,R2 with R1 odd: the most significant 32 bits of the 64-bit fraction product of two
/// 32-bit fractions (AP-101 PoO, Multiply), or (RT-MR's alternative) bits 0-15 of each.
std::uint32_t multiply_register_odd(std::uint32_t r1, std::uint32_t r2, FixedMultiply m) {
  if (m == FixedMultiply::halfword)
    return static_cast<std::uint32_t>(std::int64_t(signed_word(r1) >> 16) *
                                      (signed_word(r2) >> 16) * 2);
  // 31 + 31 fraction bits; the 64-bit fraction has its binary point after bit 0, so its top
  // word is the product over 2^31, floored (two's complement truncation).
  const std::int64_t p = std::int64_t(signed_word(r1)) * signed_word(r2);
  return static_cast<std::uint32_t>(p >> 31);
}

}  // namespace halsrt_long

DsqrtSteps dsqrt_steps(const hfp64& x, DsqrtReading reading) {
  namespace hl = halsrt_long;
  DsqrtSteps s;
  // XR R6,R6; LFLR F4,R6; AER F4,F0: F4 = the short part of x (an add to zero), the condition
  // code set. BNP ERROR: a zero argument exits with F0 unchanged (BZ EXIT); a negative one
  // raises AERROR 5 (the routine would then complement F0 and F4 and go on: DSQRT(|x|)).
  if (x.is_zero()) return s;
  if (x.negative()) throw InvalidOperand("DSQRT: negative argument (HAL/S AERROR 5)");
  hfp32 f4 = hfp32() + to_short(x);
  // START: LFXR R7,F4; AHI R7,X'4100': the characteristic + X'41' in the upper halfword (for
  // characteristics from X'3F' on the sum passes bit 0: a fixed-point overflow, which the
  // routine must run masked, since it would otherwise trap for every argument above 1/16).
  std::uint32_t r7 = f4.bits() + 0x41000000u;
  std::uint32_t r6 = 0;  // XR R6,R6 above
  auto sldl = [&r6, &r7](int n) {
    const std::uint64_t pair = ((std::uint64_t(r6) << 32) | r7) << n;
    r6 = static_cast<std::uint32_t>(pair >> 32);
    r7 = static_cast<std::uint32_t>(pair);
  };
  // SLDL R6,7: R6 = the adjusted characteristic's top seven bits, (c + X'41') / 2 = 64 +
  // ceil(e/2) for e = c - 64: the root's characteristic. R7 = its last bit, then the fraction.
  sldl(7);
  // SLL R6,6; XHI R7,X'8000' (complement the last bit: 1 for an odd exponent); SLDL R6,1:
  // that bit joins R6; R7 = the fraction left-justified.
  r6 <<= 6;
  r7 ^= 0x80000000u;
  sldl(1);
  // SLL R6,17: the characteristic to bits 1-7, the parity bit to bit 14; AHI R6,5: bits 8-15
  // hold the shift count 5 (even exponent) or 7 (odd).
  r6 <<= 17;
  r6 += 0x00050000u;
  // SRL R7,1: R7 = M, the mantissa as a 32-bit fraction (binary point after bit 0).
  r7 >>= 1;
  // LA R2,CONST; CHI R7,X'2000'; BC 2,LESS (AP-101 mask 2: condition code 11, less than);
  // LA R2,1(R2): the coefficients for M >= 0.25.
  const int k = hl::signed_word(r7) < hl::signed_word(0x20000000u) ? 0 : 1;
  s.upper_range = k == 1;
  // LESS: LR R5,R7; MH R5,A; AH R5,B (the halfword with 16 low zeros); MR R5,R7; AH R5,C:
  // R5 = (A M + B) M + C, about sqrt(M) / 4.
  std::uint32_t r5 = r7;
  r5 = hl::multiply_halfword(r5, hl::kCoefA[k]);
  r5 += std::uint32_t(hl::kCoefB[k]) << 16;
  r5 = hl::multiply_register_odd(r5, r7, reading.mr);
  r5 += std::uint32_t(hl::kCoefC[k]) << 16;
  s.quadratic = r5;
  // SRL R5,62: a count field of 56-63 names a register (here R6) whose bits 10-15 hold the
  // count (AP-101S PoO, shift instructions): 5 or 7, i.e. the fraction 4 q or q (M/16 for an
  // odd exponent), truncated to 24 bits below bit 7.
  const unsigned count = (r6 >> 16) & 0x3Fu;
  r5 = count >= 32 ? 0u : r5 >> count;
  // NHI R6,X'FF00' (the upper halfword with 16 low zeros: the count and all below cleared);
  // OR R6,R5; LFLR F2,R6: the seed X1.
  r6 &= 0xFF000000u;
  r6 |= r5;
  const hfp32 f2 = hfp32::raw(r6);
  s.seed = r6;
  // DER F4,F2; AER F4,F2; ME F4,HALF: X2 = (x / X1 + X1) 0.5, short (F4 holds the short
  // part of x). XR R7,R7; LFLR F5,R7: F4:F5 = X2 as a long value, low word zero.
  f4 = f4 / f2;
  f4 = f4 + f2;
  f4 = f4 * hfp32::raw(hl::kHalfWord);
  s.x2 = f4.bits();
  const hfp64 x2 = to_long(f4);
  // LER F2,F4; MER F2,F4: X2 X2 in the pair F2:F3, the exact 12-digit product (RT-MER; the
  // alternative keeps only its short part); SEDR F0,F2: F0:F1 = x - X2 X2, long.
  const hfp64 square =
      reading.square == SquareProduct::long_pair ? exact_product(f4, f4) : to_long(f4 * f4);
  const hfp64 residual = x - square;
  s.residual = residual.bits();
  // LER F2,F4; AER F2,F2: 2 X2, short.
  const hfp32 twice = f4 + f4;
  s.twice = twice.bits();
  // DER F0,F2: a short divide of F0, the residual's high word; F1 keeps the residual's low
  // word, which the long add below reads as the quotient's digits 7-14.
  const auto residual_hi = static_cast<std::uint32_t>(residual.bits() >> 32);
  const auto residual_lo = static_cast<std::uint32_t>(residual.bits());
  const hfp32 q = hfp32::raw(residual_hi) / twice;
  s.quotient = q.bits();
  // AEDR F0,F4: X3 = X2 + (x - X2 X2) / (2 X2), long.
  const hfp64 f0 = hfp64::raw((std::uint64_t(q.bits()) << 32) | residual_lo);
  const hfp64 x3 = f0 + x2;
  s.corrected = x3.bits();
  // LFXR R6,F1; N R6,MSK; LFLR F1,R6: F1 keeps its first 10 bits.
  s.result = x3.bits() & hl::kLowMask;
  return s;
}

hfp64 dsqrt_as_coded(const hfp64& x, DsqrtReading reading) {
  return hfp64::raw(dsqrt_steps(x, reading).result);
}
hfp64 dsqrt_as_coded(const hfp64& x) { return dsqrt_as_coded(x, DsqrtReading{}); }

namespace halsrt_long {

/// VV10D3's MAG, shared by VV9D3: SEDR F0,F0; LOOP (R5 = 3, 2, 1): LED F2,0(R5,R2);
/// MEDR F2,F2; AEDR F0,F2; ACALL DSQRT (the thread's SqrtModel).
hfp64 magnitude(const Vec3d& v) {
  hfp64 f0;
  for (int i = 2; i >= 0; --i) f0 = f0 + v(i) * v(i);
  return sqrt(f0);
}

}  // namespace halsrt_long

hfp64 vv9d3_abval(const Vec3d& v) { return halsrt_long::magnitude(v); }

Vec3d vv10d3_unit(const Vec3d& v) {
  // BAL R6,MAG; SER F3,F3; LER F0,F0; BZ AOUT: AERROR 28, divide by zero.
  const hfp64 mag = halsrt_long::magnitude(v);
  if (mag.is_zero()) throw DivideByZero("VV10D3: UNIT of a zero vector (HAL/S AERROR 28)");
  // LFLI F2,1 (F3 cleared above): F2:F3 = 1; QDEDR F2,F0: the long reciprocal (RT-QDED).
  const hfp64 recip = hfp64(1) / mag;
  // ULOOP (R5 = 3, 2, 1): LED F0,0(R5,R2); MEDR F0,F2; STED F0,0(R5,R1).
  Vec3d u;
  for (int i = 2; i >= 0; --i) u(i) = v(i) * recip;
  return u;
}

Vec3d vx6d3_cross(const Vec3d& u, const Vec3d& v) {
  // Each element: LE, LE (the long operand into a pair), MED (long product), the same for the
  // second product, SEDR, STED: the long products' long difference, stored long.
  Vec3d c;
  c(0) = v(2) * u(1) - v(1) * u(2);
  c(1) = u(2) * v(0) - u(0) * v(2);
  c(2) = u(0) * v(1) - u(1) * v(0);
  return c;
}

Vec3d hal_unit(const Vec3d& v) {
  if (policy().unit == UnitModel::as_coded) return vv10d3_unit(v);
  return v / sqrt(v.dot(v));
}

hfp64 hal_abval(const Vec3d& v) { return vv9d3_abval(v); }

Vec3d hal_cross(const Vec3d& u, const Vec3d& v) {
  if (policy().cross == CrossModel::as_coded) return vx6d3_cross(u, v);
  return u.cross(v);
}

}  // namespace dpcheck::flight
