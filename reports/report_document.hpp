#pragma once
// What the report says, decided once for Markdown and HTML (see document.hpp).
#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The report as sections: Summary, Memo reproduction, Traceability matrix, Figures, Variant
/// comparison, Property results, Mutant self-check, Baseline comparison, Provenance,
/// Assumptions. Pure: everything in it comes from the record. Throws std::invalid_argument
/// on a figure the SVG writer rejects.
doc::Document build_document(const RunRecord& r);

/// GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens.
std::string heading_anchor(std::string_view title);

}  // namespace dpcheck::reports
