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

}  // namespace memo_test
