#include "reports/html_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include "reports/html_style.hpp"
#include "reports/text_escape.hpp"

namespace dpcheck::reports {
namespace {

const char* tone_class(doc::Tone t) {
  switch (t) {
    case doc::Tone::pass:
      return "pass";
    case doc::Tone::fail:
      return "fail";
    case doc::Tone::finding:
      return "finding";
    case doc::Tone::muted:
      return "muted";
    case doc::Tone::none:
      return "";
  }
  return "";
}

// Text with its line breaks kept as <br>.
std::string text_html(const std::string& s) {
  std::string out;
  for (char c : xml_escape(s)) {
    if (c == '\r') continue;
    out += c == '\n' ? std::string("<br>") : std::string(1, c);
  }
  return out;
}

std::string rich(const doc::Rich& r) {
  std::string out;
  for (const auto& s : r) {
    const std::string cls = tone_class(s.tone);
    const std::string attr = cls.empty() ? "" : " class=\"" + cls + "\"";
    switch (s.kind) {
      case doc::Span::Kind::text:
        out += text_html(s.text);
        break;
      case doc::Span::Kind::strong:
        out += "<strong" + attr + ">" + text_html(s.text) + "</strong>";
        break;
      case doc::Span::Kind::code:
        out += "<code>" + xml_escape(s.text) + "</code>";
        break;
      case doc::Span::Kind::link:
        out += "<a href=\"" + xml_escape(s.href) + "\">" + text_html(s.text) + "</a>";
        break;
    }
  }
  return out;
}

// Whether a browser could break inside a token: at anything but a letter, a digit, '.' or
// '_' (after a hyphen, around a minus sign, a plus, a bracket or a slash); a comma or colon
// after it and a bracket before it offer none.
bool breakable(std::string_view t) {
  while (!t.empty() && (t.back() == ',' || t.back() == ';' || t.back() == ':')) t.remove_suffix(1);
  while (!t.empty() && (t.front() == '(' || t.front() == '[')) t.remove_prefix(1);
  return t.size() > 1 && std::any_of(t.begin(), t.end(), [](char ch) {
           const auto c = static_cast<unsigned char>(ch);
           return !(std::isalnum(c) || c == '.' || c == '_') &&
                  (c < 0x80 || c == 0xE2);  // UTF-8 lead byte of U+2000..U+2FFF: dashes, minus
         });
}

// A hex float or hex word of a case ("delta=0x1.0624dd2f1a9fcp-9", "X'3E83126E'") is data to
// copy into `dpcheck replay`, up to a hundred characters: it may break anywhere, as a code
// cell's case does.
bool case_data(std::string_view t) {
  return t.find("0x") != std::string_view::npos || t.find("X'") != std::string_view::npos;
}

// A path ("(properties/lambda_window.hpp)") may break after a slash and a dotted key
// ("accuracy.exact_dp.f32.max_err_ulps") after a dot, as a path does; a unit ("deg/s") and a
// number may not.
bool path(std::string_view t) {
  if (t.size() <= 8) return false;
  if (t.find('/') != std::string_view::npos) return true;
  const auto dots = std::count(t.begin(), t.end(), '.');
  return dots >= 2 && std::isalpha(static_cast<unsigned char>(t.front())) != 0;
}

std::string piece_html(const std::string& p) {
  // Neither a word nor a number: case data, or text with markup characters in it.
  if (case_data(p) || p.find_first_of("<>&`") != std::string::npos)
    return "<span class=\"free\">" + text_html(p) + "</span>";
  if (path(p)) {
    std::string out;
    for (std::size_t from = 0; from < p.size();) {
      const std::size_t slash = p.find_first_of(p.find('/') != std::string::npos ? "/" : ".", from);
      const std::size_t to = slash == std::string::npos ? p.size() : slash + 1;
      const std::string seg = p.substr(from, to - from);
      out +=
          (breakable(seg) ? "<span class=\"tok\">" + text_html(seg) + "</span>" : text_html(seg)) +
          (to < p.size() ? "<wbr>" : "");
      from = to;
    }
    return out;
  }
  return breakable(p) ? "<span class=\"tok\">" + text_html(p) + "</span>" : text_html(p);
}

// Digits of a run of 16 or more in groups of five, a thin space (U+2009) between: a
// 45-digit decimal wraps between groups, as a printed table of constants does, not at a
// column's edge.
std::vector<std::string> digit_groups(const std::string& token) {
  std::vector<std::string> pieces{""};
  std::size_t run = 0, run_len = 0;
  for (std::size_t i = 0; i < token.size(); ++i) {
    const bool digit = std::isdigit(static_cast<unsigned char>(token[i])) != 0;
    if (digit && run_len == 0) {
      run = i;
      while (run + run_len < token.size() &&
             std::isdigit(static_cast<unsigned char>(token[run + run_len])) != 0)
        ++run_len;
    }
    if (digit && run_len >= 16 && i > run && (i - run) % 5 == 0) pieces.emplace_back();
    pieces.back() += token[i];
    if (digit && i + 1 == run + run_len) run_len = 0;
  }
  return pieces;
}

// A table cell's text with every token a browser could break inside ("R-LOS-CHAIN",
// "1.677e+07") kept whole in a non-breaking span; lines break at spaces, at the cell's line
// breaks and between the digit groups of a long number.
std::string cell_html(const std::string& s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t end = s.find_first_of(" \n", i);
    const std::string token = s.substr(i, end == std::string::npos ? std::string::npos : end - i);
    const auto pieces = digit_groups(token);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const std::string& p = pieces[k];
      if (k > 0) out += "\u2009";
      out += piece_html(p);
    }
    if (end == std::string::npos) break;
    // "57.6 %": the sign stays on the number's line (a no-break space).
    const bool percent = s[end] == ' ' && end + 1 < s.size() && s[end + 1] == '%';
    out += percent ? std::string("\u00A0") : text_html(std::string(1, s[end]));
    i = end + 1;
  }
  return out;
}

// A code cell of one token (a variant's name, a 45-digit decimal) is kept whole; a case (the
// hex floats of three vectors with spaces between, each up to a hundred characters, to copy
// into `dpcheck replay`) may break anywhere, since no column could hold it.
constexpr std::size_t kShortCode = 60;
bool short_code(const std::string& s) {
  return s.size() <= kShortCode && s.find_first_of(" \n") == std::string::npos;
}

struct Render {
  std::string& out;
  void operator()(const doc::Heading& h) const { out += "<h3>" + text_html(h.text) + "</h3>\n"; }
  void operator()(const doc::Paragraph& p) const { out += "<p>" + rich(p.text) + "</p>\n"; }
  void operator()(const doc::List& l) const {
    out += "<ul>\n";
    for (const auto& i : l.items) out += "<li>" + rich(i) + "</li>\n";
    out += "</ul>\n";
  }
  void operator()(const doc::Table& t) const {
    // Seven columns or more: set smaller in a narrow window, where their words, kept whole,
    // would not fit in the body's type.
    std::string cls = t.widths.empty() ? "" : "fixed";
    if (t.header.size() >= 7) cls += cls.empty() ? "wide" : " wide";
    out += "<div class=\"table-wrap\"><table" + (cls.empty() ? "" : " class=\"" + cls + "\"") +
           ">\n" + (t.widths.empty() ? "" : "<colgroup>");
    for (int w : t.widths) out += "<col style=\"width:" + std::to_string(w) + "%\">";
    out += t.widths.empty() ? "<thead><tr>" : "</colgroup>\n<thead><tr>";
    for (const auto& h : t.header) out += "<th>" + cell_html(h) + "</th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& r : t.rows) {
      out += "<tr>";
      for (const auto& c : r) {
        std::string cls = tone_class(c.tone);
        if (c.code) cls += cls.empty() ? "code" : " code";
        out += (cls.empty() ? "<td>" : "<td class=\"" + cls + "\">");
        out += !c.code              ? cell_html(c.text)
               : short_code(c.text) ? "<code>" + cell_html(c.text) + "</code>"
                                    : "<code class=\"free\">" + xml_escape(c.text) + "</code>";
        out += "</td>";
      }
      out += "</tr>\n";
    }
    out += "</tbody>\n</table></div>\n";
  }
  void operator()(const doc::Code& c) const {
    out += "<pre><code>" + xml_escape(c.text) + "</code></pre>\n";
  }
  void operator()(const doc::FigureBlock& f) const {
    const std::string n = std::to_string(f.number);
    out += "<figure id=\"figure-" + n + "\">\n" + f.svg;
    out += "<figcaption><strong>Figure " + n + ".</strong> " + text_html(f.title) +
           (f.caption.empty() ? "" : ". " + text_html(f.caption)) + "</figcaption>\n</figure>\n";
  }
};

// A CSS string literal: every character but letters and digits as a six-digit escape, so
// nothing in it can close the string or the <style> element. (Spaces too: CSS swallows one
// whitespace after an escape, which would eat the space after "·".)
std::string css_string(const std::string& raw) {
  const std::string s = sanitize_text(raw);  // valid UTF-8 from here on
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) {
      out += s[i++];
      continue;
    }
    const int len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    std::uint32_t cp = len == 1 ? c : c & (0x7F >> len);
    for (int k = 1; k < len && i + static_cast<std::size_t>(k) < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    i += static_cast<std::size_t>(len);
    char buf[16];
    std::snprintf(buf, sizeof buf, "\\%06X", static_cast<unsigned>(cp));
    out += buf;
  }
  return out + "\"";
}

// The running header and the page numbers of the printed report (CSS page-margin boxes).
std::string print_style(const doc::Document& d) {
  if (d.print_header.empty()) return "";
  return "<style>@page { @top-left { content: " + css_string(d.print_header) +
         "; font: 8pt sans-serif; color: #57606a; } @bottom-right { content: \"page \" "
         "counter(page) \" of \" counter(pages); font: 8pt sans-serif; color: #57606a; } }"
         "</style>\n";
}

}  // namespace

std::string render_html(const doc::Document& d) {
  // The CSP forbids scripts and every fetch: should escaping ever miss, nothing runs or loads.
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "style-src 'unsafe-inline'\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
      xml_escape(d.title) + "</title>\n<style>" + kReportCss + "</style>\n" + print_style(d) +
      "</head>\n<body>\n";
  out += "<header>\n<h1>" + text_html(d.title) + "</h1>\n<p class=\"subtitle\">" +
         rich(d.subtitle) + "</p>\n";
  if (!d.lead.empty()) {
    out += "<div class=\"lead\" id=\"decision\">\n";
    for (const auto& b : d.lead) std::visit(Render{out}, b);
    out += "</div>\n";
  }
  out += "<nav><ol>\n";
  for (const auto& s : d.sections) {
    out += "<li><a href=\"#" + xml_escape(s.anchor) + "\">" + text_html(s.title) + "</a></li>\n";
  }
  out += "</ol></nav>\n</header>\n";
  for (const auto& s : d.sections) {
    out += "<section id=\"" + xml_escape(s.anchor) + "\">\n<h2>" + text_html(s.title) + "</h2>\n";
    for (const auto& b : s.blocks) std::visit(Render{out}, b);
    out += "</section>\n";
  }
  return out + "</body>\n</html>\n";
}

}  // namespace dpcheck::reports
