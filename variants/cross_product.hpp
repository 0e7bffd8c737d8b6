#pragma once
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace dpcheck::variants {

struct CrossProduct
    : blocks::Assembled<blocks::SmallAngleMatrix, blocks::RawEndpoints, blocks::CrossProductTest> {
  static constexpr std::string_view name = "cross_product";
  static constexpr std::string_view summary =
      "Memo fix 3: small-angle DP matrix, accept when |UxV| < sin(acos TOL12) and U.V > 0";
};
DPCHECK_REGISTER_VARIANT(40, CrossProduct);

}  // namespace dpcheck::variants
