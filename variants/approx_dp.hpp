#pragma once
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace dpcheck::variants {

struct ApproxDp
    : blocks::Assembled<blocks::SmallAngleMatrix, blocks::RawEndpoints, blocks::InnerProductTest> {
  static constexpr std::string_view name = "approx_dp";
  static constexpr std::string_view summary =
      "Flight software as built (STS-1): small-angle DP matrix [[1,-d,0],[d,1,0],[0,0,1]], accept "
      "when U.V > TOL12";
};
DPCHECK_REGISTER_VARIANT(10, ApproxDp);

}  // namespace dpcheck::variants
