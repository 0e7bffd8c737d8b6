#pragma once
// Step 6 of a verify run: the flight-geometry analyses (issue 10, analysis/).
#include <vector>

#include "analysis/lambda_attitude.hpp"
#include "analysis/monte_carlo.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/progress.hpp"
#include "verify/requirements.hpp"
#include "verify/step.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

/// The Monte Carlo configuration a verify run uses: run_trials(this, begin, end) over any
/// partition of [0, trials) sums to the run's counts (the shard and thread boundary).
analysis::McConfig monte_carlo_config(const Config& config, const variants::Registry& reg);

/// Summarises Monte Carlo counts (run_trials over [0, trials), or the sum of shards' counts)
/// into the step's section (acceptance curves, counts), figure-5 and the system.debris.* metrics,
/// and returns SYSTEM-MONTE-CARLO. A merge of shard records calls this with the summed
/// counts (system_counts_of reads them back from a record).
CheckResult record_monte_carlo(const Config& config, const variants::Registry& reg,
                               const analysis::McCounts& counts,
                               Step<reports::SystemAnalysis>& step);
analysis::McCounts system_counts_of(const reports::RunRecord& record);

/// The λ-versus-outer-roll settings of a verify run: δ, the reference case's TOL12, the
/// interval and the outer-roll grid of config.
analysis::AttitudeConfig attitude_config(const Config& config);

/// LAMBDA-MEASURABLE (requirement R-LOS-SENS): one failing check for each variant whose λ
/// versus outer roll is NaN at some grid point, naming the first point and the counts; none
/// for a variant measurable everywhere, so its requirement rows are unchanged.
std::vector<CheckResult> measurability_checks(const std::vector<analysis::LambdaAttitude>& curves);

/// measurability_checks for reg's variants, measured afresh (check_lambda calls it, so the
/// evidence stands in R-LOS-SENS's row before LAMBDA-MEASURED's, in the full run and in
/// gate_candidate alike).
std::vector<CheckResult> check_measurable(const Config& config, const variants::Registry& reg);

/// λ versus outer roll (SYSTEM-LAMBDA) and the debris Monte Carlo (SYSTEM-MONTE-CARLO);
/// its section is record.system, its figures figure-4 and figure-5, its metrics system.*.
/// The Monte Carlo's counts come from units when given (the run's blocks, computed in
/// worker processes or merged from shards), else are computed here in one piece.
/// Every variant of reg judged in every plan of judged_plans(config) (issue 20): PLAN-LAMBDA
/// (R-LOS-SENS) and PLAN-CHAIN (R-LOS-CHAIN) per variant, reporting the candidate's plan for
/// the candidate and each other variant's default; its section holds every verdict
/// (record.plans). Reads the property runs of check_properties and the Monte Carlo rows of
/// check_system.
Step<reports::PlanSection> check_plans(const Config& config, const variants::Registry& reg,
                                       const std::vector<reports::PropertyRun>& properties,
                                       const reports::SystemAnalysis& system);

Step<reports::SystemAnalysis> check_system(const Config& config, const variants::Registry& reg,
                                           Progress& progress, const UnitResults* units = nullptr);

}  // namespace dpcheck::verify
