#include "properties/pass_case.hpp"

#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "properties/hexfloat.hpp"

namespace dpcheck::properties {

std::string to_fields(const PassCase& c, std::string (*number)(double)) {
  std::string s = "delta=" + number(c.delta) + " tol12=" + number(c.tol12) + " u=";
  for (int i = 0; i < 3; ++i) s += (i ? "," : "") + number(c.u[i]);
  s += " v=";
  for (int i = 0; i < 3; ++i) s += (i ? "," : "") + number(c.v[i]);
  if (c.gimbals) {
    s += " gimbals=";
    for (int i = 0; i < 4; ++i) s += (i ? "," : "") + number((*c.gimbals)[i]);
  }
  return s;
}

std::string to_fields(const PassCase& c) { return to_fields(c, &hex); }

namespace {

// Parses "key=" then n comma-separated numbers at text[pos...], advancing pos.
bool read_numbers(std::string_view text, std::size_t& pos, std::string_view key, double* out,
                  int n) {
  while (pos < text.size() && text[pos] == ' ') ++pos;
  if (text.substr(pos, key.size()) != key || text.substr(pos + key.size(), 1) != "=") return false;
  pos += key.size() + 1;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      if (pos >= text.size() || text[pos] != ',') return false;
      ++pos;
    }
    std::size_t end = pos;
    while (end < text.size() && text[end] != ',' && text[end] != ' ') ++end;
    const auto parsed = parse_double(text.substr(pos, end - pos));
    if (!parsed) return false;
    out[i] = *parsed;
    pos = end;
  }
  return true;
}

}  // namespace

std::optional<PassCase> parse_fields(std::string_view text) {
  PassCase c;
  std::size_t pos = 0;
  if (!read_numbers(text, pos, "delta", &c.delta, 1) ||
      !read_numbers(text, pos, "tol12", &c.tol12, 1) ||
      !read_numbers(text, pos, "u", c.u.data(), 3) || !read_numbers(text, pos, "v", c.v.data(), 3))
    return std::nullopt;
  while (pos < text.size() && text[pos] == ' ') ++pos;
  if (pos != text.size()) {
    std::array<double, 4> g{};
    if (!read_numbers(text, pos, "gimbals", g.data(), 4)) return std::nullopt;
    c.gimbals = g;
    while (pos < text.size() && text[pos] == ' ') ++pos;
  }
  if (pos != text.size()) return std::nullopt;
  return c;
}

void showValue(const PassCase& c, std::ostream& os) {
  os << to_fields(c);
  if (!c.region.empty()) os << " [" << c.region << "]";
}

}  // namespace dpcheck::properties
