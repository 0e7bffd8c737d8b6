#pragma once
// The test-only registry of mutants: deliberately broken copies of the production
// variants, each naming (Entry::role) the variant whose requirements it must fail.
// Nothing outside tests/ links this, so no mutant can reach the CLI or a report.
#include "variants/registry.hpp"

namespace dpcheck::mutants {

/// Every mutant, in (order, name) order; separate from variants::registry().
variants::Registry& registry();

}  // namespace dpcheck::mutants

/// Registers mutant struct Type (which must set role) in the mutant registry.
#define DPCHECK_REGISTER_MUTANT(order, Type)                               \
  static_assert(                                                           \
      requires { Type::role; }, #Type " must name the variant it breaks"); \
  DPCHECK_REGISTER_VARIANT_IN(::dpcheck::mutants::registry(), order, Type)
