#pragma once
// report.md: GitHub-flavoured Markdown, figures as relative links to figures/*.svg.
#include <string>

#include "reports/document.hpp"

namespace dpcheck::reports {

/// Renders a document model; every string is escaped for Markdown.
std::string render_markdown(const doc::Document& d);

}  // namespace dpcheck::reports
