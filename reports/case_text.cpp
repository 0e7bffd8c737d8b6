#include "reports/case_text.hpp"

#include <charconv>
#include <cstdint>
#include <string_view>

#include "reports/doc_helpers.hpp"
#include "reports/number_format.hpp"

namespace dpcheck::reports {
namespace {

// "0x1.8p+1" → "3": 17 significant digits, which round-trip a double; an IBM hexadecimal
// word (X'41300000' short, X'4130000000000000' long: sign, excess-64 exponent of 16, and a
// 6- or 14-digit fraction) → its exact value, as a variant in hfp32 or hfp64 computed with.
std::string case_value_decimal(std::string_view v) {
  if (v.size() >= 3 && v.substr(0, 2) == "X'" && v.back() == '\'') {
    const std::string_view hex = v.substr(2, v.size() - 3);
    std::uint64_t word = 0;
    const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), word, 16);
    if (ec != std::errc() || end != hex.data() + hex.size() ||
        (hex.size() != 8 && hex.size() != 16))
      return std::string(v);
    const int bits = static_cast<int>(hex.size()) * 4, digits = (bits - 8) / 4;
    const bool negative = (word >> (bits - 1)) & 1;
    const int exponent = static_cast<int>((word >> (bits - 8)) & 0x7F) - 64;
    const std::uint64_t fraction = word & ((std::uint64_t{1} << (bits - 8)) - 1);
    return exact_decimal(fraction, 4 * (exponent - digits), negative);
  }
  const bool neg = !v.empty() && v.front() == '-';
  std::string_view h = neg ? v.substr(1) : v;
  if (h.substr(0, 2) != "0x" && h.substr(0, 2) != "0X") return std::string(v);
  h.remove_prefix(2);
  double x = 0;
  const auto [end, ec] = std::from_chars(h.data(), h.data() + h.size(), x, std::chars_format::hex);
  if (ec != std::errc() || end != h.data() + h.size()) return std::string(v);
  return format_number(neg ? -x : x, 17);
}

}  // namespace

std::string case_decimal(const std::string& c) {
  std::string out;
  std::size_t pos = 0;
  while (pos < c.size()) {
    auto sp = c.find(' ', pos);
    if (sp == std::string::npos) sp = c.size();
    const std::string field = c.substr(pos, sp - pos);
    const auto eq = field.find('=');
    std::string d = eq == std::string::npos ? field : field.substr(0, eq + 1);
    if (eq != std::string::npos) {
      std::size_t v = eq + 1;
      while (v <= field.size()) {
        auto comma = field.find(',', v);
        if (comma == std::string::npos) comma = field.size();
        d += (v == eq + 1 ? "" : ", ") +
             case_value_decimal(std::string_view(field).substr(v, comma - v));
        v = comma + 1;
      }
    }
    out += (out.empty() ? "" : " ") + d;
    pos = sp + 1;
  }
  return out;
}

doc::Rich with_case_decimals(const std::string& text) {
  doc::Rich out;
  static constexpr const char* kFields[] = {"delta=", "tol12=", "u=", "v="};
  std::size_t pos = 0;
  for (auto start = text.find("delta="); start != std::string::npos;
       start = text.find("delta=", start + 1)) {
    // Four space-separated fields in order; the last ends at a space or at the text's end,
    // less a closing punctuation mark of the sentence around it.
    std::size_t end = start;
    bool ok = true;
    for (std::size_t k = 0; k < 4 && ok; ++k) {
      ok = text.compare(end, std::char_traits<char>::length(kFields[k]), kFields[k]) == 0;
      end = std::min(text.find(' ', end), text.size());
      if (k < 3) {
        ok = ok && end < text.size();
        ++end;  // past the space
      }
    }
    if (!ok) continue;
    // A value ends in a hex digit, p±digits or a quote, never in sentence punctuation.
    while (end > start && std::string_view(".,;:)").find(text[end - 1]) != std::string_view::npos)
      --end;
    const std::string c = text.substr(start, end - start);
    if (start > pos) out.push_back(doc::text(text.substr(pos, start - pos)));
    out.push_back(doc::code(c));
    out.push_back(doc::text(" (in decimal: "));
    out.push_back(doc::code(case_decimal(c)));
    out.push_back(doc::text(")"));
    pos = end;
    start = end - 1;
  }
  if (pos < text.size() || out.empty()) out.push_back(doc::text(text.substr(pos)));
  return out;
}

}  // namespace dpcheck::reports
