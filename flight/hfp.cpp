// The parts of the emulator that are not on the arithmetic's hot path: policy and event
// state, conversions from exact values, the elementary functions of exact values, and the
// textual forms (hex words, exact decimals).
#include "flight/hfp.hpp"

#include <gmp.h>
#include <mpfr.h>

#include <cctype>
#include <cmath>
#include <cstdio>


namespace dpcheck::flight {

std::string_view name(AddPolicy p) { return p == AddPolicy::wide ? "wide" : "guard-digit"; }
std::string_view name(ConstantPolicy p) {
  return p == ConstantPolicy::round ? "round" : "truncate";
}
std::string_view name(SqrtModel m) {
  return m == SqrtModel::as_coded ? "as-coded" : "exact-truncated";
}
std::string_view name(UnitModel m) { return m == UnitModel::as_coded ? "as-coded" : "vv6-dot"; }
std::string_view name(CrossModel m) { return m == CrossModel::as_coded ? "as-coded" : "short-ops"; }

namespace detail {

void throw_overflow(const char* op) {
  throw ExponentOverflow(std::string("Hfp: exponent overflow in ") + op +
                         " (the machine takes a program interrupt and stores nothing)");
}

std::uint64_t isqrt(u128 n) {
  if (n == 0) return 0;
  // A long double estimate (64-bit significand) is within a few units; settle exactly.
  u128 r = static_cast<u128>(std::sqrt(static_cast<long double>(n)));
  while (r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return static_cast<std::uint64_t>(r);
}

namespace {

/// An MPFR value of precision bits, cleared on scope exit.
struct Mpfr {
  mpfr_t x;
  explicit Mpfr(mpfr_prec_t bits) { mpfr_init2(x, bits); }
  ~Mpfr() { mpfr_clear(x); }
  Mpfr(const Mpfr&) = delete;
  Mpfr& operator=(const Mpfr&) = delete;
};

/// The working precision for converting into D digits: enough bits beyond the format's
/// 4D that a truncated MPFR result plus its inexact flag decides both truncation and
/// rounding of the exact value (truncations compose; the flag breaks a would-be tie).
constexpr mpfr_prec_t working_bits(int digits) { return 4 * digits + 24; }

/// Converts an MPFR value computed with MPFR_RNDZ (ternary = its inexact flag) into D digits.
template <int D>
Hfp<D> from_mpfr(const mpfr_t v, int ternary, ConstantPolicy p) {
  if (mpfr_zero_p(v)) return Hfp<D>();
  if (!mpfr_number_p(v)) throw InvalidOperand("Hfp: value is not a finite number");
  mpz_t z;
  mpz_init(z);
  const mpfr_exp_t e = mpfr_get_z_2exp(z, v);
  const bool neg = mpz_sgn(z) < 0;
  mpz_abs(z, z);
  // |v| has working_bits(D) <= 80 bits: two 64-bit limbs at most.
  u128 m = 0;
  const std::size_t n = mpz_size(z);
  for (std::size_t i = n; i-- > 0;)
    m = (m << 64) | u128(mpz_getlimbn(z, static_cast<mp_size_t>(i)));
  mpz_clear(z);
  return Hfp<D>::from_scaled(neg, m, static_cast<int>(e), ternary != 0, p);
}

template <int D>
void to_mpfr(mpfr_t out, const Hfp<D>& x) {
  mpfr_set_uj_2exp(out, x.fraction(), x.exp2(), MPFR_RNDN);  // exact: out has >= 64 bits
  if (x.negative()) mpfr_neg(out, out, MPFR_RNDN);
}

using MpfrFn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

template <int D>
Hfp<D> exact_then_convert(const Hfp<D>& x, MpfrFn f) {
  Mpfr in(64), out(working_bits(D));
  to_mpfr(in.x, x);
  const int t = f(out.x, in.x, MPFR_RNDZ);
  return from_mpfr<D>(out.x, t, policy().constants);
}

/// A short result through binary64 when that decides it. x is exact in binary64 and libm's
/// g(x) (glibc: within an ulp or two, 2^-52 relative) lies within 2^-40 |g(x)| of the exact
/// value, so the exact value lies in [lo, hi]; conversion by either constant policy is
/// monotone, so when lo and hi convert alike the exact value converts so too. Otherwise (an
/// exact result such as cos 0 = 1, a result within 2^-40 of a truncation or rounding
/// boundary, which is 1 sine or cosine in 48000 for arguments in [16^-3, 16) and every one
/// for arguments below about 2e-6, or a result out of the comfortable range), MPFR decides.
hfp32 exact_then_convert(const hfp32& x, MpfrFn f, double (*g)(double)) {
  const double y = g(static_cast<double>(x));
  const double a = std::fabs(y);
  if (a >= 0x1p-200 && a <= 0x1p200) {  // false for NaN: MPFR names the bad operand
    const hfp32 lo(y - a * 0x1p-40), hi(y + a * 0x1p-40);
    if (lo == hi) return lo;
  }
  return exact_then_convert(x, f);
}

double libm_cos(double x) { return std::cos(x); }
double libm_sin(double x) { return std::sin(x); }
double libm_acos(double x) { return std::acos(x); }
double libm_asin(double x) { return std::asin(x); }
double libm_tan(double x) { return std::tan(x); }

}  // namespace
}  // namespace detail

template <int D>
Hfp<D> Hfp<D>::from_bits(Word w) {
  const Hfp h = raw(w);
  if (w == 0) return h;
  if (h.fraction() < frac_min)
    throw InvalidOperand("Hfp: operand is not normalized (first fraction digit zero)");
  return h;
}

template <int D>
Hfp<D> Hfp<D>::from_scaled(bool neg, detail::u128 mant, int exp2, bool inexact, ConstantPolicy p) {
  using detail::u128;
  if (mant == 0) return Hfp();
  const auto hi = static_cast<std::uint64_t>(mant >> 64), lo = static_cast<std::uint64_t>(mant);
  const int len = hi != 0 ? 128 - std::countl_zero(hi) : 64 - std::countl_zero(lo);  // bits
  const int top = exp2 + len - 1;  // 2^top <= |value| < 2^(top + 1)
  // Hex exponent e with 16^(e-1) <= |value| < 16^e; floor division for negative top.
  const int e = (top >= 0 ? top / 4 : -((-top + 3) / 4)) + 1;
  const int s = exp2 - 4 * (e - D);  // value = mant 2^s units of the last fraction digit
  u128 frac;
  bool up = false;
  if (s >= 0) {
    frac = mant << s;
    // Below the last digit lies only the inexact remainder, < 2^exp2 <= one unit: its
    // size against half a unit is unknown, so callers pass enough bits (s < 0) when inexact.
    if (inexact && p == ConstantPolicy::round)
      throw std::logic_error("Hfp::from_scaled: too few bits to round");
  } else {
    frac = mant >> -s;
    const u128 rem = mant & ((u128(1) << -s) - 1);
    const u128 half = u128(1) << (-s - 1);
    // Round half up in magnitude, as the S/370 rounding instructions (LRER, LRDR) do: add
    // one at the first dropped position, then truncate.
    up = p == ConstantPolicy::round && rem >= half;
  }
  int exp = e;
  if (up && ++frac == frac_limit) {
    frac = frac_min;
    ++exp;
  }
  return pack(neg, exp, static_cast<std::uint64_t>(frac), "conversion");
}

template <int D>
Hfp<D>::Hfp(double x) {
  const auto u = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((u >> 52) & 0x7ff);
  if (biased != 0 && biased != 0x7ff) {
    // Normal: |x| = mant 2^(t - 52), mant in [2^52, 2^53), t = biased - 1023, so the hex
    // exponent is floor(t / 4) + 1 and the fraction's last digit weighs 2^(4(e - D)): the
    // fraction is mant shifted right by 32 - (t mod 4) digits' worth of bits in the short
    // format, left by t mod 4 in the long one (exact: 53 bits fit 56). from_scaled's rule,
    // without its generality.
    const std::uint64_t mant = (u & ((std::uint64_t(1) << 52) - 1)) | (std::uint64_t(1) << 52);
    const int t = biased - 1023;
    int e = (t >> 2) + 1;
    std::uint64_t frac;
    if constexpr (D == 6) {
      const int r = 32 - (t & 3);
      frac = mant >> r;
      // Round half up in magnitude (LRER): the first dropped bit decides.
      if (policy().constants == ConstantPolicy::round && ((mant >> (r - 1)) & 1) != 0 &&
          ++frac == frac_limit) {
        frac = frac_min;
        ++e;
      }
    } else {
      frac = mant << (t & 3);
    }
    *this = pack(x < 0, e, frac, "conversion");
    return;
  }
  if (!std::isfinite(x)) throw InvalidOperand("Hfp: value is not a finite number");
  int e2 = 0;
  const double m = std::frexp(std::fabs(x), &e2);  // |x| = m 2^e2, m in [0.5, 1)
  const auto mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
  *this = from_scaled(x < 0, mant, e2 - 53, false, policy().constants);
}

template <int D>
Hfp<D>::Hfp(long double x) {
  if (!std::isfinite(x)) throw InvalidOperand("Hfp: value is not a finite number");
  int e2 = 0;
  const long double m = std::frexp(std::fabs(x), &e2);
  const auto mant = static_cast<std::uint64_t>(std::ldexp(m, 64));
  *this = from_scaled(x < 0, mant, e2 - 64, false, policy().constants);
}

template <int D>
Hfp<D>::Hfp(const std::string& decimal) {
  detail::Mpfr v(detail::working_bits(D));
  char* end = nullptr;
  // mpfr_strtofr also takes leading blanks, "inf", and '@' as an exponent mark ("1@5"):
  // only sign, digits, point and e/E exponent are a decimal.
  const bool decimal_chars =
      !decimal.empty() && decimal.find_first_not_of("0123456789+-.eE") == std::string::npos;
  const int t = decimal_chars ? mpfr_strtofr(v.x, decimal.c_str(), &end, 10, MPFR_RNDZ) : 0;
  if (!decimal_chars || end == nullptr || *end != '\0')
    throw InvalidOperand("Hfp: '" + decimal +
                         "' is not a decimal number (accepted: [+-]digits[.digits][e[+-]digits])");
  *this = detail::from_mpfr<D>(v.x, t, policy().constants);
}

template <int D>
Hfp<D>::operator double() const {
  const double m = static_cast<double>(fraction());  // rounds to nearest for 56-bit fractions
  // 2^exp2() in [2^-312, 2^228] is a normal double: the product is exact, as ldexp's is.
  const double scale = std::bit_cast<double>(std::uint64_t(exp2() + 1023) << 52);
  return (negative() ? -m : m) * scale;
}

template <int D>
Hfp<D>::operator long double() const {
  const long double m = static_cast<long double>(fraction());  // exact: <= 56 bits
  return std::ldexp(negative() ? -m : m, exp2());
}

hfp32 cos(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_cos, &detail::libm_cos); }
hfp32 sin(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_sin, &detail::libm_sin); }
hfp32 acos(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_acos, &detail::libm_acos); }
hfp32 asin(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_asin, &detail::libm_asin); }
hfp32 tan(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_tan, &detail::libm_tan); }
hfp64 cos(const hfp64& x) { return detail::exact_then_convert(x, &mpfr_cos); }
hfp64 sin(const hfp64& x) { return detail::exact_then_convert(x, &mpfr_sin); }
hfp64 acos(const hfp64& x) { return detail::exact_then_convert(x, &mpfr_acos); }
hfp64 asin(const hfp64& x) { return detail::exact_then_convert(x, &mpfr_asin); }
hfp64 tan(const hfp64& x) { return detail::exact_then_convert(x, &mpfr_tan); }

namespace reference {
hfp32 cos(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_cos); }
hfp32 sin(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_sin); }
hfp32 acos(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_acos); }
hfp32 asin(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_asin); }
hfp32 tan(const hfp32& x) { return detail::exact_then_convert(x, &mpfr_tan); }
}  // namespace reference

template <int D>
std::string hex_word(const Hfp<D>& x) {
  char buf[32];
  if constexpr (D == 6)
    std::snprintf(buf, sizeof buf, "X'%08X'", static_cast<unsigned>(x.bits()));
  else
    std::snprintf(buf, sizeof buf, "X'%016llX'", static_cast<unsigned long long>(x.bits()));
  return buf;
}

template <int D>
std::string exact_decimal(const Hfp<D>& x) {
  if (x.is_zero()) return "0";
  // |x| = f 2^k. For k < 0 it is f 5^-k / 10^-k: the digits of f 5^-k with the point
  // -k places from the right.
  mpz_t z;
  const std::uint64_t f = x.fraction();
  mpz_init(z);
  mpz_import(z, 1, 1, sizeof f, 0, 0, &f);
  const int k = x.exp2();
  if (k >= 0) {
    mpz_mul_2exp(z, z, static_cast<mp_bitcnt_t>(k));
  } else {
    mpz_t p;
    mpz_init(p);
    mpz_ui_pow_ui(p, 5, static_cast<unsigned long>(-k));
    mpz_mul(z, z, p);
    mpz_clear(p);
  }
  char* raw = mpz_get_str(nullptr, 10, z);
  std::string digits(raw);
  void (*freefunc)(void*, std::size_t);
  mp_get_memory_functions(nullptr, nullptr, &freefunc);
  freefunc(raw, digits.size() + 1);
  mpz_clear(z);
  std::string out;
  if (k < 0) {
    const std::size_t places = static_cast<std::size_t>(-k);
    if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
    std::string frac = digits.substr(digits.size() - places);
    while (!frac.empty() && frac.back() == '0') frac.pop_back();
    out = digits.substr(0, digits.size() - places);
    if (!frac.empty()) out += "." + frac;
  } else {
    out = digits;
  }
  return (x.negative() ? "-" : "") + out;
}

template <int D>
bool parse_hex_word(std::string_view text, Hfp<D>& out, std::string& error) {
  constexpr int width = D == 6 ? 8 : 16;
  const std::string accepted = std::string("accepted: X'") + std::string(width, 'h') + "' (" +
                               std::to_string(width) + " hex digits, " +
                               (D == 6 ? "short" : "long") +
                               " format) with a normalized fraction or a true zero";
  std::string_view body = text;
  if (body.size() >= 3 && (body[0] == 'X' || body[0] == 'x') && body[1] == '\'' &&
      body.back() == '\'')
    body = body.substr(2, body.size() - 3);
  if (body.size() != static_cast<std::size_t>(width)) {
    error = "'" + std::string(text) + "' is not a hex word of the " + (D == 6 ? "short" : "long") +
            " format; " + accepted;
    return false;
  }
  std::uint64_t w = 0;
  for (char c : body) {
    const int v = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                  : (c >= 'a' && c <= 'f')                    ? c - 'a' + 10
                  : (c >= 'A' && c <= 'F')                    ? c - 'A' + 10
                                                              : -1;
    if (v < 0) {
      error = "'" + std::string(text) + "' has a character that is not a hex digit; " + accepted;
      return false;
    }
    w = (w << 4) | static_cast<std::uint64_t>(v);
  }
  const auto word = static_cast<typename Hfp<D>::Word>(w);
  if (w != 0 && Hfp<D>::raw(word).fraction() < Hfp<D>::frac_min) {
    error =
        "'" + std::string(text) + "' is not normalized (first fraction digit is 0); " + accepted;
    return false;
  }
  out = Hfp<D>::raw(word);
  return true;
}

template class Hfp<6>;
template class Hfp<14>;
template std::string hex_word(const hfp32&);
template std::string hex_word(const hfp64&);
template std::string exact_decimal(const hfp32&);
template std::string exact_decimal(const hfp64&);
template bool parse_hex_word(std::string_view, hfp32&, std::string&);
template bool parse_hex_word(std::string_view, hfp64&, std::string&);

}  // namespace dpcheck::flight
