#include "verify/run_plans.hpp"

#include <algorithm>
#include <string>

#include "oracle/backends.hpp"
#include "verify/candidates.hpp"
#include "verify/memo_inputs.hpp"

namespace dpcheck::verify {

const Plan& candidate_plan(const Config& config) {
  const variants::Entry* e = find_candidate(config.candidate);
  const std::string_view id = candidate_plan(e ? e->plan : std::string_view("SCALAR"), config.plan);
  const Plan* p = find_plan(id);
  if (p == nullptr)
    throw VerifyUsageError("plan '" + std::string(id) + "' of candidate '" + config.candidate +
                           "' is not a plan; accepted: " + plan_names());
  return *p;
}

const Plan& reported_plan(const Config& config, std::string_view variant,
                          std::string_view variant_default) {
  if (variant == config.candidate) return candidate_plan(config);
  const Plan* p = find_plan(variant_default);
  if (p == nullptr)
    throw VerifyUsageError("plan '" + std::string(variant_default) + "' of variant '" +
                           std::string(variant) + "' is not a plan; accepted: " + plan_names());
  return *p;
}

std::vector<const Plan*> judged_plans(const Config& config) {
  std::vector<const Plan*> out;
  for (const auto& id : config.plans)
    if (const Plan* p = find_plan(id)) out.push_back(p);
  const Plan* c = &candidate_plan(config);
  if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  return out;
}

FlightTolerance flight_tolerance(const Config& config) {
  const oracle::MemoAnswer a =
      memo_at(config.delta_rad, config.tol_cases.front(), config.interval_s);
  using Mp = oracle::MpfrRung<0>;
  const Mp rho = acos(oracle::Exact::parse_decimal(a.tol12.decimal)->to<Mp>());
  return {config.lambda_tolerance_steps,
          (ldexp(Mp(1), -24) / (sin(rho) * rho)).convert_to<double>()};
}

}  // namespace dpcheck::verify
