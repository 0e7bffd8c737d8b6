#pragma once
// The report's section titles and their anchors: the bottom of reports/, which the
// documents that link into the report (the summary, the first screen) and the report itself
// share, so none of them has to ask another for them.
#include <string>
#include <string_view>
#include <vector>

namespace dpcheck::reports {

inline const std::string kAppendixTitle = "Appendix: property runs";

/// The titles of build_document's sections, in order (the summary links to them).
const std::vector<std::string>& report_section_titles();

/// GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens.
std::string heading_anchor(std::string_view title);

}  // namespace dpcheck::reports
