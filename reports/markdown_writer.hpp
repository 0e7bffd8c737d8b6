#pragma once
// report.md: GitHub-flavoured Markdown, figures as relative links to figures/*.svg.
#include <string>

#include "reports/document.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// The report as Markdown. Pure: the same record gives the same bytes.
std::string to_markdown(const RunRecord& r);

/// Renders a document model; every string is escaped for Markdown.
std::string render_markdown(const doc::Document& d);

}  // namespace dpcheck::reports
