// The two lists and what fills them: every mutant's and benign candidate's header, whose
// registration lines add it. Kept apart from registry.cpp so that the judged-in table and
// the registration macros depend on no mutant.
#include "mutants/all.hpp"
#include "mutants/registry.hpp"

namespace dpcheck::mutants {

variants::Registry& registry() {
  static variants::Registry r;
  return r;
}

variants::Registry& benign_registry() {
  static variants::Registry r;
  return r;
}

}  // namespace dpcheck::mutants
