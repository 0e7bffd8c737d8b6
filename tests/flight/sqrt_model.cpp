// The value-level reading of SQRT (sqrt_model.hpp). Every quantity is an exact GMP rational
// or integer; the only cuts are the ones the routine makes: the fixed-point quotient's grid,
// and the short operations' truncations (hfp_model).
#include "tests/flight/sqrt_model.hpp"

#include <gmpxx.h>

namespace sqrtmodel {

namespace {

/// A 32-bit constant word read as a signed integer.
long signed_word(std::uint32_t w) {
  return w >= 0x80000000u ? static_cast<long>(w) - 0x100000000L : static_cast<long>(w);
}

/// The constants as the routine's comments state them, per Q (0: even exponent, 1: odd).
/// "A ... AT BIT 7 + CHAR=32": the word minus X'20' in the top byte is A (or A/4) in units
/// of 2^-24. "-B/2 OR -B/8 AT BIT 7": the signed word is -B/2 (or -B/8) in units of 2^-24.
/// "C/2": a fraction with the binary point after bit 0 (units of 2^-31); the second word's
/// X'40' in the top byte is the 'QQ' eliminator, not part of C.
struct Constants {
  mpq_class a, minus_b_half, c_half;
};

Constants constants(int q) {
  const std::uint32_t aw[2] = {0x21AE7D00u, 0x206B9F40u};
  const std::uint32_t bw[2] = {0xFF5B02F1u, 0xFFD6C0BDu};
  const std::uint32_t cw[2] = {0x35CFC610u, 0x75CFC610u - 0x40000000u};
  const mpz_class two24 = mpz_class(1) << 24, two31 = mpz_class(1) << 31;
  Constants k;
  k.a = mpq_class(mpz_class(static_cast<unsigned long>(aw[q] - 0x20000000u)), two24);
  k.minus_b_half = mpq_class(mpz_class(signed_word(bw[q])), two24);
  k.c_half = mpq_class(mpz_class(static_cast<unsigned long>(cw[q])), two31);
  return k;
}

/// x cut to a multiple of 2^-24 by the rule: an integer count of 2^-24.
mpz_class on_grid(const mpq_class& x, Grid g) {
  const mpq_class scaled = x * mpq_class(mpz_class(1) << 24);
  mpz_class n;
  switch (g) {
    case Grid::toward_zero:
      mpz_tdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
      break;
    case Grid::floor:
      mpz_fdiv_q(n.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
      break;
    case Grid::nearest: {
      // Half away from zero: floor(|x| + 1/2) with x's sign.
      const mpq_class mag = abs(scaled) + mpq_class(1, 2);
      mpz_fdiv_q(n.get_mpz_t(), mag.get_num_mpz_t(), mag.get_den_mpz_t());
      if (sgn(scaled) < 0) n = -n;
      break;
    }
  }
  return n;
}

}  // namespace

Steps sqrt_steps(hfpmodel::Model& model, std::uint32_t w, bool guard_digit, Grid grid) {
  using hfpmodel::Kind;
  Steps s;
  // x = 16^e M, M = fraction / 2^24, e = characteristic - 64 = 2P - Q.
  const long e = static_cast<long>((w >> 24) & 0x7f) - 64;
  const mpq_class m(mpz_class(static_cast<unsigned long>(w & 0xFFFFFFu)), mpz_class(1) << 24);
  const int q = static_cast<int>(((e % 2) + 2) % 2);
  const long p = (e + q) / 2;
  const Constants k = constants(q);
  // y0 = 16^P (A' - B'/(C + M)) with A' = A 4^-Q, B' = B 4^-Q; the correction -B/(C+M) is
  // (-B/2)/((C + M)/2), cut to 2^-24.
  const mpq_class correction = k.minus_b_half / (k.c_half + m / 2);
  const mpz_class seed_frac = on_grid(k.a, Grid::toward_zero) + on_grid(correction, grid);
  // A's words are exact multiples of 2^-24, so on_grid(k.a) is A itself.
  if (seed_frac < (mpz_class(1) << 20) || seed_frac >= (mpz_class(1) << 24)) {
    s.ok = false;  // the seed would not be a normalized short fraction
    return s;
  }
  s.seed = (static_cast<std::uint64_t>(64 + p) << 24) | seed_frac.get_ui();
  const std::uint64_t half = 0x40800000u;
  auto value = [&s](const hfpmodel::Result& r) {
    if (r.kind != Kind::value || r.word == 0) s.ok = false;
    return r.word;
  };
  // y1 = fl(fl(fl(x / y0) + y0) * 0.5).
  const std::uint64_t d = value(model.divide(w, s.seed));
  const std::uint64_t sum = value(model.add(d, s.seed, false, guard_digit));
  s.y1 = value(model.multiply(sum, half));
  s.q = value(model.divide(w, s.y1));
  // y1 + one unit of the last digit at the seed's characteristic. Whatever the two
  // characteristics, that unit lies at or above y1's guard digit, so under either add rule
  // the sum is the exact sum truncated: exact unless it carries out of the fraction, where
  // the digit shifted out is 0.
  mpz_t n, unit;
  mpz_inits(n, unit, nullptr);
  const long kn = model.value_of(s.y1, n);
  const long ku = 4 * (static_cast<long>(s.seed >> 24) - 64 - 6);
  mpz_set_ui(unit, 1);
  // n 2^kn + 2^ku on the finer of the two grids.
  if (ku >= kn) {
    mpz_mul_2exp(unit, unit, static_cast<mp_bitcnt_t>(ku - kn));
    mpz_add(n, n, unit);
  } else {
    mpz_mul_2exp(n, n, static_cast<mp_bitcnt_t>(kn - ku));
    mpz_add(n, n, unit);
  }
  const std::uint64_t y1u = value(model.encode(n, ku >= kn ? kn : ku, false));
  mpz_clears(n, unit, nullptr);
  // y2 = fl(fl(fl(y1u - q) * 0.5) + q).
  const std::uint64_t diff = model.add(y1u, s.q, true, guard_digit).word;  // may be 0
  const std::uint64_t halfdiff = diff == 0 ? 0 : value(model.multiply(diff, half));
  s.result = halfdiff == 0 ? s.q : value(model.add(halfdiff, s.q, false, guard_digit));
  return s;
}

std::uint32_t rounded_root(hfpmodel::Model& model, std::uint32_t w) {
  // The truncated root t, then t or its successor by comparing x with (t + ulp/2)^2.
  const std::uint64_t t = model.sqrt(w).word;
  mpz_t x, r, lhs, rhs;
  mpz_inits(x, r, lhs, rhs, nullptr);
  const long kx = model.value_of(w, x);
  const long kr = model.value_of(t, r);
  // (2r + 1)^2 2^(2kr - 2) against x 2^kx, both brought to 2^min.
  mpz_mul_2exp(lhs, r, 1);
  mpz_add_ui(lhs, lhs, 1);
  mpz_mul(lhs, lhs, lhs);
  const long kl = 2 * kr - 2;
  mpz_set(rhs, x);
  if (kl > kx)
    mpz_mul_2exp(lhs, lhs, static_cast<mp_bitcnt_t>(kl - kx));
  else
    mpz_mul_2exp(rhs, rhs, static_cast<mp_bitcnt_t>(kx - kl));
  std::uint32_t out = static_cast<std::uint32_t>(t);
  if (mpz_cmp(rhs, lhs) >= 0) {
    mpz_add_ui(r, r, 1);
    out = static_cast<std::uint32_t>(model.encode(r, kr, false).word);
  }
  mpz_clears(x, r, lhs, rhs, nullptr);
  return out;
}

}  // namespace sqrtmodel
