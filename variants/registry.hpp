#pragma once
// The variant registry. A variant registers itself with DPCHECK_REGISTER_VARIANT at the
// end of its header; variants/all.hpp holds one #include line per registered variant.
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "variants/variant.hpp"

namespace dpcheck::variants {

/// A registry: an ordered list of entries, kept sorted by (order, name) so iteration
/// order is the same on every build whatever the static-initialisation order.
class Registry {
 public:
  bool add(int order, Entry e);
  std::span<const Entry> entries() const { return entries_; }
  /// The entry called name, or nullptr.
  const Entry* find(std::string_view name) const;
  /// The first entry (in listing order) whose traits make it design d, or nullptr: the
  /// production variant of that design, whatever it is called.
  const Entry* first_of(Design d) const;
  /// The design of the entry called name; Design::generic for a name not registered.
  Design design_of(std::string_view name) const;
  /// Registered names joined with ", ": for error messages that list what is accepted.
  std::string names() const;

 private:
  std::vector<std::pair<int, Entry>> ordered_;
  std::vector<Entry> entries_;
};

/// The production variants: approx_dp, exact_dp, unitized_endpoints, cross_product, ...
Registry& registry();

}  // namespace dpcheck::variants

#define DPCHECK_REGISTER_VARIANT_IN(reg, order, Type) \
  inline const bool dpcheck_registered_##Type =       \
      (reg).add(order, ::dpcheck::variants::make_entry<Type>())

/// Registers variant struct Type in the production registry; order sets listing order.
#define DPCHECK_REGISTER_VARIANT(order, Type) \
  DPCHECK_REGISTER_VARIANT_IN(::dpcheck::variants::registry(), order, Type)
