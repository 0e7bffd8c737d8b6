#pragma once
// The registry of mutants: deliberately broken copies of the production
// variants, each naming (impersonates) the variant whose requirements it must fail; it
// carries that variant's traits and its name as Entry::role.
// Only the self-check of `dpcheck verify` and tests/mutants iterate it: no mutant is ever
// in variants::registry(), so none can be a candidate, an eval row or a figure series.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "properties/scalar.hpp"
#include "variants/all.hpp"
#include "variants/registry.hpp"

namespace dpcheck::mutants {

/// The arithmetics a mutant is meant to be harmful in, or a benign candidate meant to be
/// correct in, and why it is not judged in the others. The self-check judges each entry
/// only there (a mutant that is the production code in float, say, cannot be caught in
/// float, and should not be); the catch and false-positive rates are counted per
/// arithmetic over the entries judged in it. A struct without `judged_in` is judged in all
/// six; one with it must say why not in the rest (`not_judged_why`).
struct JudgedIn {
  std::vector<properties::Scalar> scalars;
  std::string why_not;  ///< empty when judged in every arithmetic
};

/// The arithmetic lists the catalogue uses most (a struct's `judged_in`).
namespace arithmetics {
using S = properties::Scalar;
inline constexpr std::array all_but_hfp32{S::f32, S::f64, S::f80, S::mp, S::h64};
inline constexpr std::array all_but_hfp64{S::f32, S::f64, S::f80, S::mp, S::h32};
inline constexpr std::array all_but_float_and_hfp32{S::f64, S::f80, S::mp, S::h64};
inline constexpr std::array flight{S::h32, S::h64};
}  // namespace arithmetics

/// Why a stretch of delta^2 = 4e-6 is not judged in hfp32 (several mutants leave one).
inline constexpr std::string_view kStretchBelowHfp32 =
    "hfp32: the delta^2 = 4e-6 stretch it leaves lies within hfp32's derived allowances "
    "(u = 1.0e-6 a step, ~9u in U.V), so no property of the catalogue resolves it there: a "
    "gap of the properties in SCALAR, which lambda's tolerance (R-LOS-SENS) must close";

/// What the entry called name was registered with; every arithmetic for any other name
/// (the production variants, say).
const JudgedIn& judged_in(std::string_view name);

/// Records name's arithmetics (called by the registration macros).
bool register_judged_in(std::string_view name, JudgedIn j);

template <class Type>
JudgedIn judged_in_of() {
  if constexpr (requires { Type::judged_in; }) {
    static_assert(
        requires { Type::not_judged_why; },
        "a candidate judged in some arithmetics only must say why not in the rest");
    return {{Type::judged_in.begin(), Type::judged_in.end()}, std::string(Type::not_judged_why)};
  } else {
    return {{properties::kAllScalars.begin(), properties::kAllScalars.end()}, ""};
  }
}

/// Every mutant, in (order, name) order; separate from variants::registry().
variants::Registry& registry();

/// The second list, "must not be caught": benign candidates, each a correct re-implementation
/// of a production variant (exact on its requirements' operating domain, or inside their
/// derived rounding budgets). A harness that catches one would block a correct change
/// request; the self-check reports the false-positive rate beside the catch rate. Like the
/// mutants they are never in variants::registry(): `dpcheck verify --candidate NAME` selects
/// one, and only that run evaluates it.
variants::Registry& benign_registry();

}  // namespace dpcheck::mutants

/// Registers mutant struct Type (which must name the production variant it impersonates).
#define DPCHECK_REGISTER_MUTANT(order, Type)                                                \
  static_assert(                                                                            \
      requires { typename Type::impersonates; }, #Type " must name the variant it breaks"); \
  DPCHECK_REGISTER_VARIANT_IN(::dpcheck::mutants::registry(), order, Type);                 \
  inline const bool dpcheck_judged_in_##Type =                                              \
      ::dpcheck::mutants::register_judged_in(Type::name, ::dpcheck::mutants::judged_in_of<Type>())

/// Registers benign candidate struct Type (which must name the variant it re-implements).
#define DPCHECK_REGISTER_BENIGN(order, Type)                                                       \
  static_assert(                                                                                   \
      requires { typename Type::impersonates; }, #Type " must name the variant it re-implements"); \
  DPCHECK_REGISTER_VARIANT_IN(::dpcheck::mutants::benign_registry(), order, Type);                 \
  inline const bool dpcheck_judged_in_##Type =                                                     \
      ::dpcheck::mutants::register_judged_in(Type::name, ::dpcheck::mutants::judged_in_of<Type>())
