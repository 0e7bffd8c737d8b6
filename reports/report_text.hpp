#pragma once
// A run record to the text files of the report directory: the documents
// (report_document.hpp, summary_document.hpp) rendered by the writers (markdown_writer.hpp,
// html_writer.hpp). The only place where building and rendering meet, so neither side calls
// the other.
#include <cstddef>
#include <string>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// GitHub caps a comment at 65,536 characters; a summary never exceeds this many bytes
/// (bytes >= characters), whatever the record holds.
inline constexpr std::size_t kSummaryMaxBytes = 60000;

/// report.md. Pure: the same record gives the same bytes.
std::string to_markdown(const RunRecord& r);
/// report.html. Pure: the same record gives the same bytes.
std::string to_html(const RunRecord& r);
/// summary.md: GitHub-flavoured Markdown, at most kSummaryMaxBytes. When the full summary
/// would be longer (a record with very many variants, failures or long config strings),
/// the caps are halved until it fits, and the summary says that it was shortened.
std::string to_summary_markdown(const RunRecord& r);

}  // namespace dpcheck::reports
