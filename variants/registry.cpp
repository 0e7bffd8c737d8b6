#include "variants/registry.hpp"

#include <algorithm>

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

const Entry* Registry::first_of(Design d) const {
  for (const Entry& e : entries_)
    if (e.design() == d) return &e;
  return nullptr;
}

Design Registry::design_of(std::string_view name) const {
  const Entry* e = find(name);
  return e == nullptr ? Design::generic : e->design();
}

std::string Registry::names() const {
  std::string out;
  for (const Entry& e : entries_) {
    if (!out.empty()) out += ", ";
    out += e.name;
  }
  return out;
}

}  // namespace dpcheck::variants
