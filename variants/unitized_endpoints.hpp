#pragma once
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace dpcheck::variants {

struct UnitizedEndpointsDp : blocks::Assembled<blocks::SmallAngleMatrix, blocks::UnitizedEndpoints,
                                               blocks::InnerProductTest> {
  static constexpr std::string_view name = "unitized_endpoints";
  static constexpr std::string_view summary =
      "Memo fix 2: small-angle DP matrix, U and V unitized before the dot product";
};
DPCHECK_REGISTER_VARIANT(30, UnitizedEndpointsDp);

}  // namespace dpcheck::variants
