#pragma once
// What a unit's result always satisfies, whatever the variants measured: the invariants
// `dpcheck merge` checks on every unit of a shard record before it trusts one. Each
// function returns "field: what is wrong" for a result that no run could have computed,
// and an empty string when the result could be the unit's.
#include <cstdint>
#include <string>

#include "analysis/monte_carlo.hpp"
#include "properties/domain.hpp"
#include "properties/driver.hpp"
#include "properties/property.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"

namespace dpcheck::verify {

/// A property run of def for e in s: the header run_property fixes (ids, seed, cases
/// requested, domain), cases run within the cases requested (all of them when it passed),
/// outside-domain and region counts within the cases run, and a verdict consistent with
/// the status.
std::string property_unit_fault(const std::string& result, const properties::PropertyDef& def,
                                const variants::Entry& e, properties::Scalar s,
                                const properties::RunSettings& settings,
                                const properties::Domain& domain);

/// A mutant self-check row for candidate: its names, one cell per catalogue property in
/// order, catches only in scalars the property runs in, and cases to catch within cases.
std::string mutant_unit_fault(const std::string& result, const variants::Entry& candidate,
                              int cases);

/// The Monte Carlo counts of trials [begin, end) of mc: their shape, exactly the trials
/// each bin receives (trial i in bin i mod bins), and every count within its bin's trials.
std::string monte_carlo_unit_fault(const std::string& result, const analysis::McConfig& mc,
                                   std::int64_t begin, std::int64_t end);

/// An analysis unit's record part (figures: true for kFiguresUnit, else kComparisonUnit):
/// JSON that decodes; Figures 1-3 with finite points and exactly the metrics the figures
/// give, or one comparison row per variant of reg and scalar in order, each with samples and
/// interrupted pairs summing to config.cases and its five metrics.
std::string analysis_unit_fault(const std::string& result, bool figures, const Config& config,
                                const variants::Registry& reg);

}  // namespace dpcheck::verify
