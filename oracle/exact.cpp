#include "oracle/exact.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dpcheck::oracle {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Grammar: sign? (digits ('.' digits?)? | '.' digits) (('e'|'E') sign? digits)?
bool is_strict_decimal(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa_digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++mantissa_digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    // An exponent of more than 9 digits cannot be meant; refusing it keeps the
    // multiprecision parsers away from absurd allocations.
    while (i < n && is_digit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0 || exp_digits > 9) return false;
  }
  return i == n;
}

}  // namespace

std::optional<Exact> Exact::parse_decimal(std::string_view text) {
  if (!is_strict_decimal(text)) return std::nullopt;
  Exact e;
  e.text_ = std::string(text);
  return e;
}

Exact Exact::from_double(double x) {
  if (!std::isfinite(x))
    throw std::invalid_argument("oracle::Exact::from_double: non-finite input");
  Exact e;
  e.double_ = x;
  e.is_double_ = true;
  return e;
}

std::string Exact::text() const {
  if (!is_double_) return text_;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", double_);
  return buf;
}

}  // namespace dpcheck::oracle
