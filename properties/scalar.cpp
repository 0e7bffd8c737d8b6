#include "properties/scalar.hpp"

namespace dpcheck::properties {

std::optional<Scalar> parse_scalar(std::string_view text) {
  for (Scalar s : kAllScalars)
    if (name(s) == text) return s;
  return std::nullopt;
}

}  // namespace dpcheck::properties
