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

/// GitHub caps a comment at 65,536 characters; a summary never exceeds this many bytes
/// (bytes >= characters), whatever the record holds.
inline constexpr std::size_t kSummaryMaxBytes = 60000;

/// The "Summary" section. Links point at `report` + "#anchor" ("" inside the report itself,
/// "report.md" from summary.md). `scale` (0 < scale <= 1) shrinks every cap on rows and
/// text lengths; 1 is the full summary.
doc::Section build_summary_section(const RunRecord& r, const std::string& report,
                                   double scale = 1.0);

/// summary.md: GitHub-flavoured Markdown, at most kSummaryMaxBytes. When the full summary
/// would be longer (a record with very many variants, failures or long config strings),
/// the caps are halved until it fits, and the summary says that it was shortened.
std::string to_summary_markdown(const RunRecord& r);

}  // namespace dpcheck::reports
