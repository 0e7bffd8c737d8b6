#include "properties/hexfloat.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "flight/hfp.hpp"

namespace dpcheck::properties {

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string roundtrip(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

namespace {

/// X'hhhhhhhh' (short) or X'hhhhhhhhhhhhhhhh' (long): the value, when a double holds it
/// exactly (every short word; long words of at most 53 significant bits).
std::optional<double> parse_word(std::string_view text) {
  std::string error;
  if (text.size() == 11) {
    flight::hfp32 h;
    if (!flight::parse_hex_word(text, h, error)) return std::nullopt;
    return static_cast<double>(h);
  }
  flight::hfp64 h;
  if (!flight::parse_hex_word(text, h, error)) return std::nullopt;
  const auto wide = static_cast<long double>(h);  // exact: 56 bits fit 64
  const auto x = static_cast<double>(wide);
  if (static_cast<long double>(x) != wide) return std::nullopt;
  return x;
}

/// The whole of text is a complete number token: [-] then a C99 hex float with its binary
/// exponent, 0x<h>[.<h>...]p<+|-><d>... (what %a prints), or a decimal <d>[.<d>...][e[+|-]<d>].
/// strtod alone would also take "0x1.8" (no exponent), leading blanks, "inf" or "nan(...)".
bool complete_number(std::string_view t) {
  std::size_t i = 0;
  const auto run = [&](auto is) {
    const std::size_t start = i;
    while (i < t.size() && is(static_cast<unsigned char>(t[i]))) ++i;
    return i > start;
  };
  const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
  const auto hexdigit = [](unsigned char c) { return std::isxdigit(c) != 0; };
  const auto at = [&](std::string_view chars) {
    return i < t.size() && chars.find(t[i]) != std::string_view::npos;
  };
  if (at("-")) ++i;
  if (t.substr(i, 2) == "0x" || t.substr(i, 2) == "0X") {
    i += 2;
    if (!run(hexdigit)) return false;
    if (at(".") && (++i, !run(hexdigit))) return false;
    if (!at("pP")) return false;
    ++i;
    if (at("+-")) ++i;
    return run(digit) && i == t.size();
  }
  if (!run(digit)) return false;
  if (at(".") && (++i, !run(digit))) return false;
  if (at("eE")) {
    ++i;
    if (at("+-")) ++i;
    if (!run(digit)) return false;
  }
  return i == t.size();
}

}  // namespace

std::optional<double> parse_double(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.size() > 2 && (text[0] == 'X' || text[0] == 'x') && text[1] == '\'')
    return parse_word(text);
  if (!complete_number(text)) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace dpcheck::properties
