#pragma once
// The evidence a verify run gathers, step by step. Each step returns what it found (Step:
// its checks for the traceability matrix, its section of the run record, its metrics and
// figures) and writes nothing; run_verify assembles the record from the steps in one place.
#include <set>
#include <string>
#include <vector>

#include "mutants/judge.hpp"
#include "oracle/oracle.hpp"
#include "properties/driver.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/memo_inputs.hpp"  // memo_at, kOracleDigits
#include "verify/progress.hpp"
#include "verify/requirements.hpp"
#include "verify/step.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

/// The memo's own point, where the self-checks compare with FACTS.md whatever the
/// configuration says: δ = 0.002 rad, λ_ideal = 0.041 deg/s, 3.2 s.
/// What the detail of a check says when a measurement of the variant is not finite; the
/// candidate gate's line then names it beside the requirement.
inline constexpr const char* kNotMeasurable = "not measurable";

inline constexpr const char* kMemoDelta = "0.002";
inline constexpr const char* kMemoLambdaIdeal = "0.041";
inline constexpr const char* kMemoInterval = "3.2";

/// Step 1: eqs. (1)-(5) at the memo's point; metric self-checks from the catalogue;
/// oracle certification and cross-checks; its section is the memo's values.
Step<MemoValues> check_memo(const std::vector<Requirement>& reqs);

/// Step 2: λ measured from each variant's decisions in every scalar type, at the memo's
/// point for approx_dp (ANOMALY-LAMBDA, check_anomaly_lambda) and at the configured δ and
/// reference TOL12 for every variant of reg (LAMBDA-MEASURED, check_lambda), with
/// LAMBDA-MEASURABLE before it for a variant whose λ versus outer roll is not finite.
std::vector<CheckResult> check_anomaly_lambda();
Step<NoSection> check_lambda(const Config& config, const variants::Registry& reg);

/// Step 2b: λ in the AP-101's arithmetic (hfp32, hfp64) under both add/subtract policies at
/// the memo's point (FLIGHT-LAMBDA), and the policies' defining example (FLIGHT-POLICY).
/// Its section is record.flight; its metrics lambda.<variant>.<hfp>.<policy>.
Step<reports::FlightArithmetic> check_flight();

/// Steps 3 and 4 read each unit's result from units when given (computed by run_units in
/// worker processes or merged from shards), else compute it here.
///
/// Step 3: every property for every variant of reg and applicable scalar, each judged on
/// the domain of the requirement naming it (domain_of_check). With only, just those
/// property ids, and no harness checks. With plans (the run's configuration), a property
/// that a candidate-gated requirement names also gates in the scalar of the plan each
/// variant reports (verify/run_plans.hpp reported_plan, verify/plan.hpp property_scalar) wherever
/// it resolves its effect there; a run not resolvable there is reported and gates nothing.
/// Its section is every run's row (record.properties).
Step<std::vector<reports::PropertyRun>> check_properties(
    const properties::RunSettings& settings, const std::vector<Requirement>& reqs,
    const variants::Registry& reg, Progress& progress, const std::set<std::string>* only = nullptr,
    const UnitResults* units = nullptr, const Config* plans = nullptr);

/// Cases per property for the mutant self-check (at most the run's own count): the
/// catalogue's own constant (mutants/judge.hpp).
using mutants::kMutantCases;

/// Step 4: the mutant catalogue, each mutant judged by every property that applies on its
/// requirement's domain (must be caught), and the benign candidates (must not be).
Step<MutantSection> check_mutants(const properties::RunSettings& settings,
                                  const std::vector<Requirement>& reqs, Progress& progress,
                                  const UnitResults* units = nullptr);

/// Step 5: the figures (harness checks) and the variant comparison of every variant of reg
/// (verify/analyses.cpp), read from the run's units kFiguresUnit and kComparisonUnit (computed
/// in the workers or the shards) or, without units, computed here; check_accuracy is the
/// comparison alone, computed here (the candidate gate).
/// The section of either is the comparison's rows (record.accuracy); run_analyses' figures are
/// Figures 1-3.
Step<std::vector<reports::AccuracyStats>> run_analyses(const Config& config,
                                                       const variants::Registry& reg,
                                                       const UnitResults* units);
Step<std::vector<reports::AccuracyStats>> check_accuracy(const Config& config,
                                                         const variants::Registry& reg,
                                                         Progress& progress);
/// The two analysis units' results: Figures 1-3 with the metrics they give (figure1.*,
/// figure2.*, figure3.*, simulation.*, eq3_construction.*), and the variant comparison's rows
/// with their accuracy.* metrics.
reports::RecordPart figures_part(const Config& config);
reports::RecordPart comparison_part(const Config& config, const variants::Registry& reg);

}  // namespace dpcheck::verify
