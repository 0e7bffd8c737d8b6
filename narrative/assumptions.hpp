#pragma once
// The assumption register (issue 19, item 3): every modelling assumption a number in the
// report rests on, in one place, with an id, what is assumed, its source, and the
// alternatives. Findings, flight λ values and Monte Carlo rows name the ids they depend on;
// the report's "Assumption register" section and results.json carry the register whole.
#include <string>
#include <string_view>
#include <vector>

#include "reports/run_record.hpp"

namespace dpcheck::narrative {

/// Ids, so that code naming an assumption cannot misspell one (each is in the register).
namespace assumption {
inline constexpr std::string_view add = "A-ADD";
// The run-time routines' own (flight::runtime_assumptions, written beside the emulation).
inline constexpr std::string_view sqrt = "RT-SQRT";
inline constexpr std::string_view unit = "RT-UNIT";
inline constexpr std::string_view cross = "RT-CROSS";
inline constexpr std::string_view abval = "RT-ABVAL";
inline constexpr std::string_view dsqrt = "RT-DSQRT";
inline constexpr std::string_view dsqrt_mr = "RT-MR";
inline constexpr std::string_view dsqrt_mer = "RT-MER";
inline constexpr std::string_view unit_long = "RT-UNIT-LONG";
inline constexpr std::string_view abval_long = "RT-ABVAL-LONG";
inline constexpr std::string_view cross_long = "RT-CROSS-LONG";
inline constexpr std::string_view constants = "A-CONST";
inline constexpr std::string_view routines = "A-ROUTINES";
inline constexpr std::string_view long_ops = "A-LONG-OPS";
inline constexpr std::string_view los_precision = "A-LOS-PREC";
inline constexpr std::string_view chain_precision = "A-TNBCL-PREC";
inline constexpr std::string_view chain = "A-CHAIN";
inline constexpr std::string_view trackers = "A-TRACKERS";
inline constexpr std::string_view noise = "A-NOISE";
inline constexpr std::string_view debris = "A-DEBRIS";
inline constexpr std::string_view tol12_cases = "A-TOL12";
inline constexpr std::string_view figure2_simulation = "A-FIG2-SIM";
inline constexpr std::string_view plan = "A-PLAN";
}  // namespace assumption

/// The register for a run: the fixed entries, with the configured values (σ, the debris
/// rates, the TOL12 cases) written into their text by the caller's record.
std::vector<reports::Assumption> assumption_register(const reports::RunRecord& record);

/// The Sensitivity table's columns (issue 19, item 4), each an alternative to one assumption
/// of the register, in this order: the wide add, the run-time routines idealized, constants
/// rounded, TNB_CL in DOUBLE, σ halved, σ doubled (verify/sensitivity.cpp fills them in this
/// order); sigma is the configured noise σ in arcsec.
std::vector<reports::SensitivityAlternative> sensitivity_alternatives(double sigma);
/// The conditions every alternative departs from, in words.
std::string sensitivity_baseline(double sigma);

/// The ids as strings, for the `rests_on` lists.
std::vector<std::string> ids(std::initializer_list<std::string_view> list);

}  // namespace dpcheck::narrative
