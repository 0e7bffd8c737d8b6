#include "reports/markdown_writer.hpp"

#include "reports/text_escape.hpp"

namespace dpcheck::reports {
namespace {

std::string md_rich(const doc::Rich& r) {
  std::string out;
  for (const auto& s : r) {
    const bool at_line_start = out.empty();  // later spans continue the line
    switch (s.kind) {
      case doc::Span::Kind::text:
        out += md_escape(s.text, at_line_start);
        break;
      case doc::Span::Kind::strong:
        out += s.text.empty() ? "" : "**" + md_escape(s.text, false) + "**";
        break;
      case doc::Span::Kind::code:
        out += md_code_span(s.text, false);
        break;
      case doc::Span::Kind::link:
        // The target is built by the document from anchors and fixed file names.
        out += "[" + md_escape(s.text, false) + "](" + s.href + ")";
        break;
    }
  }
  return out;
}

std::string table_cell(const doc::Cell& c) {
  if (c.code) return md_code_span(c.text, true);
  // Markdown has no colour: a failing verdict is bold instead.
  const bool loud = c.tone == doc::Tone::fail && !c.text.empty();
  return loud ? "**" + md_cell(c.text) + "**" : md_cell(c.text);
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + c + " |";
  return out + "\n";
}

struct MdRender {
  std::string& out;
  void operator()(const doc::Heading& h) const {
    out += "### " + md_escape(h.text, false) + "\n\n";
  }
  void operator()(const doc::Paragraph& p) const { out += md_rich(p.text) + "\n\n"; }
  void operator()(const doc::List& l) const {
    for (const auto& i : l.items) out += "- " + md_rich(i) + "\n";
    out += "\n";
  }
  void operator()(const doc::Table& t) const {
    std::vector<std::string> head, rule;
    for (const auto& h : t.header) head.push_back(md_cell(h)), rule.push_back("---");
    out += row(head) + row(rule);
    for (const auto& r : t.rows) {
      std::vector<std::string> cells;
      for (const auto& c : r) cells.push_back(table_cell(c));
      out += row(cells);
    }
    out += "\n";
  }
  void operator()(const doc::Code& c) const { out += md_code_block(c.text) + "\n"; }
  void operator()(const doc::FigureBlock& f) const {
    // The path is built from a validated id ([a-z0-9-]), so it needs no escaping.
    out += "![Figure " + std::to_string(f.number) + ": " + md_escape(f.title, false) + "](" +
           f.file + ")\n\n";
    out += "**Figure " + std::to_string(f.number) + ".** " + md_escape(f.title, false) +
           (f.caption.empty() ? "" : ". " + md_escape(f.caption, false)) + "\n\n";
  }
};

}  // namespace

std::string render_markdown(const doc::Document& d) {
  std::string out = "# " + md_escape(d.title, false) + "\n\n" + md_rich(d.subtitle) + "\n\n";
  for (const auto& b : d.lead) std::visit(MdRender{out}, b);
  if (d.contents) {
    out += "**Contents:** ";
    for (std::size_t i = 0; i < d.sections.size(); ++i) {
      const auto& s = d.sections[i];
      out +=
          (i ? " · " : "") + std::string("[") + md_escape(s.title, false) + "](#" + s.anchor + ")";
    }
    out += "\n\n";
  }
  for (const auto& s : d.sections) {
    out += "## " + md_escape(s.title, false) + "\n\n";
    for (const auto& b : s.blocks) std::visit(MdRender{out}, b);
  }
  while (out.size() > 1 && out[out.size() - 2] == '\n') out.pop_back();  // one final newline
  return out;
}

}  // namespace dpcheck::reports
