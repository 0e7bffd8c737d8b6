// The production registry and what fills it: every production variant's header, whose
// registration line adds it. Kept apart from registry.cpp so that the Registry class
// depends on no variant and no variant's header on anything but the class.
#include "variants/all.hpp"
#include "variants/registry.hpp"

namespace dpcheck::variants {

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace dpcheck::variants
