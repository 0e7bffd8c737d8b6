#include "reports/number_format.hpp"

#include <fmt/format.h>

#include <cmath>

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

}  // namespace dpcheck::reports
