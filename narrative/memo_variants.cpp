#include "narrative/memo_variants.hpp"

namespace dpcheck::narrative {

MemoVariants memo_variants(const variants::Registry& reg) {
  auto name = [&](variants::Design d) {
    const variants::Entry* e = reg.first_of(d);
    return e != nullptr ? std::string(e->name) : std::string();
  };
  using variants::Design;
  return {name(Design::approx_dp), name(Design::exact_dp), name(Design::unitized_endpoints),
          name(Design::cross_product)};
}

}  // namespace dpcheck::narrative
