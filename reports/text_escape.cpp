#include "reports/text_escape.hpp"

#include <algorithm>
#include <cstdint>

#include "text/utf8.hpp"

namespace dpcheck::reports {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

bool xml_allowed(std::uint32_t c) {
  if (c < 0x20) return c == 0x09 || c == 0x0A || c == 0x0D;
  return c != 0xFFFE && c != 0xFFFF;
}

std::size_t longest_backtick_run(std::string_view s) {
  std::size_t best = 0, run = 0;
  for (char c : s) {
    run = (c == '`') ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

// Escapes a line's first character when it would start a block construct: an ATX heading
// or list marker followed by a space, a setext underline, a quote, an ordered-list number.
void escape_line_start(std::string_view line, std::string& out) {
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) return;
  line.remove_prefix(first);  // leading blanks could make an indented code block
  const auto opens_block = [&](std::size_t marker_end) {
    return marker_end >= line.size() || line[marker_end] == ' ' || line[marker_end] == '\t';
  };
  std::size_t digits = 0;
  while (digits < line.size() && line[digits] >= '0' && line[digits] <= '9') ++digits;
  if (digits > 0 && digits < line.size() && (line[digits] == '.' || line[digits] == ')') &&
      opens_block(digits + 1)) {
    out.append(line.substr(0, digits)).append("\\").append(line.substr(digits));
    return;
  }
  static constexpr std::string_view kMarkers = "+-=";
  const char c = line[0];
  const bool underline = line.find_first_not_of(std::string{c, ' '}) == std::string_view::npos;
  // '#' always: "###### x" is a heading however many hashes precede the space.
  if (c == '#' || (kMarkers.find(c) != std::string_view::npos && (opens_block(1) || underline))) {
    out += '\\';
  }
  out.append(line);
}

// `at_line_start`: whether the text's first line begins a Markdown line (a paragraph or a
// list item) rather than following other text on it. Table cells never do.
std::string md_inline(std::string_view s, std::string_view line_break, bool at_line_start) {
  static constexpr std::string_view kSpecial = "\\`*_{}[]<>|~&$";
  std::string escaped;
  for (char c : sanitize_text(s)) {
    if (c == '\r') continue;
    if (kSpecial.find(c) != std::string_view::npos) escaped += '\\';
    escaped += c;
  }
  std::string out;
  std::size_t start = 0;
  for (bool first = true;; first = false) {
    const auto end = escaped.find('\n', start);
    const auto line = std::string_view(escaped).substr(start, end - start);
    if (first && !at_line_start) {
      out.append(line);
    } else {
      escape_line_start(line, out);
    }
    if (end == std::string::npos) break;
    out += line_break;
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string sanitize_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    std::uint32_t cp = 0;
    const std::size_t n = text::utf8_decode(s, i, cp);
    if (n == 0) {
      out += kReplacement;
      ++i;
    } else {
      if (xml_allowed(cp)) {
        out.append(s.substr(i, n));
      } else {
        out += kReplacement;
      }
      i += n;
    }
  }
  return out;
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : sanitize_text(s)) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xml_attr(std::string_view s) {
  std::string out;
  for (char c : xml_escape(s)) {
    switch (c) {
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += "&#9;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string md_escape(std::string_view s, bool at_line_start) {
  return md_inline(s, "\\\n", at_line_start);
}

std::string md_cell(std::string_view s) {
  std::string out;
  for (char c : md_inline(s, "\n", false)) {
    if (c == '\n') {
      out += "<br>";  // a newline would end the table row
    } else {
      out += c;
    }
  }
  return out;
}

std::string md_code_span(std::string_view s, bool in_table) {
  std::string body;
  for (char c : sanitize_text(s)) {
    if (c == '\n' || c == '\r') c = ' ';  // a code span cannot hold a line break
    if (in_table && c == '|') body += '\\';
    body += c;
  }
  if (body.empty()) return "";
  const std::string fence(longest_backtick_run(body) + 1, '`');
  // Padding keeps a leading or trailing backtick from merging with the fence.
  const bool pad = body.front() == '`' || body.back() == '`';
  return fence + (pad ? " " : "") + body + (pad ? " " : "") + fence;
}

std::string md_code_block(std::string_view s) {
  std::string body = sanitize_text(s);
  if (!body.empty() && body.back() != '\n') body += '\n';
  const std::string fence(std::max<std::size_t>(3, longest_backtick_run(body) + 1), '`');
  return fence + "text\n" + body + fence + "\n";
}

}  // namespace dpcheck::reports
