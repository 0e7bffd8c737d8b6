#pragma once
// The summary a review board reads first and a CI system posts into a merge request:
// verdicts per gate and variant, the findings, the memo's figures reproduced, the headline
// numbers, the provenance line, and links into the full report. The same section opens
// report.md and report.html; summary.md is it on its own.
#include <cstddef>
#include <string>

#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The "Summary" section. Links point at `report` + "#anchor" ("" inside the report itself,
/// "report.md" from summary.md). `scale` (0 < scale <= 1) shrinks every cap on rows and
/// text lengths; 1 is the full summary.
doc::Section build_summary_section(const RunRecord& r, const std::string& report,
                                   double scale = 1.0);

/// summary.md as a document: the first screen and the summary section, every cap scaled by
/// `scale`; below 1 it says that it was shortened (report_text.hpp renders it and picks
/// the scale).
doc::Document build_summary_document(const RunRecord& r, double scale = 1.0);

}  // namespace dpcheck::reports
