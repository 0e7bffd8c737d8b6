// The HAL/S run-time routines SQRT, VV9S3, VV10S3 and VX6S3 (flight/halsrt.hpp), each step
// named by the instruction it emulates. Registers are modelled as what they hold: the
// general registers as 32-bit words (AP-101 fullword registers), the floating registers
// as hfp32 (short part) or hfp64 (the long pair).
#include "flight/halsrt.hpp"

namespace dpcheck::flight {

std::string_view name(FixedDivide d) {
  switch (d) {
    case FixedDivide::floor:
      return "floor";
    case FixedDivide::nearest:
      return "nearest";
    case FixedDivide::toward_zero:
      break;
  }
  return "toward-zero";
}

namespace {

using sqrt_data::kA;  // SQRT's constants (flight/halsrt.hpp)
using sqrt_data::kB;
using sqrt_data::kC;
using sqrt_data::kFhalf;
using sqrt_data::kRound;

constexpr std::int32_t as_signed(std::uint32_t w) { return static_cast<std::int32_t>(w); }

/// DR R6,R7 on fractions: (r6 / 2^31) / (r7 / 2^31) as a fraction, i.e. r6 2^31 / r7.
std::int32_t fixed_divide(std::int32_t dividend, std::int32_t divisor, FixedDivide mode) {
  const std::int64_t num = std::int64_t(dividend) * (std::int64_t(1) << 31);
  std::int64_t q = num / divisor;  // C++: toward zero
  const std::int64_t rem = num % divisor;
  if (rem != 0) {
    const bool negative = (num < 0) != (divisor < 0);
    if (mode == FixedDivide::floor && negative) --q;
    if (mode == FixedDivide::nearest) {
      const std::int64_t r2 = 2 * (rem < 0 ? -rem : rem);
      const std::int64_t d = divisor < 0 ? -std::int64_t(divisor) : std::int64_t(divisor);
      if (r2 >= d) q += negative ? -1 : 1;
    }
  }
  return static_cast<std::int32_t>(q);  // |q| < 2^25 for SQRT's operands
}

}  // namespace

SqrtSteps sqrt_steps(const hfp32& x, FixedDivide divide) {
  SqrtSteps s;
  // LER F2,F0; BNP ERROR: a zero argument exits with F0 = 0 (BCB 4,EXIT); a negative one
  // raises AERROR 5.
  if (x.is_zero()) return s;
  if (x.negative()) throw InvalidOperand("SQRT: negative argument (HAL/S AERROR 5)");
  const hfp32 f2 = x;
  // LFXR R7,F0; XR R6,R6; SLDL R6,7: R6 = sign and the characteristic's top six bits,
  // R7 = the characteristic's last bit (Q) and the fraction, left-justified.
  std::uint32_t r7 = x.bits();
  std::uint32_t r6 = 0;
  {
    const std::uint64_t pair = ((std::uint64_t(r6) << 32) | r7) << 7;
    r6 = static_cast<std::uint32_t>(pair >> 32);
    r7 = static_cast<std::uint32_t>(pair);
  }
  // SLL R6,24: the answer's characteristic - (Q + 32), in the characteristic's place.
  r6 <<= 24;
  // LR R7,R7; BCF 5,GORP: Q = 1 is R7 negative (assumption RT-CC: mask 5 branches on zero
  // or positive). AHI R6,X'0100' adds to the upper halfword: 1 to the characteristic.
  // LA R1,2(R1): the second constant of each pair.
  int qi = 0;
  if (as_signed(r7) < 0) {
    r6 += 0x01000000u;
    qi = 1;
  }
  // GORP: LR R5,R6.
  const std::uint32_t r5 = r6;
  // SRA R7,1: M/2 as a fraction, the sign bit (Q) copied into bit 1.
  r7 = static_cast<std::uint32_t>(as_signed(r7) >> 1);
  // A R7,C: + C/2; for Q = 1 the carry out of bit 0 clears the copied Q bits.
  r7 += kC[qi];
  // L R6,B; DR R6,R7: -B/(C + M) (times 4^-Q) at bit 7.
  r6 = static_cast<std::uint32_t>(fixed_divide(as_signed(kB[qi]), as_signed(r7), divide));
  // A R6,A; AR R6,R5: + A (or A/4) and X'20' in the characteristic, + the characteristic.
  r6 += kA[qi];
  r6 += r5;
  // LFLR F1,R6: the seed y0 (normalized for every argument: its fraction lies in
  // [0.0636, 0.982) by the constants).
  const hfp32 f1 = hfp32::raw(r6);
  s.seed = r6;
  // DER F0,F1; AER F0,F1; LE F3,FHALF; MER F0,F3: y1 = (x / y0 + y0) 0.5, the product used
  // short (its leading six digits).
  const hfp32 f3 = hfp32::raw(kFhalf);
  hfp32 f0 = x / f1;
  f0 = f0 + f1;
  f0 = f0 * f3;
  s.y1 = f0.bits();
  // DER F2,F0: q = x / y1.
  const hfp32 q = f2 / f0;
  s.q = q.bits();
  // NHI R6,X'FF00'; A R6,ROUND; LFLR F1,R6; AER F0,F1: one unit of the last digit with the
  // seed's characteristic (an unnormalized operand) added to y1.
  const std::uint32_t unit = (r6 & 0xFF000000u) + kRound;
  s.unit = unit;
  f0 = f0 + hfp32::raw(unit);
  // SER F0,F2; MER F0,F3; AER F0,F2: y2 = q + ((y1 + unit) - q) 0.5.
  f0 = f0 - q;
  f0 = f0 * f3;
  f0 = f0 + q;
  s.result = f0.bits();
  return s;
}

hfp32 sqrt_as_coded(const hfp32& x, FixedDivide divide) {
  return hfp32::raw(sqrt_steps(x, divide).result);
}
hfp32 sqrt_as_coded(const hfp32& x) { return sqrt_as_coded(x, FixedDivide::toward_zero); }

hfp32 vv9s3_abval(const Vec3s& v) {
  // LE F0,2(R2); MER F0,F0; LE F2,4(R2); MER F2,F2; AER F0,F2; LE F2,6(R2); MER F2,F2;
  // AER F0,F2: short adds of the squares used short; ABAL SQRT.
  hfp32 f0 = v(0) * v(0);
  f0 = f0 + v(1) * v(1);
  f0 = f0 + v(2) * v(2);
  return sqrt(f0);
}

Vec3s vv10s3_unit(const Vec3s& v) {
  // MAG: SEDR F0,F0; LOOP (R5 = 3, 2, 1): LE F2,0(R5,R2); MER F2,F2; AEDR F0,F2.
  hfp64 f0;
  for (int i = 2; i >= 0; --i) f0 = f0 + exact_product(v(i), v(i));
  // ABAL SQRT: the routine reads F0's short part.
  const hfp32 mag = sqrt(to_short(f0));
  // LER F0,F0; BZ AOUT: AERROR 28, divide by zero.
  if (mag.is_zero()) throw DivideByZero("VV10S3: UNIT of a zero vector (HAL/S AERROR 28)");
  // ULOOP (R5 = 3, 2, 1): LE F2,0(R5,R2); DER F2,F0; STE F2,0(R5,R1).
  Vec3s u;
  for (int i = 2; i >= 0; --i) u(i) = v(i) / mag;
  return u;
}

Vec3s vx6s3_cross(const Vec3s& u, const Vec3s& v) {
  // Each element: LE, ME (exact product, long) twice, SEDR F0,F2, STE F0 (short part).
  Vec3s c;
  c(0) = to_short(exact_product(u(1), v(2)) - exact_product(u(2), v(1)));
  c(1) = to_short(exact_product(u(2), v(0)) - exact_product(u(0), v(2)));
  c(2) = to_short(exact_product(u(0), v(1)) - exact_product(u(1), v(0)));
  return c;
}

Vec3s hal_unit(const Vec3s& v) {
  if (policy().unit == UnitModel::as_coded) return vv10s3_unit(v);
  return v / sqrt(v.dot(v));
}

hfp32 hal_abval(const Vec3s& v) { return vv9s3_abval(v); }

Vec3s hal_cross(const Vec3s& u, const Vec3s& v) {
  if (policy().cross == CrossModel::as_coded) return vx6s3_cross(u, v);
  return u.cross(v);
}

std::vector<RuntimeAssumption> runtime_assumptions() {
  const std::string rtl = "RUNASM (Virtual AGC, yaShuttle/Source Code/PASS.REL32V0/RUNASM/)";
  return {
      {"RT-SQRT",
       "The short square root is the run-time SQRT as coded (seed, two Newton passes, "
       "a unit added before the second)",
       rtl + " SQRT", "exact root truncated (SqrtModel::exact_truncated)"},
      {"RT-DR",
       "SQRT's fixed-point divide DR truncates its quotient toward zero (as S/360 D/DR). "
       "It moves only the seed's last bit: over all 31457280 short fractions of both "
       "parities, floor changes 119 results of SQRT and nearest 59, each by one unit; the "
       "add policy (guard digit or wide) changes none (tests/flight/test_halsrt.cpp)",
       "S/360 PoO A22-6821 Divide; the AP-101S PoO's DR rounding was not read",
       "toward minus infinity; to nearest (FixedDivide)"},
      {"RT-CC",
       "After LR R7,R7, BCF 5 branches on zero or positive (Q = 0): the routine's own "
       "comments (BCB 4,EXIT 'IF ARG=0', 'CHECK FOR Q=1') fix the AP-101 condition-code "
       "reading; the other reading takes the Q = 0 path for odd exponents and is off by "
       "a factor near 2",
       rtl + " SQRT", "none that computes a square root"},
      {"RT-HALF",
       "AHI and NHI act on the register's upper halfword (fractional halfword "
       "operands); DR's quotient replaces the dividend's register R6",
       rtl + " SQRT comments ('ADD 1 TO CHAR', '(R6) = ... AT BIT 7')",
       "none consistent with the comments"},
      {"RT-UNIT",
       "HAL/S UNIT of a SCALAR 3-vector calls VV10S3: exact squares summed long in the "
       "order z, y, x, SQRT of the short part, DER per component",
       rtl + " VV10S3", "V / sqrt(V.V) with V.V as VV6S3 (UnitModel::vv6_dot)"},
      {"RT-ABVAL",
       "HAL/S ABVAL of a SCALAR 3-vector calls VV9S3: MER squares used short, AER sums "
       "in the order x, y, z, SQRT",
       rtl + " VV9S3", "none (the idealized form has the same sums)"},
      {"RT-CROSS",
       "HAL/S U*V of SCALAR 3-vectors calls VX6S3: exact ME products, a long SEDR "
       "difference, stored short",
       rtl + " VX6S3", "short products and short subtract (CrossModel::short_ops)"},
      {"RT-DSQRT",
       "The long square root is the run-time DSQRT as coded: a quadratic seed (A M + B) M + C "
       "in halfword fixed point, one short Newton pass, the long correction X2 + (x - X2 X2) / "
       "(X2 + X2) with the short quotient on the residual's leading word (its trailing word "
       "left in F1), the low word ANDed with X'FFC00000': 34 fraction bits, relative error "
       "below 2^-30 (the listing's '31 BITS ACCURACY'), equal to the exact root truncated for "
       "about 0.04 % of arguments (tests/flight/test_dsqrt.cpp). 'SRL R5,62' shifts by bits "
       "10-15 of R6 (AP-101S PoO: a count field of 56-63 names R0-R7), 5 or 7 by the "
       "exponent's parity. A negative argument raises InvalidOperand (AERROR 5, as SQRT; the "
       "routine's fixup would go on with |x|); below 16^-56 the residual underflows and the "
       "result is X2 (about 16 bits); the largest arguments whose X2 reaches 16^32/4 overflow",
       rtl + " DSQRT", "exact root truncated to 14 digits (SqrtModel::exact_truncated)"},
      {"RT-MR",
       "DSQRT's MR R5,R7 (R1 odd) keeps the most significant 32 bits of the 64-bit product of "
       "two 32-bit fractions, as the AP-101S PoO's Multiply text reads. The alternative "
       "changes every seed but only 1355 of 94050 results (characteristics X'08' and up), "
       "each by at most one unit of the 34-bit grid (2^-30.1 relative)",
       "AP-101S PoO (IBM 6246156B) Multiply, as quoted in a public AP-101S emulator "
       "(nsts-sim-gpc), which itself multiplies bits 0-15 only",
       "bits 0-15 of each register, exact (FixedMultiply::halfword)"},
      {"RT-MER",
       "DSQRT's MER F2,F4 leaves the exact 12-digit product X2 X2 in the pair F2:F3 (as MER "
       "before AEDR in VV10S3), so SEDR F0,F2 forms x - X2 X2 from the exact square. F3 is "
       "not in the routine's WORK list; with only the short part subtracted the routine "
       "would not meet its own '31 BITS ACCURACY' (93674 of 94050 results change, by up to "
       "2^-21 relative)",
       rtl + " DSQRT, VV10S3", "the short part only, F3 taken as zero (SquareProduct::short_part)"},
      {"RT-UNIT-LONG",
       "HAL/S UNIT of a DOUBLE 3-vector calls VV10D3: MEDR squares summed by AEDR in the "
       "order z, y, x, DSQRT, the long reciprocal 1/|V| (QDEDR read as the long divide, "
       "A-LONG-OPS), each component multiplied by it (MEDR)",
       rtl + " VV10D3", "V / sqrt(V.V) with V.V as VV6D3 (UnitModel::vv6_dot)"},
      {"RT-ABVAL-LONG",
       "HAL/S ABVAL of a DOUBLE 3-vector calls VV9D3 (VV10D3's MAG): MEDR squares summed "
       "long in the order z, y, x, DSQRT",
       rtl + " VV10D3 (entry VV9D3)", "none selectable (only SqrtModel selects, as for SCALAR)"},
      {"RT-CROSS-LONG",
       "HAL/S U*V of DOUBLE 3-vectors calls VX6D3: long products (MED), the long "
       "difference (SEDR), stored long: the idealized form's arithmetic under A-LONG-OPS",
       rtl + " VX6D3",
       "none under A-LONG-OPS (a MED with operands cut to 31 bits, as one public AP-101S "
       "emulator reads the PoO, would change it and every DOUBLE product: not modelled)"},
  };
}

}  // namespace dpcheck::flight
