#pragma once
// What the report says, decided once for Markdown and HTML (see document.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The report as sections: Summary (summary_document.hpp), Memo reproduction, Traceability
/// matrix, Figures, Variant comparison, Flight arithmetic, Property results (the property ×
/// variant matrix), Mutant self-check, Baseline comparison, Provenance, Assumptions, and the
/// appendix of every property run. Pure: everything in it comes from the record. Throws
/// std::invalid_argument on a figure the SVG writer rejects.
doc::Document build_document(const RunRecord& r);

}  // namespace dpcheck::reports
