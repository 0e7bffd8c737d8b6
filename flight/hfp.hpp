#pragma once
// The AP-101's arithmetic: System/360 hexadecimal floating point, emulated exactly. The
// bit pattern is the state; every operation works on the integer fraction and the
// characteristic, never through a binary float.
//
// Format (S/360 PoO A22-6821, "Floating-Point Arithmetic", data format; AP-101S PoO
// 85-C67-001 sec. 8): bit 0 sign, bits 1-7 characteristic (power of 16, excess 64),
// then a fraction of D hex digits with the radix point before the first digit: 6 digits
// in the short format (HAL/S SCALAR, hfp32), 14 in the long format (HAL/S DOUBLE, hfp64).
// A result is normalized (first hex digit non-zero) or a true zero (all bits 0).
//
// Rules, each from the source named:
// - Truncation, never rounding, of every result (A22-6821: "the intermediate result is
//   truncated"; 85-C67-001 sec. 8).
// - Add/subtract: the operand with the smaller characteristic is shifted right; the
//   intermediate keeps one guard digit beyond the D digits; the sum is normalized with the
//   guard digit taking part, then truncated to D digits (A22-6821, "Add Normalized").
//   Policy `wide` instead truncates the exact sum once: some public AP-101S reconstructions
//   do this; the two differ in the last digit (X'41100000' - X'3FFFFFFF' = X'40F00001'
//   with a guard digit, X'40F00000' wide).
// - Multiply: the exact product, normalized, truncated to D digits (A22-6821 ME/MER
//   develop the full 14-digit product of two 6-digit fractions; a short operand uses its
//   leading 6 digits, which is the truncation). Long multiply on the AP-101S forms partial
//   products to 68 bits before truncating to 56 (85-C67-001); modelled as the exact product
//   truncated (assumption, listed in the report).
// - Divide: the exact quotient truncated to D digits (A22-6821 DE/DD; the AP-101S's long
//   divide limited to 29 bits "under certain conditions" is not modelled: assumption).
// - Exponent overflow: a program interrupt, nothing stored: ExponentOverflow is thrown.
// - Exponent underflow (mask off) and significance (zero fraction from add/subtract, mask
//   off): a true zero is stored, and the event is counted (events()), never silent.
// - Divide by zero: a program interrupt: DivideByZero is thrown.
// - Square root, short (HAL/S run-time SQRT): by default the routine as coded, instruction
//   by instruction (flight/halsrt.hpp: a fixed-point hyperbolic seed, two Newton passes, a
//   unit added to the last digit before the second); policy SqrtModel::exact_truncated
//   instead gives the exact root truncated to 6 digits (the idealized alternative). Long
//   (HAL/S DSQRT): likewise the routine as coded by default (flight/halsrt.hpp: a quadratic
//   seed in halfword fixed point, a short Newton pass, one long correction, the low word cut
//   to 10 bits: "31 BITS ACCURACY"), the exact root truncated to 14 digits as the alternative.
// - Operands need not be normalized: raw() makes any word, and the HAL/S SQRT adds an
//   unnormalized unit. Add and subtract then follow the same rule for any operands
//   (alignment by characteristic, a zero fraction with a characteristic included; the sum
//   takes the sign of the larger aligned fraction: add_general). Multiply, divide and
//   comparison assume normalized operands or true zeros (from_bits refuses any other word);
//   the flight routines emulated here give them none (the SQRT and DSQRT seeds are
//   normalized by their constants).
// - Comparison: exact on normalized operands (a guard-digit subtraction of two distinct
//   normalized values never yields zero).
//
// Elementary functions that the variants take of premission constants (cos δ, sin δ:
// SDP and CDP come from the ground calibration software) and of reported angles (acos,
// asin) are the exact value converted by the constant policy (truncated by default).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace dpcheck::flight {

/// How short and long add/subtract form their intermediate result.
enum class AddPolicy { guard_digit, wide };
/// How exact values (premission constants, inputs) enter the format.
enum class ConstantPolicy { truncate, round };
/// The square root: the HAL/S run-time SQRT (short) and DSQRT (long) as coded
/// (flight/halsrt.hpp), or the idealized exact root truncated to 6 (14) digits.
enum class SqrtModel { as_coded, exact_truncated };
/// HAL/S UNIT(V) of a 3-vector: VV10S3 (short) or VV10D3 (long) as coded (squares summed
/// long in the order z, y, x, SQRT or DSQRT; each short component divided by DER, each long
/// one multiplied by the long reciprocal), or the idealized V / sqrt(V.V) with the dot
/// product as VV6S3 / VV6D3 (order x, y, z).
enum class UnitModel { as_coded, vv6_dot };
/// The cross product of short 3-vectors: VX6S3 as coded (exact ME products, a long SEDR
/// difference, stored short), or the idealized short products and short subtract (MER, SER).
/// Long 3-vectors: VX6D3 (long products, long difference), which is the idealized form's
/// arithmetic under either.
enum class CrossModel { as_coded, short_ops };

struct Policy {
  AddPolicy add = AddPolicy::guard_digit;
  ConstantPolicy constants = ConstantPolicy::truncate;
  SqrtModel sqrt = SqrtModel::as_coded;
  UnitModel unit = UnitModel::as_coded;
  CrossModel cross = CrossModel::as_coded;
};

/// Counts of the events the machine signals but masks: each stores a true zero.
struct Events {
  std::uint64_t underflow = 0;
  std::uint64_t significance = 0;
};

namespace detail {
// Inline thread-locals: every add reads the policy, so it must not cost a call.
inline thread_local Policy tl_policy;
inline thread_local Events tl_events;
}  // namespace detail

/// The policy in force on this thread (defaults: guard digit, truncation).
inline Policy& policy() { return detail::tl_policy; }
/// This thread's event counters.
inline Events& events() { return detail::tl_events; }

/// Sets the thread's policy for a scope and restores the previous one after.
class PolicyScope {
 public:
  explicit PolicyScope(Policy p) : saved_(policy()) { policy() = p; }
  ~PolicyScope() { policy() = saved_; }
  PolicyScope(const PolicyScope&) = delete;
  PolicyScope& operator=(const PolicyScope&) = delete;

 private:
  Policy saved_;
};

std::string_view name(AddPolicy p);
std::string_view name(ConstantPolicy p);
std::string_view name(SqrtModel m);   ///< "as-coded", "exact-truncated"
std::string_view name(UnitModel m);   ///< "as-coded", "vv6-dot"
std::string_view name(CrossModel m);  ///< "as-coded", "short-ops"

struct ExponentOverflow : std::overflow_error {
  using std::overflow_error::overflow_error;
};
struct DivideByZero : std::domain_error {
  using std::domain_error::domain_error;
};
struct InvalidOperand : std::domain_error {
  using std::domain_error::domain_error;
};

namespace detail {
// __extension__: the 128-bit integer is a GCC/Clang extension, which -Wpedantic would flag.
__extension__ typedef unsigned __int128 u128;

/// An unpacked value: (-1)^neg * frac * 16^(exp - D), frac normalized or 0.
struct Unpacked {
  bool neg;
  int exp;  ///< characteristic - 64
  std::uint64_t frac;
};

[[noreturn]] void throw_overflow(const char* op);
}  // namespace detail

/// A System/360 hexadecimal floating-point number with D fraction digits (6 or 14).
template <int D>
class Hfp {
  static_assert(D == 6 || D == 14, "short (6) or long (14) format");

 public:
  using Word = std::conditional_t<D == 6, std::uint32_t, std::uint64_t>;
  static constexpr int digits = D;
  static constexpr int word_bits = D == 6 ? 32 : 64;
  static constexpr int fraction_bits = 4 * D;
  static constexpr std::uint64_t frac_limit = std::uint64_t(1) << fraction_bits;  ///< 16^D
  static constexpr std::uint64_t frac_min = frac_limit >> 4;  ///< 16^(D-1): normalized

  constexpr Hfp() = default;
  /// Small integers (the variants' T(0), T(1)) are exact in either format.
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  constexpr Hfp(I n) : bits_(from_integer(static_cast<long long>(n))) {}  // NOLINT
  /// Binary floating-point values enter by the constant policy (exact when they fit).
  explicit Hfp(double x);
  explicit Hfp(long double x);
  /// An exact decimal ("0.999997378244306374...") by the constant policy.
  explicit Hfp(const std::string& decimal);
  explicit Hfp(const char* decimal) : Hfp(std::string(decimal)) {}

  /// The value with this bit pattern; throws InvalidOperand unless normalized or true zero.
  static Hfp from_bits(Word w);
  /// The value of (neg ? -1 : 1) * mant * 2^exp2 with remainder flag `inexact` (the exact
  /// value lies strictly above |mant| * 2^exp2 and below the next integer), converted by
  /// policy p. mant < 2^120.
  static Hfp from_scaled(bool neg, detail::u128 mant, int exp2, bool inexact, ConstantPolicy p);

  constexpr Word bits() const { return bits_; }
  constexpr bool is_zero() const { return bits_ == 0; }
  constexpr bool negative() const { return (bits_ >> (word_bits - 1)) != 0; }
  constexpr int characteristic() const { return static_cast<int>((bits_ >> fraction_bits) & 0x7f); }
  constexpr std::uint64_t fraction() const { return std::uint64_t(bits_) & (frac_limit - 1); }
  /// The exponent of 2 of the fraction's last bit: |value| = fraction() * 2^exp2().
  constexpr int exp2() const { return 4 * (characteristic() - 64 - D); }

  explicit operator double() const;
  explicit operator long double() const;
  /// Rounded to nearest (through double, exact for short values): for code that narrows to
  /// IEEE single precision on purpose (the mutants' "compare in float").
  explicit operator float() const { return static_cast<float>(static_cast<double>(*this)); }

  // always_inline: the emulated LOS test is a few dozen of these; as calls they cost more
  // than the arithmetic (bench/hfp_bench.cpp).
  [[gnu::always_inline]] friend Hfp operator+(const Hfp& a, const Hfp& b) {
    return add_words(a.bits_, b.bits_);
  }
  [[gnu::always_inline]] friend Hfp operator-(const Hfp& a, const Hfp& b) {
    return add_words(a.bits_, b.bits_ ^ sign_bit);
  }
  [[gnu::always_inline]] friend Hfp operator*(const Hfp& a, const Hfp& b) { return mul(a, b); }
  friend Hfp operator/(const Hfp& a, const Hfp& b) { return div(a, b); }
  Hfp operator-() const { return is_zero() ? *this : raw(bits_ ^ sign_bit); }
  Hfp operator+() const { return *this; }
  Hfp& operator+=(const Hfp& b) { return *this = *this + b; }
  Hfp& operator-=(const Hfp& b) { return *this = *this - b; }
  Hfp& operator*=(const Hfp& b) { return *this = *this * b; }
  Hfp& operator/=(const Hfp& b) { return *this = *this / b; }

  friend bool operator==(const Hfp& a, const Hfp& b) { return a.bits_ == b.bits_; }
  friend bool operator<(const Hfp& a, const Hfp& b) { return compare(a, b) < 0; }
  friend bool operator>(const Hfp& a, const Hfp& b) { return compare(a, b) > 0; }
  friend bool operator<=(const Hfp& a, const Hfp& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const Hfp& a, const Hfp& b) { return compare(a, b) >= 0; }

  /// The next value above/below in magnitude order of the representable set (for scans).
  Hfp next_up() const;
  Hfp next_down() const { return -(-*this).next_up(); }

  static constexpr Hfp raw(Word w) {
    Hfp h;
    h.bits_ = w;
    return h;
  }

 private:
  static constexpr Word sign_bit = Word(1) << (word_bits - 1);
  Word bits_ = 0;

  detail::Unpacked unpack() const { return {negative(), characteristic() - 64, fraction()}; }
  /// Packs a normalized fraction (or 0) with exponent exp: underflow to a counted true
  /// zero, overflow thrown.
  static Hfp pack(bool neg, int exp, std::uint64_t frac, const char* op) {
    if (frac == 0) return Hfp();
    if (exp > 63) detail::throw_overflow(op);
    if (exp < -64) {
      ++events().underflow;
      return Hfp();
    }
    return raw(static_cast<Word>((neg ? sign_bit : Word(0)) |
                                 (Word(static_cast<unsigned>(exp + 64)) << fraction_bits) |
                                 static_cast<Word>(frac)));
  }
  static constexpr Word from_integer(long long n);
  static int compare(const Hfp& a, const Hfp& b) {
    const detail::Unpacked x = a.unpack(), y = b.unpack();
    if (a.is_zero() && b.is_zero()) return 0;
    if (a.is_zero()) return y.neg ? 1 : -1;
    if (b.is_zero()) return x.neg ? -1 : 1;
    if (x.neg != y.neg) return x.neg ? -1 : 1;
    int mag = x.exp != y.exp ? (x.exp < y.exp ? -1 : 1)
                             : (x.frac == y.frac ? 0 : (x.frac < y.frac ? -1 : 1));
    return x.neg ? -mag : mag;
  }
  static Hfp add_wide(detail::Unpacked a, detail::Unpacked b);
  [[gnu::cold, gnu::noinline]] static Hfp add_general(Word x, Word y);
  [[gnu::always_inline]] static Hfp add_words(Word x, Word y);
  [[gnu::always_inline]] static Hfp mul(const Hfp& a, const Hfp& b);
  static Hfp div(const Hfp& a, const Hfp& b);
  template <int E>
  friend Hfp<E> sqrt_exact_truncated(const Hfp<E>& x);
};

using hfp32 = Hfp<6>;
using hfp64 = Hfp<14>;

template <int D>
constexpr typename Hfp<D>::Word Hfp<D>::from_integer(long long n) {
  if (n == 0) return 0;
  const bool neg = n < 0;
  std::uint64_t m = neg ? std::uint64_t(0) - std::uint64_t(n) : std::uint64_t(n);
  int exp = 0;  // value = m * 16^0; shift m into D digits
  while (m >= frac_limit) {
    // Integers the variants use are tiny; a wider one is a programming error.
    if (m & 0xf) throw std::invalid_argument("Hfp: integer not exact in the format");
    m >>= 4;
    ++exp;
  }
  int e = D + exp;
  while (m < frac_min) {
    m <<= 4;
    --e;
  }
  return static_cast<Word>((neg ? sign_bit : Word(0)) |
                           (Word(static_cast<unsigned>(e + 64)) << fraction_bits) | Word(m));
}

// Policy `wide`: the exact sum of two non-zero operands, truncated once. The intermediate
// keeps D + 2 digits below the D (4(2D + 2) bits: 56 for short, 120 for long) and a sticky
// flag for what is shifted out beyond them.
template <int D>
Hfp<D> Hfp<D>::add_wide(detail::Unpacked a, detail::Unpacked b) {
  if (a.exp < b.exp || (a.exp == b.exp && a.frac < b.frac)) std::swap(a, b);
  const int shift = a.exp - b.exp;  // hex digits b moves right
  using u128 = std::conditional_t<D == 6, std::uint64_t, detail::u128>;
  constexpr int extra = D + 2;
  u128 fa = u128(a.frac) << (4 * extra);
  u128 fb = u128(b.frac) << (4 * extra);
  bool sticky = false;
  if (shift >= D + extra) {
    sticky = true;
    fb = 0;
  } else if (shift > 0) {
    sticky = (fb & ((u128(1) << (4 * shift)) - 1)) != 0;
    fb >>= 4 * shift;
  }
  u128 r;
  bool neg = a.neg;
  if (a.neg == b.neg) {
    r = fa + fb;  // exact value in (r, r + 1) when sticky: truncation is that of r
  } else if (fa >= fb) {
    // Exact value in (r - 1, r) when sticky: its truncation is that of r - 1 (r - 1 and r
    // are integers and truncation is monotone). Sticky means b moved more than D + 2
    // digits, so fb < 16^D <= fa (a's fraction is not zero): r >= 1.
    r = fa - fb - (sticky ? 1 : 0);
  } else {
    // Only an unnormalized a (add_general) has the smaller aligned fraction; b then lost
    // nothing (not sticky, by the bound above), and the sum takes b's sign.
    r = fb - fa;
    neg = b.neg;
  }
  int exp = a.exp;
  const u128 limit = u128(frac_limit) << (4 * extra);
  const u128 min = u128(frac_min) << (4 * extra);
  if (r == 0) {
    ++events().significance;
    return Hfp();
  }
  if (r >= limit) {
    r >>= 4;  // carry out: right shift one digit (the lost digit is truncated)
    ++exp;
  }
  while (r < min) {
    r <<= 4;
    --exp;
  }
  return pack(neg, exp, static_cast<std::uint64_t>(r >> (4 * extra)), "add");
}

// An operand neither normalized nor a true zero. Only raw() makes one, and the flight code
// does: the HAL/S SQRT adds a unit in the last digit with the seed's characteristic
// (flight/halsrt.cpp). The S/360 rule holds for any operands (A22-6821, "Add Normalized";
// Hercules' float.c reads it the same way): the fraction with the smaller characteristic is
// shifted right by the difference and keeps one guard digit, the signed fractions are added
// (the sum takes the sign of the larger aligned fraction), and the sum is normalized and
// truncated to D digits. A zero fraction with a characteristic takes part in the
// alignment: it may shift the other operand's digits out. Policy wide: the exact sum of the
// two values truncated once, in which a zero fraction is a zero.
template <int D>
Hfp<D> Hfp<D>::add_general(Word x, Word y) {
  const detail::Unpacked a = raw(x).unpack(), b = raw(y).unpack();
  if (policy().add == AddPolicy::wide) {
    if (a.frac == 0 || b.frac == 0) {
      detail::Unpacked u = a.frac == 0 ? b : a;
      if (u.frac == 0) {
        ++events().significance;
        return Hfp();
      }
      while (u.frac < frac_min) {  // the value exactly, normalized
        u.frac <<= 4;
        --u.exp;
      }
      return pack(u.neg, u.exp, u.frac, "add");
    }
    return add_wide(a, b);
  }
  const int c = std::max(a.exp, b.exp);
  // Shifted right by the characteristics' difference with one guard digit: D + 1 digits
  // (4D + 4 <= 60 bits); a shift of more than D digits leaves nothing.
  const auto aligned = [c](const detail::Unpacked& u) -> std::uint64_t {
    const int s = c - u.exp;
    return s > D ? 0 : (u.frac << 4) >> (4 * s);
  };
  const std::uint64_t ga = aligned(a), gb = aligned(b);
  std::uint64_t r;
  bool neg;
  if (a.neg == b.neg) {
    r = ga + gb;
    neg = a.neg;
  } else if (ga >= gb) {
    r = ga - gb;
    neg = a.neg;
  } else {
    r = gb - ga;
    neg = b.neg;
  }
  if (r == 0) {
    ++events().significance;
    return Hfp();
  }
  // The value is r 16^(c - D - 1), r of n <= D + 2 digits: the fraction is r's leading D
  // digits (truncated) and the exponent c - D - 1 + n.
  const int n = (67 - std::countl_zero(r)) / 4;
  const std::uint64_t f = n >= D ? r >> (4 * (n - D)) : r << (4 * (D - n));
  return pack(neg, c - D - 1 + n, f, "add");
}

// Add and subtract (y arrives with its sign already flipped for a subtraction). The S/360
// rule (A22-6821, "Add Normalized"): the smaller operand shifted right, one guard digit kept,
// the sum normalized with the guard digit taking part, then truncated to D digits. It is
// found on one 64-bit intermediate, since D digits, a guard digit and a carry take at most
// 4D + 5 <= 61 bits; normalization is one count of leading zeros. The hot operations are
// declared inline: `extern template class Hfp<...>` below would otherwise keep every call
// out of line.
template <int D>
inline Hfp<D> Hfp<D>::add_words(Word x, Word y) {
  constexpr Word frac_mask = Word(frac_limit - 1);
  // Under either policy a zero operand (a zero fraction with characteristic 0, either
  // sign: y's sign is flipped for a subtraction) leaves a normalized other unchanged, and
  // 0 + 0 has a zero result fraction: a significance exception, counted. The small-angle
  // matrix makes a third of the products zero. Any other operand that is not normalized
  // (first fraction digit 0) takes the rule as written (add_general). One test on both
  // leading digits keeps the common case to one branch.
  constexpr Word lead = Word(0xf) << (fraction_bits - 4);
  if (((x & lead) == 0) | ((y & lead) == 0)) {
    if ((y & ~sign_bit) == 0) {
      if ((x & lead) != 0) return raw(x);
      if ((x & ~sign_bit) == 0) {
        ++events().significance;
        return Hfp();
      }
    } else if ((x & ~sign_bit) == 0 && (y & lead) != 0) {
      return raw(y);
    }
    return add_general(x, y);
  }
  if (policy().add == AddPolicy::wide) [[unlikely]]
    return add_wide(raw(x).unpack(), raw(y).unpack());
  // The operand order, the alignment and the normalization depend on the data, so they are
  // masks and selects rather than branches: a mispredicted branch costs more than the whole
  // sum, and in a dot product which operand is the larger is a coin toss (GCC 12 compiles a
  // select on the order back into a branch; a mask it keeps).
  // Normalized magnitudes order as their words do: characteristic first, then fraction.
  const Word swap = Word(0) - Word((x & ~sign_bit) < (y & ~sign_bit));
  const Word big = x ^ ((x ^ y) & swap);
  const Word small = y ^ ((x ^ y) & swap);
  const int cx = static_cast<int>((big >> fraction_bits) & 0x7f);
  const int shift = cx - static_cast<int>((small >> fraction_bits) & 0x7f);  // digits small moves
  // One guard digit; a shift of D + 1 digits or more leaves nothing of the smaller operand.
  const std::uint64_t gx = std::uint64_t(big & frac_mask) << 4;
  const std::uint64_t gy = (std::uint64_t(small & frac_mask) << 4) >> (4 * std::min(shift, D + 1));
  const bool same_sign = ((x ^ y) & sign_bit) == 0;
  const std::uint64_t r = gx + (same_sign ? gy : std::uint64_t(0) - gy);
  if (r == 0) [[unlikely]] {
    ++events().significance;
    return Hfp();
  }
  // The normalized intermediate has its leading bit at 4D .. 4D + 3. A carry puts it at
  // 4D + 4 .. 4D + 7: one digit right (the lost digit truncated), k = -1. Cancellation puts
  // it below: k > 0 digits left. In one expression: r moves k + 1 digits left, which brings
  // its leading bit to 4D + 4 .. 4D + 7 <= 63 (r < 2^(4D + 5)), then 2 digits right (the
  // guard and the carry position dropped). 4D + 3 - top = clz(r) - (60 - 4D).
  const int k1 = (std::countl_zero(r) - (56 - 4 * D)) >> 2;  // k + 1 >= 0
  const std::uint64_t n = (r << (4 * k1)) >> 8;
  const int k = k1 - 1;
  const int c = cx - k;
  if (static_cast<unsigned>(c) > 127u) [[unlikely]] {
    if (c > 127) detail::throw_overflow("add");
    ++events().underflow;
    return Hfp();
  }
  return raw((big & sign_bit) | (Word(static_cast<unsigned>(c)) << fraction_bits) |
             static_cast<Word>(n));
}

template <int D>
inline Hfp<D> Hfp<D>::mul(const Hfp& a, const Hfp& b) {
  if (a.is_zero() || b.is_zero()) return Hfp();
  using u128 = std::conditional_t<D == 6, std::uint64_t, detail::u128>;  // 2·4D bits
  // Exact 2D-digit product of fractions in [1/16, 1): at most one leading zero digit.
  u128 p = u128(a.fraction()) * b.fraction();
  int c = a.characteristic() + b.characteristic() - 64;
  const bool low = p < (u128(frac_min) << (4 * D));
  p <<= low ? 4 : 0;
  c -= low ? 1 : 0;
  if (c < 0 || c > 127) [[unlikely]]
    return pack(a.negative() != b.negative(), c - 64, static_cast<std::uint64_t>(p >> (4 * D)),
                "multiply");
  return raw(((a.bits_ ^ b.bits_) & sign_bit) | (Word(static_cast<unsigned>(c)) << fraction_bits) |
             static_cast<Word>(p >> (4 * D)));
}

template <int D>
inline Hfp<D> Hfp<D>::div(const Hfp& a, const Hfp& b) {
  if (b.is_zero()) throw DivideByZero("Hfp: divide by zero");
  if (a.is_zero()) return Hfp();
  const detail::Unpacked x = a.unpack(), y = b.unpack();
  using u128 = std::conditional_t<D == 6, std::uint64_t, detail::u128>;  // 2·4D bits
  // a/b = (fa/fb) 16^(ea-eb). fa >= fb: quotient fraction fa/(16 fb), exponent + 1.
  int exp = x.exp - y.exp;
  u128 num = u128(x.frac) << (4 * D);
  if (x.frac >= y.frac) {
    num >>= 4;
    ++exp;
  }
  std::uint64_t q;
  if constexpr (D == 6) {
    // num < 2^48 and the divisor < 2^24 are exact in double, whose correctly rounded
    // quotient is the true floor or one above it (it cannot fall below an integer it
    // equals), settled with one integer product: cheaper than a 64-bit integer divide.
    q = static_cast<std::uint64_t>(static_cast<double>(num) / static_cast<double>(y.frac));
    q -= q * y.frac > num ? 1 : 0;
  } else {
    q = static_cast<std::uint64_t>(num / y.frac);
  }
  return pack(x.neg != y.neg, exp, q, "divide");
}

namespace detail {
/// floor(sqrt(n)) for n < 2^120.
std::uint64_t isqrt(u128 n);
/// floor(sqrt(n)) for n < 2^48 (the short format's radicands). n is exact in double and
/// its correctly rounded root is within one of the floor (rounding can reach the next
/// integer only from below it), so one step each way settles it.
inline std::uint64_t isqrt48(std::uint64_t n) {
  auto r = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(n)));
  r -= r * r > n ? 1 : 0;
  r += (r + 1) * (r + 1) <= n ? 1 : 0;
  return r;
}
}  // namespace detail

/// The idealized square root: the exact root truncated to E digits.
template <int E>
Hfp<E> sqrt_exact_truncated(const Hfp<E>& x) {
  using H = Hfp<E>;
  if (x.is_zero()) return H();
  if (x.negative()) throw InvalidOperand("Hfp: square root of a negative value");
  const detail::Unpacked u = x.unpack();
  using detail::u128;
  // x = f 16^(e - D). e even: root = sqrt(f 16^-D) 16^(e/2), digits isqrt(f 16^D);
  // e odd: root = sqrt(f 16^(-D-1)) 16^((e+1)/2), digits isqrt(f 16^(D-1)). Either way the
  // root's fraction lies in [1/16, 1): normalized.
  const bool odd = (u.exp & 1) != 0;
  const u128 n = u128(u.frac) << (4 * (odd ? E - 1 : E));
  const int exp = odd ? (u.exp + 1) / 2 : u.exp / 2;
  if constexpr (E == 6)
    return H::pack(false, exp, detail::isqrt48(static_cast<std::uint64_t>(n)), "sqrt");
  return H::pack(false, exp, detail::isqrt(n), "sqrt");
}

/// HAL/S SQRT as coded (flight/halsrt.cpp), with the AP-101 fixed-point divide read as
/// truncating toward zero.
hfp32 sqrt_as_coded(const hfp32& x);

/// The short square root under the thread's SqrtModel (default: the run-time SQRT as coded).
inline hfp32 sqrt(const hfp32& x) {
  return policy().sqrt == SqrtModel::as_coded ? sqrt_as_coded(x) : sqrt_exact_truncated(x);
}
/// HAL/S DSQRT as coded (flight/halsrt_long.cpp), with MR read as the PoO's full-word
/// fraction multiply and MER's product as the long pair.
hfp64 dsqrt_as_coded(const hfp64& x);

/// A bound on DSQRT's relative error (RT-DSQRT): the result keeps 34 fraction bits, so its
/// truncation alone errs by up to 2^-34 / (1/16) relative; below 2^-30 for arguments from
/// 16^-56 up (derived and held in tests/flight/test_dsqrt.cpp). The rounding budgets of
/// properties/ count it for hfp64 under SqrtModel::as_coded.
inline constexpr double kDsqrtRelativeError = 0x1p-30;

/// The long square root under the thread's SqrtModel (default: the run-time DSQRT as coded).
inline hfp64 sqrt(const hfp64& x) {
  return policy().sqrt == SqrtModel::as_coded ? dsqrt_as_coded(x) : sqrt_exact_truncated(x);
}

/// The format has no infinities or NaNs: every bit pattern the emulator produces is finite.
template <int D>
constexpr bool isfinite(const Hfp<D>&) {
  return true;
}
template <int D>
constexpr bool isnan(const Hfp<D>&) {
  return false;
}

template <int D>
Hfp<D> abs(const Hfp<D>& x) {
  return x.negative() ? -x : x;
}

template <int D>
Hfp<D> Hfp<D>::next_up() const {
  if (is_zero()) return raw(Word(frac_min));  // the smallest normalized value
  if (negative()) {
    const detail::Unpacked u = unpack();
    if (u.frac == frac_min) return pack(true, u.exp - 1, frac_limit - 1, "next");
    return raw(bits_ - 1);
  }
  const detail::Unpacked u = unpack();
  if (u.frac == frac_limit - 1) return pack(false, u.exp + 1, frac_min, "next");
  return raw(bits_ + 1);
}

/// A short value in a long register (LE into a long register: low digits zero): exact.
inline hfp64 to_long(const hfp32& x) { return hfp64::raw(std::uint64_t(x.bits()) << 32); }
/// ME: two short operands, their full 12-digit product in a long register (the low two
/// digits zero). Equal, bit for bit, to to_long(a) * to_long(b), which it replaces on the
/// dot product's hot path: the 6-digit fractions multiply in 64 bits, not 128.
[[gnu::always_inline]] inline hfp64 exact_product(const hfp32& a, const hfp32& b) {
  if (a.is_zero() || b.is_zero()) return hfp64();
  std::uint64_t p = a.fraction() * b.fraction();  // exact: 48 bits at most
  // Fractions in [1/16, 1) give a product in [1/256, 1): at most one leading zero digit.
  const bool low = p < (std::uint64_t(1) << 44);
  p <<= low ? 4 : 0;
  const int c = a.characteristic() + b.characteristic() - 64 - (low ? 1 : 0);
  const bool neg = a.negative() != b.negative();
  if (c < 0 || c > 127) [[unlikely]]
    return to_long(a) * to_long(b);  // the multiply's own overflow and underflow handling
  return hfp64::raw((neg ? std::uint64_t(1) << 63 : 0) | (std::uint64_t(c) << 56) | (p << 8));
}
/// A long register stored short (STE): its leading 6 digits, i.e. the truncation.
inline hfp32 to_short(const hfp64& x) {
  const auto hi = static_cast<std::uint32_t>(x.bits() >> 32);
  return (hi & 0x00ffffffu) == 0 ? hfp32() : hfp32::raw(hi);
}

// Elementary functions of exact values, converted by the constant policy (see above).
hfp32 cos(const hfp32& x);
hfp32 sin(const hfp32& x);
hfp32 acos(const hfp32& x);
hfp32 asin(const hfp32& x);
hfp32 tan(const hfp32& x);
hfp64 cos(const hfp64& x);
hfp64 sin(const hfp64& x);
hfp64 acos(const hfp64& x);
hfp64 asin(const hfp64& x);
hfp64 tan(const hfp64& x);

namespace reference {
/// The short elementary functions through MPFR alone (flight/hfp.cpp), as before the binary64
/// shortcut: the exact value, truncated at 4D + 24 bits with its inexact flag, converted by
/// the constant policy. The reference the shortcut is checked against (flight/hfp_reference.hpp
/// holds the rest of the reference; tests only).
hfp32 cos(const hfp32& x);
hfp32 sin(const hfp32& x);
hfp32 acos(const hfp32& x);
hfp32 asin(const hfp32& x);
hfp32 tan(const hfp32& x);
}  // namespace reference

/// "X'40FFFFD4'" (short) or "X'40FFFFD400000000'" (long).
template <int D>
std::string hex_word(const Hfp<D>& x);
/// The exact decimal value (every hexadecimal fraction has a finite decimal expansion).
template <int D>
std::string exact_decimal(const Hfp<D>& x);
/// Parses "X'hhhhhhhh'" (or bare hex digits) of exactly the format's width; a malformed
/// or non-normalized word gives an error text naming what is accepted.
template <int D>
bool parse_hex_word(std::string_view text, Hfp<D>& out, std::string& error);

extern template class Hfp<6>;
extern template class Hfp<14>;

}  // namespace dpcheck::flight

template <int D>
struct std::numeric_limits<dpcheck::flight::Hfp<D>> {
  using H = dpcheck::flight::Hfp<D>;
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = false;
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr int radix = 16;
  static constexpr int digits = D;
  static constexpr int digits10 = D == 6 ? 6 : 15;
  static constexpr int max_digits10 = D == 6 ? 9 : 18;
  static constexpr std::float_round_style round_style = std::round_toward_zero;
  static constexpr bool is_iec559 = false;
  /// Spacing at 1: 16^-(D-1) (2^-20 short, 2^-52 long).
  static H epsilon() { return H(1).next_up() - H(1); }
  static H min() { return H::raw(typename H::Word(H::frac_min)); }
  static H max() {
    return H::raw(typename H::Word(0x7f) << H::fraction_bits | (H::frac_limit - 1));
  }
  static H lowest() { return -max(); }
  static H round_error() { return epsilon(); }
  static H infinity() { return max(); }
  static H quiet_NaN() { return H(); }
  static H denorm_min() { return min(); }
};
