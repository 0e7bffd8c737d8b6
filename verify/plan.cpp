#include "verify/plan.hpp"

#include <stdexcept>

#include "oracle/backends.hpp"
#include "verify/config.hpp"
#include "verify/evidence.hpp"
#include "verify/run_verify.hpp"

namespace dpcheck::verify {

namespace {

using flight::AddPolicy;
using properties::Scalar;

constexpr Plan kPlans[] = {
    {"SCALAR", Scalar::h32, Scalar::h32, AddPolicy::guard_digit,
     "LOS test and TNB_CL in SCALAR (hfp32), guard-digit add"},
    {"DOUBLE", Scalar::h64, Scalar::h64, AddPolicy::guard_digit,
     "LOS test and TNB_CL in DOUBLE (hfp64), guard-digit add"},
    {"MIXED", Scalar::h32, Scalar::h64, AddPolicy::guard_digit,
     "LOS test in SCALAR (hfp32); TNB_CL formed in DOUBLE (hfp64), stored SCALAR by "
     "truncation; guard-digit add"},
    {"SCALAR-WIDE", Scalar::h32, Scalar::h32, AddPolicy::wide,
     "as SCALAR, with the short add/subtract as the exact sum truncated once"},
    {"DOUBLE-WIDE", Scalar::h64, Scalar::h64, AddPolicy::wide,
     "as DOUBLE, with the add/subtract as the exact sum truncated once"},
};

}  // namespace

std::span<const Plan> known_plans() { return kPlans; }

const Plan* find_plan(std::string_view id) {
  for (const Plan& p : kPlans)
    if (p.id == id) return &p;
  return nullptr;
}

std::string plan_names() {
  std::string s;
  for (const Plan& p : kPlans) s += (s.empty() ? "" : ", ") + std::string(p.id);
  return s;
}

std::string_view candidate_plan(std::string_view variant_default, const std::string& override_id) {
  return override_id.empty() ? variant_default : std::string_view(override_id);
}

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

std::optional<properties::Scalar> property_scalar(const Plan& p, bool through_chain) {
  if (through_chain && p.tnb_cl != p.los) return std::nullopt;
  return p.los;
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
