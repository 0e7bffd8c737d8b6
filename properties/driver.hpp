#pragma once
// The one generic driver: runs a property for a variant and scalar under rapidcheck and
// captures everything as data (CORE-MATH style: one driver, each property a binding).
#include <cstdint>
#include <string>

#include "properties/outcome.hpp"

namespace dpcheck::properties {

/// The seed used when none is given: the memo's date, October 1979.
inline constexpr std::uint64_t kDefaultSeed = 19791001;
inline constexpr int kDefaultCases = 1000;

struct RunSettings {
  std::uint64_t seed = kDefaultSeed;
  int cases = kDefaultCases;
};

/// Settings from the environment: DPCHECK_SEED / DPCHECK_CASES, or RC_PARAMS's seed= and
/// max_success= (rapidcheck's own variable), else the defaults. Bad values throw.
RunSettings settings_from_environment();

/// The seed for one (property, variant, scalar), derived from the run seed by a stable
/// hash so each combination is reproducible on its own and independent of the others.
std::uint64_t derived_seed(std::uint64_t run_seed, const std::string& property_id,
                           const std::string& variant, Scalar scalar);

/// The fields of run_property's outcome fixed before any case runs: property, variant,
/// scalar, expectation (and its note), derived seed, cases requested, domain and gating.
Outcome outcome_header(const PropertyDef& def, const variants::Entry& e, Scalar s,
                       const RunSettings& settings, const Domain& domain);

/// Why def cannot resolve what it tests in scalar s, for a run that judged `judged` cases
/// and discarded `discards` while failing none; "" when it can. Two rules:
/// (a) s is in def.unresolved_in: the allowance in s is at least the effect the property
///     is built to detect (def.unresolved_why states both);
/// (b) def states no effect (unresolved_why empty) and the run discarded more cases than it
///     judged. Discards are cases the check could not judge (inside its margin, truth not
///     certified); when they are most of what the generator drew, which is weighted to where
///     the effect lives (pairs straddling the limit, ...), the judged cases are the minority
///     the generator did not aim at, and a pass shows little. Where a property states its
///     effect, (a) decides and the discards are reported only: P-DECIDE-ORACLE discards 57 %
///     of its float cases (its pairs straddle the limit down to offsets of 1e-12, meant for
///     the wider types) yet resolves its effect there (approx_dp fails it in float).
std::string unresolved_reason(const PropertyDef& def, Scalar s, int judged, int discards);

/// Runs def for e in scalar s with settings.cases cases, judged on domain: a case the
/// domain does not contain, or a verdict the check marks outside it, is checked and counted
/// (Outcome::outside, outside_failed) but never fails the run, so the shrunk counterexample
/// of a failed run always lies inside the domain. A run that would pass is not_resolvable
/// when unresolved_reason says so.
Outcome run_property(const PropertyDef& def, const variants::Entry& e, Scalar s,
                     const RunSettings& settings, const Domain& domain = Domain::unrestricted());

/// Re-checks one case (a corpus line or a printed counterexample) without rapidcheck. A
/// verdict judged outside domain comes back with Verdict::outside set.
Verdict check_case(const PropertyDef& def, const variants::Entry& e, Scalar s, const PassCase& c,
                   const Domain& domain = Domain::unrestricted());

}  // namespace dpcheck::properties
