#include "mutants/registry.hpp"

#include <map>

namespace dpcheck::mutants {

namespace {

std::map<std::string, JudgedIn, std::less<>>& judged_table() {
  static std::map<std::string, JudgedIn, std::less<>> t;
  return t;
}

}  // namespace

const JudgedIn& judged_in(std::string_view name) {
  static const JudgedIn every{{properties::kAllScalars.begin(), properties::kAllScalars.end()}, ""};
  const auto& t = judged_table();
  const auto it = t.find(name);
  return it == t.end() ? every : it->second;
}

bool register_judged_in(std::string_view name, JudgedIn j) {
  judged_table()[std::string(name)] = std::move(j);
  return true;
}

}  // namespace dpcheck::mutants
