#pragma once
// The first screen of summary.md, report.md, report.html and the PDF (issue 22, item 1):
// what change is proposed, what is decided and in which arithmetic, the numbers that carry
// the decision with their kind (proven, measured with its uncertainty, derived, assumed),
// the caveats that could change it with what the run measured under their alternatives,
// and what to read next. A pure function of the run record: every number here is the one
// the tables below show.
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The first screen's blocks. `report` is the file the links point into ("report.md" from
/// the summary, "" inside the report).
std::vector<doc::Block> board_screen(const RunRecord& r, const std::string& report);

}  // namespace dpcheck::reports
