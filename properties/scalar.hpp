#pragma once
// The scalar types a property runs in, as a runtime value, so one generic driver can
// iterate over (property, variant, scalar) while the checks stay templates.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

#include "variants/types.hpp"

namespace dpcheck::properties {

/// h32 and h64 are the AP-101's own arithmetic (flight/hfp.hpp): System/360 hexadecimal
/// short (HAL/S SCALAR) and long (HAL/S DOUBLE) formats.
enum class Scalar { f32, f64, f80, mp, h32, h64 };

inline constexpr std::array<Scalar, 6> kAllScalars{Scalar::f32, Scalar::f64, Scalar::f80,
                                                   Scalar::mp,  Scalar::h32, Scalar::h64};
static_assert(kAllScalars.size() == variants::ScalarTypes::size,
              "one Scalar per type of variants::ScalarTypes");

/// The C++ type of scalar S: its place in variants::ScalarTypes.
template <Scalar S>
using type_of = variants::nth_type<static_cast<std::size_t>(S), variants::ScalarTypes>;
static_assert(std::is_same_v<type_of<Scalar::f32>, float> &&
                  std::is_same_v<type_of<Scalar::f64>, double> &&
                  std::is_same_v<type_of<Scalar::f80>, long double> &&
                  std::is_same_v<type_of<Scalar::mp>, variants::Mp> &&
                  std::is_same_v<type_of<Scalar::h32>, variants::hfp32> &&
                  std::is_same_v<type_of<Scalar::h64>, variants::hfp64>,
              "Scalar's order is variants::ScalarTypes'");

/// The name used in test names, reports and the CLI's --scalar.
constexpr std::string_view name(Scalar s) {
  switch (s) {
    case Scalar::f32:
      return "float";
    case Scalar::f64:
      return "double";
    case Scalar::f80:
      return "long-double";
    case Scalar::mp:
      return "mp50";
    case Scalar::h32:
      return "hfp32";
    case Scalar::h64:
      return "hfp64";
  }
  return "?";
}

std::optional<Scalar> parse_scalar(std::string_view text);

/// Calls f(T{}) with T the C++ type of s.
template <class F>
decltype(auto) dispatch(Scalar s, F&& f) {
  switch (s) {
    case Scalar::f32:
      return f(type_of<Scalar::f32>{});
    case Scalar::f64:
      return f(type_of<Scalar::f64>{});
    case Scalar::f80:
      return f(type_of<Scalar::f80>{});
    case Scalar::h32:
      return f(type_of<Scalar::h32>{});
    case Scalar::h64:
      return f(type_of<Scalar::h64>{});
    case Scalar::mp:
      break;
  }
  return f(type_of<Scalar::mp>{});
}

}  // namespace dpcheck::properties
