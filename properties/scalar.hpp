#pragma once
// The scalar types a property runs in, as a runtime value, so one generic driver can
// iterate over (property, variant, scalar) while the checks stay templates.
#include <array>
#include <optional>
#include <string_view>

#include "variants/types.hpp"

namespace dpcheck::properties {

enum class Scalar { f32, f64, f80, mp };

inline constexpr std::array<Scalar, 4> kAllScalars{Scalar::f32, Scalar::f64, Scalar::f80,
                                                    Scalar::mp};

/// The name used in test names, reports and the CLI's --scalar.
constexpr std::string_view name(Scalar s) {
  switch (s) {
    case Scalar::f32: return "float";
    case Scalar::f64: return "double";
    case Scalar::f80: return "long-double";
    case Scalar::mp: return "mp50";
  }
  return "?";
}

std::optional<Scalar> parse_scalar(std::string_view text);

/// Calls f(T{}) with T the C++ type of s.
template <class F>
decltype(auto) dispatch(Scalar s, F&& f) {
  switch (s) {
    case Scalar::f32: return f(float{});
    case Scalar::f64: return f(double{});
    case Scalar::f80: return f(static_cast<long double>(0));
    case Scalar::mp: break;
  }
  return f(variants::Mp{});
}

}  // namespace dpcheck::properties
