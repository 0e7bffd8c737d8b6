#pragma once
// Decimal text into a variant's scalar type with one correct rounding, as a flight
// load would store a premission constant. (Going through double first would round twice.)
#include <cstdlib>
#include <string>

#include "variants/types.hpp"

namespace dpcheck::variants {

/// text must already be a validated decimal (see oracle::Exact::parse_decimal).
template <class T>
T from_decimal(const std::string& text) {
  if constexpr (std::is_same_v<T, float>) {
    return std::strtof(text.c_str(), nullptr);
  } else if constexpr (std::is_same_v<T, double>) {
    return std::strtod(text.c_str(), nullptr);
  } else if constexpr (std::is_same_v<T, long double>) {
    return std::strtold(text.c_str(), nullptr);
  } else {
    return T(text);
  }
}

}  // namespace dpcheck::variants
