#pragma once
// A property: one memo claim turned into a check over generated pass cases, with the
// metadata a reviewer needs to judge it (source, domain, tolerance and its derivation).
#include <rapidcheck.h>

#include <concepts>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "properties/domain.hpp"
#include "properties/pass_case.hpp"
#include "properties/scalar.hpp"
#include "variants/variant.hpp"

namespace dpcheck::properties {

/// What the outcome of a property should be for a given variant.
enum class Expectation {
  holds,             ///< the claim must hold on every case
  anomaly_expected,  ///< the memo predicts this variant breaks it: a counterexample is evidence
  finding,           ///< the memo claims it holds, dpcheck found it does not (kept strict)
};

constexpr std::string_view name(Expectation e) {
  switch (e) {
    case Expectation::holds:
      return "holds";
    case Expectation::anomaly_expected:
      return "anomaly-expected";
    case Expectation::finding:
      return "finding";
  }
  return "?";
}

/// One case's result. A discard is a case the property cannot judge (say, the oracle
/// could not certify the digits the tolerance needs); it is counted, never passed.
struct Verdict {
  enum class Kind { holds, fails, discard } kind = Kind::holds;
  std::string message;  ///< for fails/discard: expected, measured, tolerance
  /// Judged outside the run's operating domain (Domain): information, never a failure.
  bool outside = false;

  static Verdict ok() { return {}; }
  static Verdict fail(std::string m) { return {Kind::fails, std::move(m)}; }
  static Verdict discard(std::string m) { return {Kind::discard, std::move(m)}; }
};

/// A property's case generator. Either it draws from the domain it is run on (a callable
/// taking const Domain&) or it draws the same cases whatever the domain (no argument);
/// either way the driver sorts what it gets into inside and outside the domain.
struct CaseGenerator {
  std::function<rc::Gen<PassCase>(const Domain&)> fn;
  CaseGenerator() = default;
  template <class F>
  requires std::invocable<const F&, const Domain&> CaseGenerator(F f) : fn(std::move(f)) {}
  template <class F>
  requires(std::invocable<const F&> && !std::invocable<const F&, const Domain&>) CaseGenerator(F f)
      : fn([f = std::move(f)](const Domain&) { return f(); }) {}
  rc::Gen<PassCase> operator()(const Domain& d) const { return fn(d); }
};

/// A property's check of one case. A check that substitutes limits of its own (say, a tie
/// at the variant's computed value) takes the domain to judge only the limits inside it.
struct CaseCheck {
  using Fn = std::function<Verdict(const variants::Entry&, Scalar, const PassCase&, const Domain&)>;
  Fn fn;
  CaseCheck() = default;
  template <class F>
  requires std::invocable<const F&, const variants::Entry&, Scalar, const PassCase&, const Domain&>
  CaseCheck(F f) : fn(std::move(f)) {}
  template <class F>
  requires(
      std::invocable<const F&, const variants::Entry&, Scalar, const PassCase&> &&
      !std::invocable<const F&, const variants::Entry&, Scalar, const PassCase&, const Domain&>)
      CaseCheck(F f)
      : fn([f = std::move(f)](const variants::Entry& e, Scalar s, const PassCase& c,
                              const Domain&) { return f(e, s, c); }) {}
  Verdict operator()(const variants::Entry& e, Scalar s, const PassCase& c,
                     const Domain& d = Domain::unrestricted()) const {
    return fn(e, s, c, d);
  }
};

struct PropertyDef {
  std::string id;         ///< stable, e.g. "P-NORM-APPROX"
  std::string title;      ///< one line
  std::string claim;      ///< the memo claim checked
  std::string source;     ///< memo section, equation or figure
  std::string domain;     ///< the input domain generated
  std::string tolerance;  ///< the bound and its derivation
  std::vector<Scalar> scalars;
  /// Whether the property applies to a variant at all.
  std::function<bool(const variants::Entry&)> applies;
  /// Expected outcome per variant (most are Expectation::holds).
  std::function<Expectation(const variants::Entry&)> expectation;
  /// The generator of cases (shrinking toward simple geometry).
  CaseGenerator gen;
  /// The check of one case, already rounded into the scalar type.
  CaseCheck check;
  /// Scalars whose derived allowance is at least the effect the property is built to
  /// detect (the anomaly or finding it exposes), so no counterexample of that effect can
  /// exist there. A run in one of them that fails nothing is reported not resolvable (never
  /// passed), for every variant: a pass there cannot tell the fix from the defect. A
  /// variant whose expectation is anomaly_expected or finding is held to `holds` there (a
  /// failure beyond the allowance is still a real failure). `unresolved_why` states the
  /// allowance and the effect in these scalars; a property that gives it has compared the
  /// two in every scalar it runs in (driver.hpp, unresolved_reason).
  std::vector<Scalar> unresolved_in{};
  std::string unresolved_why{};
  /// The property forms TNB_CL and judges the LOS test through it, both in the run's scalar
  /// (verify/plan.hpp: it judges a plan only where the plan forms both in one scalar).
  bool through_chain = false;
};

/// The expectation of def for variant e in scalar s (see PropertyDef::unresolved_in).
Expectation expectation_in(const PropertyDef& def, const variants::Entry& e, Scalar s);

/// Every property, in a stable order (the catalogue).
const std::vector<PropertyDef>& catalogue();
/// The property called id, or nullptr.
const PropertyDef* find_property(std::string_view id);

}  // namespace dpcheck::properties
