#include "verify/memo_inputs.hpp"

#include <stdexcept>

#include "oracle/require_certified.hpp"
#include "variants/types.hpp"

namespace dpcheck::verify {

using variants::Mp;

namespace memo_inputs_detail {

oracle::Exact exact(const std::string& text, const char* what) {
  const auto x = oracle::Exact::parse_decimal(text);
  if (!x) throw std::invalid_argument(std::string(what) + ": '" + text + "' is not a decimal");
  return *x;
}

/// Decimal text of x to 15 significant digits, trailing zeros of the mantissa dropped.
std::string decimal_text(const Mp& x) {
  if (x == 0) return "0";
  std::string s = x.str(14, std::ios_base::scientific);  // 14 after the point
  const auto e = s.find('e');
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + s.substr(e);
}

}  // namespace memo_inputs_detail

using memo_inputs_detail::decimal_text;
using memo_inputs_detail::exact;

oracle::Tolerance tolerance_of(const TolCaseConfig& tc) {
  oracle::Tolerance t;
  if (tc.tol12) t.tol12 = exact(*tc.tol12, "tol12");
  if (tc.lambda_ideal_deg_s) t.lambda_ideal_deg_s = exact(*tc.lambda_ideal_deg_s, "lambda_ideal");
  return t;
}

oracle::MemoAnswer memo_at(const std::string& delta_decimal, const TolCaseConfig& tc,
                           const std::string& interval_s) {
  return oracle::memo(oracle::MemoQuery{exact(delta_decimal, "delta"), tolerance_of(tc),
                                        exact(interval_s, "interval"), kOracleDigits});
}

std::string tol12_decimal(const TolCaseConfig& tc, const std::string& interval_s) {
  if (tc.tol12) return *tc.tol12;
  return oracle::certified(memo_at("0", tc, interval_s).tol12, "TOL12").decimal;
}

std::vector<std::string> linear_delta_grid(const std::string& delta_max, int n) {
  if (n < 2) throw std::invalid_argument("a delta grid needs at least 2 points");
  const Mp hi(delta_max);
  std::vector<std::string> g;
  for (int k = 0; k < n - 1; ++k) g.push_back(decimal_text(hi * k / (n - 1)));
  g.push_back(delta_max);  // the configured text itself: the last point is exact
  return g;
}

std::vector<std::string> log_delta_grid(const std::string& delta_max, int n) {
  if (n < 2) throw std::invalid_argument("a delta grid needs at least 2 points");
  const Mp hi(delta_max);
  std::vector<std::string> g;
  for (int k = 0; k < n - 1; ++k) {
    const Mp decades = Mp(kLogDecades) * (n - 1 - k) / (n - 1);
    g.push_back(decimal_text(hi * pow(Mp(10), -decades)));
  }
  g.push_back(delta_max);
  return g;
}

}  // namespace dpcheck::verify
