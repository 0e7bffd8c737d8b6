#include "verify/plan.hpp"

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

std::optional<properties::Scalar> property_scalar(const Plan& p, bool through_chain) {
  if (through_chain && p.tnb_cl != p.los) return std::nullopt;
  return p.los;
}

}  // namespace dpcheck::verify
