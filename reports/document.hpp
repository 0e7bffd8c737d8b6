#pragma once
// A small document model (sections of headings, paragraphs, lists, tables, code and
// figures) between the run record and the text formats. report_document.cpp decides once
// what the report says; the Markdown and HTML renderers only decide how it looks, so the two
// reports cannot disagree. Strings here are raw: each renderer escapes for its format.
#include <string>
#include <variant>
#include <vector>

namespace dpcheck::reports::doc {

/// A verdict colour for a table cell or span (HTML colours it; Markdown relies on the word).
enum class Tone { none, pass, fail, finding, muted };

struct Span {
  enum class Kind { text, strong, code, link } kind = Kind::text;
  std::string text;
  Tone tone = Tone::none;
  std::string href{};  ///< link only: "#anchor" or a relative path ("report.md#anchor")
};
using Rich = std::vector<Span>;

struct Cell {
  std::string text;
  Tone tone = Tone::none;
  bool code = false;  ///< hex floats, commands: monospace, never reflowed
};

struct Heading {  ///< a sub-heading inside a section
  std::string text;
};
struct Paragraph {
  Rich text;
};
struct List {
  std::vector<Rich> items;
};
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  /// Column widths in percent of the table (HTML only; empty: the browser decides). Fixed
  /// widths keep a wide table inside a 1200-px window and an A4 page.
  std::vector<int> widths{};
};
struct Code {
  std::string text;
};
struct FigureBlock {
  int number = 0;
  std::string file;  ///< relative to the report: "figures/figure-1.svg"
  std::string title;
  std::string caption;
  std::string svg;  ///< the same text as the file, for inlining
};

using Block = std::variant<Heading, Paragraph, List, Table, Code, FigureBlock>;

struct Section {
  std::string title;
  std::string anchor;  ///< GitHub's anchor for the title, so both formats link the same way
  std::vector<Block> blocks;
};

struct Document {
  std::string title;
  Rich subtitle;
  /// The first screen, right after the subtitle and before the contents (issue 22): what is
  /// decided, on what evidence, with which caveats. HTML wraps it in <div id="decision">.
  std::vector<Block> lead{};
  bool contents = true;        ///< a table of contents after the lead
  std::string print_header{};  ///< printed at the top of every page (HTML only)
  std::vector<Section> sections;
};

}  // namespace dpcheck::reports::doc
