// The independent HFP model (see hfp_model.hpp): exact GMP integer arithmetic on decoded
// words, then the documented rule, written out step by step. Deliberately unlike the
// emulator's fixed-width code: no __int128, no shift-and-sticky tricks, no templates.
#include "tests/flight/hfp_model.hpp"

#include <cfloat>
#include <cstring>
#include <stdexcept>

namespace hfpmodel {

static_assert(sizeof(unsigned long) == 8, "mpz_*_ui carry a whole 64-bit word");

namespace {

long floor_div(long a, long b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

Model::Model(int digits) : digits_(digits) {
  if (digits != 6 && digits != 14) throw std::invalid_argument("hfpmodel: digits must be 6 or 14");
  mpz_inits(a_, b_, t_, u_, f_, nullptr);
}

Model::~Model() { mpz_clears(a_, b_, t_, u_, f_, nullptr); }

bool Model::valid(std::uint64_t w) const {
  if (word_bits() == 32 && (w >> 32) != 0) return false;
  if (w == 0) return true;
  // First fraction digit: the 4 bits just below the characteristic.
  return ((w >> (4 * digits_ - 4)) & 0xf) != 0;
}

long Model::value_of(std::uint64_t w, mpz_t out) const {
  if (w == 0) {
    mpz_set_ui(out, 0);
    return 0;
  }
  const int fb = 4 * digits_;
  const bool negative = ((w >> (word_bits() - 1)) & 1) != 0;
  const long characteristic = static_cast<long>((w >> fb) & 0x7f);
  mpz_set_ui(out, static_cast<unsigned long>(w & ((std::uint64_t(1) << fb) - 1)));
  if (negative) mpz_neg(out, out);
  // value = 0.f1f2...fD x 16^(characteristic - 64) = fraction x 16^(characteristic - 64 - D)
  return 4 * (characteristic - 64 - digits_);
}

Result Model::pack(bool negative, long exponent, const mpz_t fraction) {
  // The model checks its own normal form: 16^(D-1) <= fraction < 16^D.
  if (mpz_sizeinbase(fraction, 16) != static_cast<std::size_t>(digits_))
    throw std::logic_error("hfpmodel: fraction not normalized");
  const long characteristic = exponent + 64;
  Result r;
  if (characteristic > 127) {
    r.kind = Kind::overflow;  // program interrupt, nothing stored
    return r;
  }
  if (characteristic < 0) {
    r.underflow = 1;  // mask off: a true zero is stored
    return r;
  }
  r.word = (negative ? std::uint64_t(1) << (word_bits() - 1) : 0) |
           (std::uint64_t(characteristic) << (4 * digits_)) | mpz_get_ui(fraction);
  return r;
}

Result Model::encode(const mpz_t n, long k, bool round) {
  if (mpz_sgn(n) == 0) return Result{};
  const bool negative = mpz_sgn(n) < 0;
  mpz_abs(t_, n);
  // 2^top <= |value| < 2^(top+1); the hex exponent E has 16^(E-1) <= |value| < 16^E.
  const long top = k + static_cast<long>(mpz_sizeinbase(t_, 2)) - 1;
  long e = floor_div(top, 4) + 1;
  // The last kept digit has weight 16^(E-D) = 2^(4(E-D)).
  const long s = k - 4 * (e - digits_);
  if (s >= 0) {
    mpz_mul_2exp(f_, t_, static_cast<mp_bitcnt_t>(s));
  } else {
    const bool first_dropped_bit = mpz_tstbit(t_, static_cast<mp_bitcnt_t>(-s - 1)) != 0;
    mpz_fdiv_q_2exp(f_, t_, static_cast<mp_bitcnt_t>(-s));
    // Half up in magnitude: the dropped part is >= half a unit exactly when its top bit is set.
    if (round && first_dropped_bit) mpz_add_ui(f_, f_, 1);
    if (mpz_sizeinbase(f_, 16) > static_cast<std::size_t>(digits_)) {  // rounded up to 16^D
      mpz_fdiv_q_2exp(f_, f_, 4);
      ++e;
    }
  }
  return pack(negative, e, f_);
}

Result Model::encode_rational(bool negative, const mpz_t p, const mpz_t q, bool round) {
  // p, q > 0. Start from the bit lengths' estimate of E and correct it by at most a step or
  // two until the quotient has exactly D digits.
  long e =
      floor_div(static_cast<long>(mpz_sizeinbase(p, 2)) - static_cast<long>(mpz_sizeinbase(q, 2)),
                4) +
      1;
  for (;;) {
    const long scale = 4 * (static_cast<long>(digits_) - e);  // f = floor(p/q * 2^scale)
    if (scale >= 0) {
      mpz_mul_2exp(a_, p, static_cast<mp_bitcnt_t>(scale));
      mpz_set(b_, q);
    } else {
      mpz_set(a_, p);
      mpz_mul_2exp(b_, q, static_cast<mp_bitcnt_t>(-scale));
    }
    mpz_tdiv_qr(f_, t_, a_, b_);
    const std::size_t n = mpz_sizeinbase(f_, 16);
    if (mpz_sgn(f_) != 0 && n == static_cast<std::size_t>(digits_)) break;
    e += (mpz_sgn(f_) != 0 && n > static_cast<std::size_t>(digits_)) ? 1 : -1;
  }
  if (round) {
    mpz_mul_2exp(t_, t_, 1);
    if (mpz_cmp(t_, b_) >= 0) mpz_add_ui(f_, f_, 1);  // remainder >= half a unit
    if (mpz_sizeinbase(f_, 16) > static_cast<std::size_t>(digits_)) {
      mpz_fdiv_q_2exp(f_, f_, 4);
      ++e;
    }
  }
  return pack(negative, e, f_);
}

void Model::truncate_to_grid(mpz_t n, long k, long grid) {
  if (grid <= k)
    mpz_mul_2exp(n, n, static_cast<mp_bitcnt_t>(k - grid));
  else
    mpz_tdiv_q_2exp(n, n, static_cast<mp_bitcnt_t>(grid - k));  // toward zero: magnitude
}

Result Model::add(std::uint64_t a, std::uint64_t b, bool subtract, bool guard_digit) {
  if (!valid(a) || !valid(b)) return Result{Kind::invalid};
  return add_any(a, b, subtract, guard_digit);
}

Result Model::add_any(std::uint64_t a, std::uint64_t b, bool subtract, bool guard_digit) {
  if (word_bits() == 32 && ((a | b) >> 32) != 0) return Result{Kind::invalid};
  long ka = value_of(a, a_);
  long kb = value_of(b, b_);
  if (subtract) mpz_neg(b_, b_);
  const long ca = static_cast<long>((a >> (4 * digits_)) & 0x7f);
  const long cb = static_cast<long>((b >> (4 * digits_)) & 0x7f);
  if (guard_digit && ca != cb) {
    // A22-6821, Add Normalized: the fraction with the smaller characteristic is shifted right
    // by the difference; of what is shifted out, one guard digit is kept. So that operand
    // becomes its magnitude truncated to D + 1 digits at the larger characteristic's scale.
    const long larger = ca > cb ? ca : cb;
    const long grid = 4 * (larger - 64 - digits_ - 1);
    if (ca < cb) {
      truncate_to_grid(a_, ka, grid);
      ka = grid;
    } else {
      truncate_to_grid(b_, kb, grid);
      kb = grid;
    }
  }
  // The (intermediate) sum, exact.
  const long k = ka < kb ? ka : kb;
  mpz_mul_2exp(a_, a_, static_cast<mp_bitcnt_t>(ka - k));
  mpz_mul_2exp(b_, b_, static_cast<mp_bitcnt_t>(kb - k));
  mpz_add(u_, a_, b_);
  if (mpz_sgn(u_) == 0) {
    // "When the resulting fraction is zero ... the characteristic is made zero, yielding a
    // true zero" and, mask off, the significance exception is only recorded.
    Result r;
    r.significance = 1;
    return r;
  }
  // Normalization (the guard digit takes part) and truncation to D digits: the truncation
  // of the intermediate value to D significant digits.
  return encode(u_, k, false);
}

Result Model::multiply(std::uint64_t a, std::uint64_t b) {
  if (!valid(a) || !valid(b)) return Result{Kind::invalid};
  const long ka = value_of(a, a_);
  const long kb = value_of(b, b_);
  mpz_mul(u_, a_, b_);  // exact product; zero gives a true zero, no significance (A22-6821)
  return encode(u_, ka + kb, false);
}

Result Model::divide(std::uint64_t a, std::uint64_t b) {
  if (!valid(a) || !valid(b)) return Result{Kind::invalid};
  if (b == 0) return Result{Kind::divide_by_zero};
  if (a == 0) return Result{};
  const long ka = value_of(a, a_);
  const long kb = value_of(b, b_);
  // |a/b| > 16^-1 relative to the fractions; scaled by 2^s = 16^(D+3) the integer quotient
  // has at least D + 2 digits, and 2^(ka-kb-s) is a hex-digit grid: its floor truncates to
  // D digits exactly as the real quotient does.
  const long s = 4 * (digits_ + 3);
  mpz_mul_2exp(a_, a_, static_cast<mp_bitcnt_t>(s));
  mpz_tdiv_q(u_, a_, b_);
  return encode(u_, ka - kb - s, false);
}

Result Model::sqrt(std::uint64_t a) {
  if (!valid(a)) return Result{Kind::invalid};
  if (a == 0) return Result{};
  const long k = value_of(a, a_);
  if (mpz_sgn(a_) < 0) return Result{Kind::invalid};
  // sqrt(f 2^k) = sqrt(f 2^(k-2g)) 2^g. g: a hex-digit grid D + 2 digits below the root's
  // leading digit or finer, with k - 2g even and >= 0, so f 2^(k-2g) is an integer.
  const long g = 4 * floor_div(k, 8) - 4 * (digits_ + 2);
  mpz_mul_2exp(a_, a_, static_cast<mp_bitcnt_t>(k - 2 * g));
  mpz_sqrt(u_, a_);  // floor of the exact root at scale 2^g
  return encode(u_, g, false);
}

int Model::compare(std::uint64_t a, std::uint64_t b) {
  const long ka = value_of(a, a_);
  const long kb = value_of(b, b_);
  const long k = ka < kb ? ka : kb;
  mpz_mul_2exp(a_, a_, static_cast<mp_bitcnt_t>(ka - k));
  mpz_mul_2exp(b_, b_, static_cast<mp_bitcnt_t>(kb - k));
  const int c = mpz_cmp(a_, b_);
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

Result Model::from_double(double x, bool round) {
  // IEEE binary64 from its bits: sign, 11-bit biased exponent, 52-bit trailing significand.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  const long field = static_cast<long>((bits >> 52) & 0x7ff);
  const std::uint64_t trailing = bits & ((std::uint64_t(1) << 52) - 1);
  if (field == 0x7ff) return Result{Kind::invalid};
  mpz_set_ui(
      u_, static_cast<unsigned long>(field == 0 ? trailing : trailing | (std::uint64_t(1) << 52)));
  if ((bits >> 63) != 0) mpz_neg(u_, u_);
  return encode(u_, field == 0 ? -1074 : field - 1075, round);
}

Result Model::from_long_double(long double x, bool round) {
  // x87 extended: 64-bit significand with explicit integer bit, then 15-bit exponent + sign.
  static_assert(LDBL_MANT_DIG == 64, "the model decodes the x87 80-bit format");
  unsigned char bytes[sizeof(long double)] = {};
  std::memcpy(bytes, &x, sizeof x);
  std::uint64_t mant = 0;
  for (int i = 7; i >= 0; --i) mant = (mant << 8) | bytes[i];
  const unsigned se = static_cast<unsigned>(bytes[8]) | (static_cast<unsigned>(bytes[9]) << 8);
  const long field = static_cast<long>(se & 0x7fff);
  if (field == 0x7fff) return Result{Kind::invalid};
  mpz_set_ui(u_, static_cast<unsigned long>(mant));
  if ((se >> 15) != 0) mpz_neg(u_, u_);
  return encode(u_, (field == 0 ? 1 : field) - 16383 - 63, round);
}

Result Model::from_decimal(const std::string& text, bool round) {
  // [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit. An exponent of
  // more than 9 digits is not read (the text is then invalid to the model): none is drawn.
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string mantissa;
  long point_shift = 0;
  bool point = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      mantissa += c;
      if (point) --point_shift;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (mantissa.empty()) return Result{Kind::invalid};
  long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) eneg = text[i++] == '-';
    const std::size_t start = i;
    for (; i < text.size() && text[i] >= '0' && text[i] <= '9' && i - start < 9; ++i)
      exponent = exponent * 10 + (text[i] - '0');
    if (i == start) return Result{Kind::invalid};
    if (eneg) exponent = -exponent;
  }
  if (i != text.size()) return Result{Kind::invalid};
  mpz_set_str(u_, mantissa.c_str(), 10);
  if (mpz_sgn(u_) == 0) return Result{};
  const long e10 = exponent + point_shift;
  mpz_t p, q;
  mpz_init(p);
  mpz_init_set_ui(q, 1);
  mpz_set(p, u_);
  mpz_ui_pow_ui(t_, 10, static_cast<unsigned long>(e10 >= 0 ? e10 : -e10));
  if (e10 >= 0)
    mpz_mul(p, p, t_);
  else
    mpz_set(q, t_);
  const Result r = encode_rational(negative, p, q, round);
  mpz_clears(p, q, nullptr);
  return r;
}

Result Model::convert(const Model& from, std::uint64_t w) {
  if (!from.valid(w)) return Result{Kind::invalid};
  const long k = from.value_of(w, u_);
  return encode(u_, k, false);
}

std::string Model::decimal(const mpz_t n, long k) {
  mpz_t d;
  mpz_init(d);
  std::string exponent;
  if (k >= 0) {
    mpz_mul_2exp(d, n, static_cast<mp_bitcnt_t>(k));
    exponent = "e0";
  } else {
    // n 2^k = n 5^-k / 10^-k
    mpz_ui_pow_ui(d, 5, static_cast<unsigned long>(-k));
    mpz_mul(d, d, n);
    exponent = "e-" + std::to_string(-k);
  }
  std::string s(mpz_sizeinbase(d, 10) + 2, '\0');
  mpz_get_str(s.data(), 10, d);
  s.resize(std::strlen(s.c_str()));
  mpz_clear(d);
  return s + exponent;
}

}  // namespace hfpmodel
