// The value-level reading of DSQRT (dsqrt_model.hpp). Every quantity is an exact GMP rational
// or integer; the only cuts are the instructions' own.
#include "tests/flight/dsqrt_model.hpp"

#include <gmpxx.h>

namespace dsqrtmodel {

namespace {

/// A halfword constant read as a signed fraction (binary point after its sign bit).
mpq_class halfword_fraction(unsigned h, int offset) {
  const long v = (h >= 0x8000u ? static_cast<long>(h) - 0x10000L : static_cast<long>(h)) + offset;
  return mpq_class(mpz_class(v), mpz_class(1) << 15);
}

mpz_class floor_of(const mpq_class& x) {
  mpz_class n;
  mpz_fdiv_q(n.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
  return n;
}

}  // namespace

Steps dsqrt_steps(hfpmodel::Model& s, hfpmodel::Model& l, std::uint64_t w, const Options& o) {
  using hfpmodel::Kind;
  Steps st;
  auto value = [&st](const hfpmodel::Result& r) {
    if (r.kind == Kind::overflow) st.overflow = true;
    if (r.kind != Kind::value) st.ok = false;
    return r.word;
  };
  // x = 16^e (M + low digits); the seed and the first pass read only the short part hi.
  const auto hi = static_cast<std::uint32_t>(w >> 32);
  const long e = static_cast<long>((hi >> 24) & 0x7f) - 64;
  const bool odd = ((e % 2) + 2) % 2 == 1;
  const long p = odd ? (e + 1) / 2 : e / 2;  // ceil(e / 2)
  const mpz_class frac(static_cast<unsigned long>(hi & 0xFFFFFFu));
  const mpq_class m(frac, mpz_class(1) << 24);
  // "MANTISSA LT 0.25" / "GE 0.25": the coefficient pair.
  const int k = m < mpq_class(1, 4) ? 0 : 1;
  const unsigned aw[2] = {0xAF76u, 0xF5EFu}, bw[2] = {0x433Eu, 0x219Fu}, cw[2] = {0x0427u, 0x084Du};
  const mpq_class a = halfword_fraction(aw[k], o.a_offset), b = halfword_fraction(bw[k], 0),
                  c = halfword_fraction(cw[k], 0);
  // A X with X's leading halfword (15 fraction bits, the product exact), + B, exact.
  const mpq_class m15(floor_of(m * (mpz_class(1) << 15)), mpz_class(1) << 15);
  const mpq_class linear = a * m15 + b;
  // (A X + B) X: the full product to 2^-31, or the two leading halfwords' product (exact).
  mpq_class product;
  if (o.mr_full_word) {
    product = mpq_class(floor_of(linear * m * (mpz_class(1) << 31)), mpz_class(1) << 31);
  } else {
    const mpq_class l15(floor_of(linear * (mpz_class(1) << 15)), mpz_class(1) << 15);
    product = l15 * m15;
  }
  const mpq_class quadratic = product + c;  // about sqrt(M) / 4
  // The fraction: sqrt(M) ~ 4 q for an even exponent, sqrt(M / 16) ~ q for an odd one,
  // truncated to 24 bits.
  const mpz_class f = floor_of(quadratic * (mpz_class(1) << 24) * (odd ? 1 : 4));
  if (f < (mpz_class(1) << 20) || f >= (mpz_class(1) << 24)) {
    st.ok = false;  // the seed would not be a normalized short fraction
    return st;
  }
  st.seed = (static_cast<std::uint64_t>(64 + p) << 24) | f.get_ui();
  // X2 = fl(fl(fl(x / X1) + X1) * 0.5), short.
  const std::uint64_t d = value(s.divide(hi, st.seed));
  const std::uint64_t sum = value(s.add(d, st.seed, false, o.guard_digit));
  st.x2 = value(s.multiply(sum, 0x40800000u));
  const std::uint64_t x2_long = st.x2 << 32;
  // x - X2 X2, long: the square exact (12 digits) or its short part.
  const std::uint64_t square =
      o.long_square ? value(l.multiply(x2_long, x2_long)) : value(s.multiply(st.x2, st.x2)) << 32;
  st.residual = value(l.add(w, square, true, o.guard_digit));  // may be a true zero
  // (x - X2 X2) / (X2 + X2), short, on the residual's leading word; its trailing word stays.
  const std::uint64_t twice = value(s.add(st.x2, st.x2, false, o.guard_digit));
  const std::uint64_t r_hi = st.residual >> 32, r_lo = st.residual & 0xFFFFFFFFu;
  st.quotient = r_hi == 0 ? 0 : value(s.divide(r_hi, twice));
  const std::uint64_t f0 = (st.quotient << 32) | r_lo;
  if (st.quotient == 0 && r_lo != 0) {
    st.ok = false;  // an unnormalized long operand (never expected)
    return st;
  }
  const std::uint64_t x3 = f0 == 0 ? x2_long : value(l.add(f0, x2_long, false, o.guard_digit));
  st.result = o.mask ? (x3 & 0xFFFFFFFFFFC00000u) : x3;
  return st;
}

double error_in_last_digits(hfpmodel::Model& l, std::uint64_t r, std::uint64_t w) {
  mpz_t nr, nw;
  mpz_inits(nr, nw, nullptr);
  const long kr = l.value_of(r, nr);
  const long kw = l.value_of(w, nw);
  // sqrt(nw 2^kw) / 2^kr, with 32 bits below the last digit: isqrt(nw 2^(kw - 2 kr + 64)).
  constexpr long kGuard = 32;
  const long shift = kw - 2 * kr + 2 * kGuard;  // a multiple of 4, positive for a root
  mpz_class root(nw);
  if (shift >= 0)
    mpz_mul_2exp(root.get_mpz_t(), root.get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
  else
    mpz_fdiv_q_2exp(root.get_mpz_t(), root.get_mpz_t(), static_cast<mp_bitcnt_t>(-shift));
  mpz_sqrt(root.get_mpz_t(), root.get_mpz_t());
  mpz_class diff = (mpz_class(nr) << kGuard) - root;
  const double out = mpq_class(diff, mpz_class(1) << kGuard).get_d();
  mpz_clears(nr, nw, nullptr);
  return out;
}

}  // namespace dsqrtmodel
