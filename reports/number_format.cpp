#include "reports/number_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace dpcheck::reports {
namespace {
const char* non_finite(double v) {
  if (std::isnan(v)) return "NaN";
  return v > 0 ? "inf" : "-inf";
}
}  // namespace

std::string format_number(double v, int sig) {
  if (!std::isfinite(v)) return non_finite(v);
  if (v == 0) return "0";
  return fmt::format("{:.{}g}", v, sig);
}

std::string format_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return non_finite(v);
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string exact_decimal(std::uint64_t mantissa, int exp2, bool negative) {
  if (mantissa == 0) return "0";
  // Decimal digits, least significant first: mantissa × 2^exp2, or mantissa × 5^-exp2
  // shifted -exp2 places right (2^-k = 5^k / 10^k).
  std::vector<int> d;
  for (std::uint64_t m = mantissa; m > 0; m /= 10) d.push_back(static_cast<int>(m % 10));
  const int factor = exp2 >= 0 ? 2 : 5;
  for (int k = 0; k < std::abs(exp2); ++k) {
    int carry = 0;
    for (int& digit : d) {
      const int v = digit * factor + carry;
      digit = v % 10, carry = v / 10;
    }
    for (; carry > 0; carry /= 10) d.push_back(carry % 10);
  }
  const std::size_t point = exp2 >= 0 ? 0 : static_cast<std::size_t>(-exp2);
  while (d.size() <= point) d.push_back(0);  // a leading "0." needs its zeros
  std::string out = negative ? "-" : "";
  for (std::size_t i = d.size(); i-- > point;) out += static_cast<char>('0' + d[i]);
  std::string frac;
  for (std::size_t i = point; i-- > 0;) frac += static_cast<char>('0' + d[i]);
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  return frac.empty() ? out : out + "." + frac;
}

}  // namespace dpcheck::reports
