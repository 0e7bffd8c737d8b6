#include "reports/html_writer.hpp"

#include <cstdint>
#include <cstdio>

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
    out += t.widths.empty() ? "<div class=\"table-wrap\"><table>\n"
                            : "<div class=\"table-wrap\"><table class=\"fixed\">\n<colgroup>";
    for (int w : t.widths) out += "<col style=\"width:" + std::to_string(w) + "%\">";
    out += t.widths.empty() ? "<thead><tr>" : "</colgroup>\n<thead><tr>";
    for (const auto& h : t.header) out += "<th>" + text_html(h) + "</th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& r : t.rows) {
      out += "<tr>";
      for (const auto& c : r) {
        std::string cls = tone_class(c.tone);
        if (c.code) cls += cls.empty() ? "code" : " code";
        out += (cls.empty() ? "<td>" : "<td class=\"" + cls + "\">");
        out += c.code ? "<code>" + xml_escape(c.text) + "</code>" : text_html(c.text);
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
