#pragma once
// Escaping for every output format. Strings in a run record can come from a user's config
// (case name, notes, captions), so no writer may pass them through raw: a `|` would split a
// Markdown table, a `<script>` would run in the HTML report, a stray control byte would make
// the JUnit file unparseable and the CI gate would lose its evidence.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace dpcheck::reports {

/// Valid UTF-8 with every character XML 1.0 allows; invalid byte sequences and forbidden
/// control characters (all C0 except tab, LF, CR; U+FFFE, U+FFFF) become U+FFFD.
std::string sanitize_text(std::string_view s);

/// Text content for XML, SVG and HTML: sanitized, with & < > " ' escaped (quotes too, so the
/// one function is also safe inside attribute values).
std::string xml_escape(std::string_view s);

/// An XML attribute value that keeps its line breaks and tabs (attribute-value normalisation
/// would otherwise turn them into spaces).
std::string xml_attr(std::string_view s);

/// Inline Markdown text (GitHub-flavoured): every character that could start emphasis, a
/// link, raw HTML, an entity, math or a table cell boundary is backslash-escaped, and a line
/// that would otherwise start a heading, list, quote or code block is neutralised (the first
/// line only when `at_line_start`: text following other text on its line cannot open a
/// block, and keeps its leading spaces). Line breaks become hard breaks.
std::string md_escape(std::string_view s, bool at_line_start = true);

/// A Markdown table cell: escaped as md_escape, with line breaks as <br> (a newline would
/// end the table row); a cell cannot open a block, so line starts are left alone.
std::string md_cell(std::string_view s);

/// An inline code span whose fence is longer than any backtick run inside it. `in_table`
/// escapes `|`, which GFM splits cells on even inside code spans.
std::string md_code_span(std::string_view s, bool in_table);

/// A fenced code block whose fence is longer than any backtick run inside it.
std::string md_code_block(std::string_view s);

}  // namespace dpcheck::reports
