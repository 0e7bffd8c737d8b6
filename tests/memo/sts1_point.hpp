#pragma once
// The memo's STS-1 case (JSC-16238 section 2.2): δ = 0.002 rad, λ_ideal = 0.041 deg/s,
// 3.2 s between the first and last samples. One certified oracle answer per sign of δ,
// computed once per test process.
#include <string>

#include "oracle/oracle.hpp"
#include "variants/types.hpp"

namespace memo_test {

using dpcheck::variants::Mp;

inline const std::string kDelta = "0.002";
inline const std::string kLambdaIdeal = "0.041";
inline const std::string kInterval = "3.2";
/// Digits requested from the oracle. 45 (not the minimum 30) so that TOL12 handed to the
/// Mp variants is exact enough for their λ to be compared to ~40 digits.
inline constexpr int kDigits = 45;

/// The oracle's answer at δ = sign·0.002 ("+" or "-").
inline const dpcheck::oracle::MemoAnswer& sts1(char sign = '+') {
  namespace o = dpcheck::oracle;
  auto ask = [](const std::string& delta) {
    return o::memo(o::MemoQuery{*o::Exact::parse_decimal(delta),
                                o::Tolerance{std::nullopt, o::Exact::parse_decimal(kLambdaIdeal)},
                                *o::Exact::parse_decimal(kInterval), kDigits});
  };
  static const o::MemoAnswer plus = ask(kDelta);
  static const o::MemoAnswer minus = ask("-" + kDelta);
  return sign == '-' ? minus : plus;
}

/// Half a unit in the last place of a decimal in scientific notation ("d.ddde±xx"): the
/// largest error of a correctly rounded decimal with that many digits.
inline Mp half_unit_last_place(const std::string& sci) {
  const auto e = sci.find_first_of("eE");
  const auto point = sci.find('.');
  const int exponent = e == std::string::npos ? 0 : std::stoi(sci.substr(e + 1));
  const int after_point =
      point == std::string::npos
          ? 0
          : static_cast<int>((e == std::string::npos ? sci.size() : e) - point - 1);
  return Mp(5) * pow(Mp(10), Mp(exponent - after_point - 1));
}

}  // namespace memo_test
