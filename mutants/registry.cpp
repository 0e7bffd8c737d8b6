#include "mutants/registry.hpp"

#include <map>

#include "mutants/all.hpp"  // instantiates and registers every mutant

namespace dpcheck::mutants {

variants::Registry& registry() {
  static variants::Registry r;
  return r;
}

variants::Registry& benign_registry() {
  static variants::Registry r;
  return r;
}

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
