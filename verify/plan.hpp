#pragma once
// The arithmetic a change request flies in (issue 20, item 1): the HAL/S precision of the
// LOS test (end points and inner or cross product: SCALAR = the short format, hfp32;
// DOUBLE = the long, hfp64), the precision TNB_CL is formed in (stored in the LOS test's
// precision, by truncation), and the reading of the short add/subtract. A variant declares
// its default plan (variants::Entry::plan); the configuration's `plan` or --plan overrides
// the candidate's, and `plans` lists the plans every production variant is judged in.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "flight/hfp.hpp"
#include "properties/scalar.hpp"

namespace dpcheck::verify {

struct Plan {
  std::string_view id;  ///< "SCALAR", "DOUBLE", ...
  properties::Scalar los;
  properties::Scalar tnb_cl;
  flight::AddPolicy add;
  std::string_view summary;  ///< one line for the reader
};

/// Every plan the harness can judge in, the production default first.
std::span<const Plan> known_plans();
/// nullptr if id names none.
const Plan* find_plan(std::string_view id);
/// "SCALAR, DOUBLE, ..." for messages.
std::string plan_names();

/// The plan a candidate is judged in: the configuration's override if set, else the
/// variant's own default. (What a run's configuration makes of the catalogue:
/// verify/run_plans.hpp.)
std::string_view candidate_plan(std::string_view variant_default, const std::string& override_id);

/// The scalar in which a property run judges plan p, if any: the LOS test's scalar; for a
/// property that forms TNB_CL and the test in one scalar (through_chain), only when the plan
/// forms TNB_CL in that scalar too (MIXED has no such scalar).
std::optional<properties::Scalar> property_scalar(const Plan& p, bool through_chain);
/// Why plan p has no property_scalar for a through-chain property.
inline constexpr std::string_view kMixedChainNote =
    "the property forms TNB_CL and the test in one scalar; the plan forms them in two";

/// How far past its tolerance a 50 % rate's ratio to the ideal test's may be read (R-LOS-CHAIN,
/// the sensitivity table): two standard errors (the ratio's error treats the two 50 % rates as
/// independent, which overstates it: they share their trials).
inline constexpr double kRatioSigmas = 2;

}  // namespace dpcheck::verify
