#include "verify/candidates.hpp"

#include "mutants/registry.hpp"

namespace dpcheck::verify {

const variants::Entry* find_candidate(const std::string& name) {
  if (const auto* e = variants::registry().find(name)) return e;
  if (const auto* e = mutants::benign_registry().find(name)) return e;
  return mutants::registry().find(name);
}

variants::Registry run_registry(const std::string& candidate) {
  variants::Registry reg;
  int order = 0;
  for (const auto& e : variants::registry().entries()) reg.add(order++, e);
  // A test candidate (benign rewrite or mutant) is evaluated beside the production
  // variants, after them, and only in the run that gates it.
  if (!variants::registry().find(candidate))
    if (const auto* e = find_candidate(candidate)) reg.add(order, *e);
  return reg;
}

}  // namespace dpcheck::verify
