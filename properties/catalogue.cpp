// The property catalogue: every property in a stable order, themes in memo order.
#include "properties/property.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties {

const std::vector<PropertyDef>& catalogue() {
  static const std::vector<PropertyDef> all = [] {
    std::vector<PropertyDef> v;
    detail::add_norm_properties(v);
    detail::add_anomaly_properties(v);
    detail::add_direction_properties(v);
    detail::add_identity_properties(v);
    detail::add_los_error_properties(v);
    detail::add_alignment_properties(v);
    detail::add_decision_properties(v);
    detail::add_degradation_properties(v);
    detail::add_geometry_properties(v);
    return v;
  }();
  return all;
}

const PropertyDef* find_property(std::string_view id) {
  for (const PropertyDef& p : catalogue())
    if (p.id == id) return &p;
  return nullptr;
}

}  // namespace dpcheck::properties
