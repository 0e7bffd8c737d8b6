#pragma once
// The flight-geometry part of the report (issue 10): kept apart from report_document.cpp
// so it merges cleanly with changes to the other sections. Pure functions of the record.
#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// "Flight geometry": the chain's conventions, λ per tracker at outer roll 0° and 90°, the
/// worst case and mean over attitudes against the derivation, and the debris Monte Carlo's
/// 50 % rates, ratios to the ideal test and debris fractions with Wilson intervals.
doc::Section system_section(const RunRecord& r);

/// The summary's paragraph on the flight geometry (empty when the analyses did not run).
std::vector<doc::Block> system_summary(const RunRecord& r);

}  // namespace dpcheck::reports
