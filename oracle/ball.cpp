#include "oracle/ball.hpp"

#include <flint/fmpz.h>

#include <string_view>

namespace dpcheck::oracle {

namespace {

// 128 bits until a certifier says otherwise: enough for a stray Ball built outside one.
thread_local long g_prec = 128;

bool is_decimal_digit(char c) { return c >= '0' && c <= '9'; }

/// Splits [+-]digits[.digits][(e|E)[+-]digits] into an integer mantissa text and a power
/// of ten. False on anything else.
bool split_decimal(std::string_view s, std::string& mantissa, long long& exp10) {
  std::size_t i = 0;
  mantissa.clear();
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-') mantissa = "-";
    ++i;
  }
  std::size_t digits = 0;
  long long frac = 0;
  for (; i < s.size() && is_decimal_digit(s[i]); ++i, ++digits) mantissa += s[i];
  if (i < s.size() && s[i] == '.') {
    for (++i; i < s.size() && is_decimal_digit(s[i]); ++i, ++digits, ++frac) mantissa += s[i];
  }
  if (digits == 0) return false;
  long long e = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool neg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    std::size_t exp_digits = 0;
    for (; i < s.size() && is_decimal_digit(s[i]) && exp_digits < 10; ++i, ++exp_digits)
      e = e * 10 + (s[i] - '0');
    if (exp_digits == 0 || exp_digits > 9) return false;
    if (neg) e = -e;
  }
  exp10 = e - frac;
  return i == s.size();
}

}  // namespace

BallPrecision::BallPrecision(long bits) : saved_(g_prec) { g_prec = bits; }
BallPrecision::~BallPrecision() { g_prec = saved_; }
long BallPrecision::bits() { return g_prec; }

Ball::Ball() { arb_init(x_); }
Ball::Ball(int n) : Ball() { arb_set_si(x_, n); }
Ball::Ball(double x) : Ball() { arb_set_d(x_, x); }

Ball::Ball(const std::string& decimal) : Ball() {
  std::string mantissa;
  long long exp10 = 0;
  fmpz_t m;
  fmpz_init(m);
  if (!split_decimal(decimal, mantissa, exp10) || fmpz_set_str(m, mantissa.c_str(), 10) != 0) {
    fmpz_clear(m);
    arb_indeterminate(x_);
    return;
  }
  // m · 10^e: the integer mantissa is exact, the power of ten is a ball, and the product
  // (or quotient) carries the one rounding in its radius.
  arb_set_fmpz(x_, m);
  fmpz_clear(m);
  if (exp10 != 0) {
    arb_t p;
    arb_init(p);
    arb_ui_pow_ui(p, 10, static_cast<ulong>(exp10 < 0 ? -exp10 : exp10), g_prec);
    if (exp10 > 0)
      arb_mul(x_, x_, p, g_prec);
    else
      arb_div(x_, x_, p, g_prec);
    arb_clear(p);
  }
}

Ball::Ball(const Ball& o) : Ball() { arb_set(x_, o.x_); }
Ball::Ball(Ball&& o) noexcept : Ball() { arb_swap(x_, o.x_); }
Ball& Ball::operator=(const Ball& o) {
  if (this != &o) arb_set(x_, o.x_);
  return *this;
}
Ball& Ball::operator=(Ball&& o) noexcept {
  arb_swap(x_, o.x_);
  return *this;
}
Ball::~Ball() { arb_clear(x_); }

Ball Ball::pi() {
  Ball r;
  arb_const_pi(r.x_, g_prec);
  return r;
}

Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.x_, a.x_, b.x_, g_prec);
  return r;
}
Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.x_, a.x_, b.x_, g_prec);
  return r;
}
Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  arb_mul(r.x_, a.x_, b.x_, g_prec);
  return r;
}
Ball operator/(const Ball& a, const Ball& b) {
  Ball r;
  arb_div(r.x_, a.x_, b.x_, g_prec);
  return r;
}
Ball operator-(const Ball& a) {
  Ball r;
  arb_neg(r.x_, a.x_);
  return r;
}

namespace {
template <void (*F)(arb_t, const arb_t, slong)>
Ball apply(const Ball& x) {
  Ball r;
  F(r.get(), x.get(), g_prec);
  return r;
}
}  // namespace

Ball sqrt(const Ball& x) { return apply<arb_sqrt>(x); }
Ball sin(const Ball& x) { return apply<arb_sin>(x); }
Ball cos(const Ball& x) { return apply<arb_cos>(x); }
Ball atan(const Ball& x) { return apply<arb_atan>(x); }
Ball asin(const Ball& x) { return apply<arb_asin>(x); }
Ball acos(const Ball& x) { return apply<arb_acos>(x); }
Ball atan2(const Ball& y, const Ball& x) {
  Ball r;
  arb_atan2(r.get(), y.get(), x.get(), g_prec);
  return r;
}
Ball abs(const Ball& x) {
  Ball r;
  arb_abs(r.get(), x.get());
  return r;
}
bool isfinite(const Ball& x) { return arb_is_finite(x.get()) != 0; }

std::string arb_library() { return std::string("Arb ") + arb_version; }

}  // namespace dpcheck::oracle
