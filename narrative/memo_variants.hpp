#pragma once
// The memo speaks of four designs: the small-angle matrix as built, and its three fixes. What
// the reader is told about them names the variant of each design in the registry, asked by
// traits (variants::Design), so a renamed or added variant is named as it is, never as a
// spelling in the prose.
#include <string>
#include <vector>

#include "variants/registry.hpp"

namespace dpcheck::narrative {

/// The variant of each of the memo's designs in a registry (the first with its traits), or ""
/// where there is none: a finding about a design without a variant is left out.
struct MemoVariants {
  std::string approx, exact, unitized, cross;
  /// The memo's three fixes, in its order.
  std::vector<std::string> fixes() const { return {exact, unitized, cross}; }
};
MemoVariants memo_variants(const variants::Registry& reg);

}  // namespace dpcheck::narrative
