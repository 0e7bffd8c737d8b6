#pragma once
// The plans of one run: what a configuration makes of the plan catalogue (verify/plan.hpp),
// which the configuration itself validates against. Apart from the catalogue so that the
// configuration and its plans do not depend on each other.
#include <string_view>
#include <vector>

#include "verify/config.hpp"
#include "verify/plan.hpp"

namespace dpcheck::verify {

/// The candidate's plan for config (its --plan or `plan`, else the candidate's default).
const Plan& candidate_plan(const Config& config);
/// The plan a variant's requirement rows report: the candidate's plan for the candidate,
/// every other variant's own default.
const Plan& reported_plan(const Config& config, std::string_view variant,
                          std::string_view variant_default);
/// The plans a run judges in: the configuration's `plans`, then the candidate's plan if
/// it is not among them.
std::vector<const Plan*> judged_plans(const Config& config);

/// The flight-arithmetic tolerance on lambda (R-LOS-SENS in a plan, R-LOS-CHAIN's band):
/// `steps` steps of the short format's cosine at the reference TOL12. One step, 16^-6 in
/// cos rho, moves rho by 16^-6 / sin rho; as a fraction of rho: `step`.
struct FlightTolerance {
  int steps = 0;
  double step = 0;  ///< 16^-6 / (sin rho rho) at the reference TOL12
  double rel() const { return steps * step; }
};
FlightTolerance flight_tolerance(const Config& config);

}  // namespace dpcheck::verify
