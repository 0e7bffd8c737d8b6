#include "variants/registry.hpp"

#include <algorithm>

#include "variants/all.hpp"  // instantiates and registers every production variant

namespace dpcheck::variants {

bool Registry::add(int order, Entry e) {
  ordered_.emplace_back(order, e);
  std::stable_sort(ordered_.begin(), ordered_.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.name < b.second.name;
  });
  entries_.clear();
  for (const auto& [o, entry] : ordered_) entries_.push_back(entry);
  return true;
}

const Entry* Registry::find(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::string Registry::names() const {
  std::string out;
  for (const Entry& e : entries_) {
    if (!out.empty()) out += ", ";
    out += e.name;
  }
  return out;
}

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace dpcheck::variants
