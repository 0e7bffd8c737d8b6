#pragma once
// The emulator's arithmetic as it stood before the fast paths of issue 23 (flight/hfp.hpp at
// f627866): add and subtract (guard digit and wide), multiply, divide and the short dot
// product's exact product, written once more on the bit patterns with no shortcuts. It is
// the reference the fast paths are held to, bit for bit, with the same exceptions and the
// same event counts (tests/flight/test_hfp_fast.cpp); it is used by tests only. Change it
// only together with the rules it states (flight/hfp.hpp's header comment). Its operands are
// normalized or true zeros, as test_hfp_fast draws them: like the emulator before
// add_general, it misreads an unnormalized operand (a sum can wrap below zero). Operands of
// any form are held to the exact model instead (test_hfp_model, AnyOperands*).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "flight/hfp.hpp"

namespace dpcheck::flight::reference {

namespace impl {

template <int D>
struct Parts {
  bool neg;
  int exp;  ///< characteristic - 64
  std::uint64_t frac;
};

template <int D>
Parts<D> unpack(const Hfp<D>& x) {
  return {x.negative(), x.characteristic() - 64, x.fraction()};
}

/// A normalized fraction (or 0) with exponent exp: underflow to a counted true zero,
/// overflow thrown.
template <int D>
Hfp<D> pack(bool neg, int exp, std::uint64_t frac, const char* op) {
  using H = Hfp<D>;
  using Word = typename H::Word;
  if (frac == 0) return H();
  if (exp > 63) detail::throw_overflow(op);
  if (exp < -64) {
    ++events().underflow;
    return H();
  }
  return H::raw(static_cast<Word>((neg ? Word(1) << (H::word_bits - 1) : Word(0)) |
                                  (Word(static_cast<unsigned>(exp + 64)) << H::fraction_bits) |
                                  static_cast<Word>(frac)));
}

/// Policy `wide`: the exact sum of two non-zero operands, truncated once, on D + 2 extra
/// digits and a sticky flag.
template <int D>
Hfp<D> add_wide(Parts<D> a, Parts<D> b) {
  using H = Hfp<D>;
  if (a.exp < b.exp || (a.exp == b.exp && a.frac < b.frac)) std::swap(a, b);
  const int shift = a.exp - b.exp;
  using U = std::conditional_t<D == 6, std::uint64_t, detail::u128>;
  constexpr int extra = D + 2;
  U fa = U(a.frac) << (4 * extra);
  U fb = U(b.frac) << (4 * extra);
  bool sticky = false;
  if (shift >= D + extra) {
    sticky = true;
    fb = 0;
  } else if (shift > 0) {
    sticky = (fb & ((U(1) << (4 * shift)) - 1)) != 0;
    fb >>= 4 * shift;
  }
  U r = a.neg == b.neg ? fa + fb : fa - fb - (sticky ? 1 : 0);
  int exp = a.exp;
  const U limit = U(H::frac_limit) << (4 * extra);
  const U min = U(H::frac_min) << (4 * extra);
  if (r == 0) {
    ++events().significance;
    return H();
  }
  if (r >= limit) {
    r >>= 4;
    ++exp;
  }
  while (r < min) {
    r <<= 4;
    --exp;
  }
  return pack<D>(a.neg, exp, static_cast<std::uint64_t>(r >> (4 * extra)), "add");
}

/// Add of two words (y's sign already flipped for a subtraction), guard digit or wide by
/// the thread's policy.
template <int D>
Hfp<D> add_words(typename Hfp<D>::Word x, typename Hfp<D>::Word y) {
  using H = Hfp<D>;
  using Word = typename H::Word;
  constexpr int fraction_bits = H::fraction_bits;
  constexpr Word sign_bit = Word(1) << (H::word_bits - 1);
  constexpr Word frac_mask = Word(H::frac_limit - 1);
  if ((y & frac_mask) == 0) {
    if ((x & frac_mask) != 0) return H::raw(x);
    ++events().significance;
    return H();
  }
  if ((x & frac_mask) == 0) return H::raw(y);
  if (policy().add == AddPolicy::wide) return add_wide<D>(unpack(H::raw(x)), unpack(H::raw(y)));
  const bool swap = (x & ~sign_bit) < (y & ~sign_bit);
  const Word big = swap ? y : x;
  const Word small = swap ? x : y;
  const int cx = static_cast<int>((big >> fraction_bits) & 0x7f);
  const int shift = cx - static_cast<int>((small >> fraction_bits) & 0x7f);
  const std::uint64_t gx = std::uint64_t(big & frac_mask) << 4;
  const std::uint64_t gy = (std::uint64_t(small & frac_mask) << 4) >> (4 * std::min(shift, D + 1));
  const bool same_sign = ((x ^ y) & sign_bit) == 0;
  const std::uint64_t r = gx + (same_sign ? gy : std::uint64_t(0) - gy);
  if (r == 0) {
    ++events().significance;
    return H();
  }
  const int top = 63 - std::countl_zero(r);
  const int k = (4 * D + 3 - top) >> 2;
  const std::uint64_t n = (r << (4 * std::max(k, 0))) >> (k < 0 ? 8 : 4);
  const int c = cx - k;
  if (static_cast<unsigned>(c) > 127u) {
    if (c > 127) detail::throw_overflow("add");
    ++events().underflow;
    return H();
  }
  return H::raw((big & sign_bit) | (Word(static_cast<unsigned>(c)) << fraction_bits) |
                static_cast<Word>(n));
}

}  // namespace impl

template <int D>
Hfp<D> add(const Hfp<D>& a, const Hfp<D>& b) {
  return impl::add_words<D>(a.bits(), b.bits());
}

template <int D>
Hfp<D> sub(const Hfp<D>& a, const Hfp<D>& b) {
  using Word = typename Hfp<D>::Word;
  return impl::add_words<D>(a.bits(), b.bits() ^ (Word(1) << (Hfp<D>::word_bits - 1)));
}

template <int D>
Hfp<D> mul(const Hfp<D>& a, const Hfp<D>& b) {
  using H = Hfp<D>;
  using Word = typename H::Word;
  if (a.is_zero() || b.is_zero()) return H();
  using U = std::conditional_t<D == 6, std::uint64_t, detail::u128>;
  U p = U(a.fraction()) * b.fraction();
  int c = a.characteristic() + b.characteristic() - 64;
  if (p < (U(H::frac_min) << (4 * D))) {
    p <<= 4;
    --c;
  }
  if (c < 0 || c > 127)
    return impl::pack<D>(a.negative() != b.negative(), c - 64,
                         static_cast<std::uint64_t>(p >> (4 * D)), "multiply");
  return H::raw(((a.bits() ^ b.bits()) & (Word(1) << (H::word_bits - 1))) |
                (Word(static_cast<unsigned>(c)) << H::fraction_bits) |
                static_cast<Word>(p >> (4 * D)));
}

template <int D>
Hfp<D> div(const Hfp<D>& a, const Hfp<D>& b) {
  using H = Hfp<D>;
  if (b.is_zero()) throw DivideByZero("Hfp: divide by zero");
  if (a.is_zero()) return H();
  const impl::Parts<D> x = impl::unpack(a), y = impl::unpack(b);
  using U = std::conditional_t<D == 6, std::uint64_t, detail::u128>;
  int exp = x.exp - y.exp;
  U num = U(x.frac) << (4 * D);
  if (x.frac >= y.frac) {
    num >>= 4;
    ++exp;
  }
  return impl::pack<D>(x.neg != y.neg, exp, static_cast<std::uint64_t>(num / y.frac), "divide");
}

/// ME: the full 12-digit product of two short operands in a long register, through the long
/// multiply.
inline hfp64 exact_product(const hfp32& a, const hfp32& b) { return mul(to_long(a), to_long(b)); }

}  // namespace dpcheck::flight::reference

// The short elementary functions through MPFR alone, as before the binary64 shortcut, are
// declared in flight/hfp.hpp (reference::cos, ...), beside the functions they check.

namespace dpcheck::flight::reference {
/// A binary64 value into D digits by the thread's constant policy, through frexp and the
/// general from_scaled, as before the direct short path.
template <int D>
Hfp<D> from_double(double x) {
  if (!std::isfinite(x)) throw InvalidOperand("Hfp: value is not a finite number");
  int e2 = 0;
  const double m = std::frexp(std::fabs(x), &e2);
  const auto mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
  return Hfp<D>::from_scaled(x < 0, mant, e2 - 53, false, policy().constants);
}
}  // namespace dpcheck::flight::reference
