#pragma once
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace dpcheck::variants {

struct ExactDp
    : blocks::Assembled<blocks::ExactMatrix, blocks::RawEndpoints, blocks::InnerProductTest> {
  static constexpr std::string_view name = "exact_dp";
  static constexpr std::string_view summary =
      "Memo recommendation: exact DP rotation [[cos d,-sin d,0],[sin d,cos d,0],[0,0,1]], accept "
      "when U.V > TOL12";
};
DPCHECK_REGISTER_VARIANT(20, ExactDp);

}  // namespace dpcheck::variants
