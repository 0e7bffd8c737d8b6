#pragma once
// report.html: one self-contained file (inline CSS and SVG, no script, no external resource)
// that reads the same on screen and on paper.
#include <string>

#include "reports/document.hpp"

namespace dpcheck::reports {

/// Renders a document model; every string is HTML-escaped, figures are inlined.
std::string render_html(const doc::Document& d);

}  // namespace dpcheck::reports
