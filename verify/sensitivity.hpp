#pragma once
// Sensitivity, computed (issue 19, item 4): every headline flight number under the baseline
// (guard-digit add, run-time routines as coded, constants truncated, TNB_CL in SCALAR, the
// configured σ) and under each alternative of the assumptions it rests on, with whether its
// conclusion (its verdict against the plans' tolerance) changes.
//
// The headline numbers: λ/λ_ideal − 1 per production variant in hfp32 and hfp64 at the memo's
// point (check_flight's table), and through the chain in the plan SCALAR the 50 % rate's
// ratio to the ideal test's and the far decisions (record.system.acceptance). The
// alternatives: A-ADD wide (the flight table's wide λ; a Monte Carlo arithmetic),
// RT-SQRT/RT-UNIT/RT-CROSS idealized (hfp32 only: the flight table's idealized λ; a Monte
// Carlo arithmetic), A-CONST rounded (λ measured here; a Monte Carlo arithmetic),
// A-TNBCL-PREC = TNB_CL in DOUBLE (the plan MIXED's Monte Carlo row), A-NOISE σ halved and
// doubled (Monte Carlo runs of their own). The Monte Carlo alternatives are units of the run
// (run_units.hpp), so shards and --jobs carry them as they carry the main Monte Carlo.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/monte_carlo.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

/// One Monte Carlo run of the sensitivity table: a name for its unit keys and its config.
struct SensitivityMonteCarlo {
  std::string name;  ///< "policy", "sigma-half", "sigma-double"
  analysis::McConfig mc;
};

/// The Monte Carlo runs the table needs beyond the main one (monte_carlo_config): the policy
/// alternatives in the plan SCALAR on the main run's trials, and one run per σ alternative.
std::vector<SensitivityMonteCarlo> sensitivity_monte_carlo(const Config& config,
                                                           const variants::Registry& reg);
std::string sensitivity_unit_key(const std::string& name, std::int64_t begin, std::int64_t end);

/// The Sensitivity table (record.sensitivity) from the record's flight λ, metrics and Monte
/// Carlo rows, assembled so far (after check_flight, check_system and check_plans), and the
/// units' sensitivity counts.
reports::SensitivitySection sensitivity_section(const Config& config, const variants::Registry& reg,
                                                const UnitResults& units,
                                                const reports::RunRecord& record);

/// Verdicts of the table's cells (also for tests): λ within the tolerance; the ratio within
/// the tolerance read with kRatioSigmas standard errors; no far decision.
bool lambda_holds(const reports::SensitivityCell& c, double tolerance);
bool ratio_holds(const reports::SensitivityCell& c, double tolerance);
bool far_holds(const reports::SensitivityCell& c);

}  // namespace dpcheck::verify
