// report.md: golden output, GitHub-flavoured structure, and escaping of config strings.
#include <gtest/gtest.h>

#include <sstream>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/markdown_writer.hpp"
#include "reports/report_text.hpp"
#include "reports/text_escape.hpp"

namespace dpcheck::reports {
namespace {

// Cell boundaries GFM sees on a table line: pipes not preceded by a backslash.
int unescaped_pipes(const std::string& line) {
  int n = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    n += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
  return n;
}

TEST(Markdown, Golden) { EXPECT_GOLDEN("report.md", to_markdown(testing::fixture_record())); }

TEST(Markdown, Deterministic) {
  const auto r = testing::fixture_record();
  EXPECT_EQ(to_markdown(r), to_markdown(r));
}

TEST(Markdown, HasEverySectionAndFigureLinks) {
  const std::string md = to_markdown(testing::fixture_record());
  for (const char* h : {"## Summary", "## Memo reproduction", "## Traceability matrix",
                        "## Figures", "## Variant comparison", "## Property results",
                        "## Mutant self-check", "## Baseline comparison", "## Provenance",
                        "## Assumptions", "### Requirements with no check",
                        "### Checks with no requirement", "### Shrunk counterexamples"}) {
    EXPECT_NE(md.find(std::string("\n") + h + "\n"), std::string::npos) << h;
  }
  for (int n = 1; n <= 3; ++n) {
    const std::string link = "](figures/figure-" + std::to_string(n) + ".svg)";
    EXPECT_NE(md.find(link), std::string::npos) << link;
  }
  EXPECT_NE(md.find("Simulation: 4096 star pairs per δ"), std::string::npos);
  EXPECT_NE(md.find("(#traceability-matrix)"), std::string::npos);
}

// Issue 20: a not-resolvable run reads "not resolvable" (in its scalars, with its reason
// under the table), never "passed", and a row whose only evidence in a gated scalar it was reads
// NOT SHOWN.
TEST(Markdown, NotResolvableRunsAndNotShownRowsSaySo) {
  const std::string md = to_markdown(testing::fixture_record());
  EXPECT_NE(md.find("| prop.geo\\_stretch | `exact_dp` | hfp32 | not resolvable | 200 |"),
            std::string::npos);
  EXPECT_NE(md.find("- **prop.geo\\_stretch** not resolvable in hfp32 (exact\\_dp): allowance at "
                    "least the effect sought"),
            std::string::npos);
  EXPECT_NE(md.find("not resolvable: hfp32"), std::string::npos);  // the property matrix
  const auto row = md.find("| R-GEO-1 | `exact_dp` |");
  ASSERT_NE(row, std::string::npos);
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("| **NOT<br>SHOWN** |"), std::string::npos) << line;
}

// The flight table's truncation window judges the emulator, not the variant (issue 22): a
// window of [0, 0.0606] deg/s around unitized_endpoints' λ must not read as a green PASS.
TEST(Markdown, TheFlightWindowIsAnEmulatorCheckNotAVerdict) {
  RunRecord r = testing::fixture_record();
  ASSERT_FALSE(r.flight.lambdas.empty());
  r.flight.lambdas[0].window_lo_deg_s = 0;
  r.flight.lambdas[0].window_hi_deg_s = 0.0606;
  r.flight.lambdas[0].inside_window = true;
  const std::string md = to_markdown(r);
  const auto from = md.find("## Flight arithmetic (AP-101)");
  ASSERT_NE(from, std::string::npos);
  const std::string section = md.substr(from, md.find("\n## ", from + 1) - from);
  EXPECT_EQ(section.find("| PASS |"), std::string::npos) << section;
  EXPECT_NE(section.find("| consistent |"), std::string::npos) << section;
  EXPECT_NE(section.find("not that the variant works"), std::string::npos) << section;
  r.flight.lambdas[0].inside_window = false;
  EXPECT_NE(to_markdown(r).find("INCONSISTENT"), std::string::npos);
}

TEST(Markdown, EveryTableRowHasTheHeaderCellCount) {
  // A config string's `|` left unescaped would add a cell and shift the row's columns.
  std::istringstream in(to_markdown(testing::fixture_record()));
  std::string line;
  int header = -1, tables = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '|') {
      header = -1;
      continue;
    }
    if (header < 0) {
      header = unescaped_pipes(line);
      ++tables;
    }
    EXPECT_EQ(unescaped_pipes(line), header) << line;
  }
  EXPECT_GE(tables, 10);
}

TEST(Markdown, NoRawHtmlFromTheRecord) {
  const std::string md = to_markdown(testing::fixture_record());
  // Every '<' is escaped except the <br> the renderer itself writes in table cells.
  for (auto p = md.find('<'); p != std::string::npos; p = md.find('<', p + 1)) {
    EXPECT_TRUE((p > 0 && md[p - 1] == '\\') || md.compare(p, 4, "<br>") == 0)
        << md.substr(p > 20 ? p - 20 : 0, 40);
  }
  EXPECT_NE(md.find("\\<script\\>alert(1)\\</script\\>"), std::string::npos);
  EXPECT_EQ(md.find(" & b"), std::string::npos);  // an unescaped & could start an entity
}

TEST(MarkdownEscape, InlineSpecials) {
  EXPECT_EQ(md_escape("a|b*c_d`e[f]<g>&h$i~j\\k"),
            "a\\|b\\*c\\_d\\`e\\[f\\]\\<g\\>\\&h\\$i\\~j\\\\k");
  EXPECT_EQ(md_escape("0.065 deg/s (59%)"), "0.065 deg/s (59%)");  // no noise on plain text
}

TEST(MarkdownEscape, LineStartsCannotOpenBlocks) {
  EXPECT_EQ(md_escape("# not a heading"), "\\# not a heading");
  EXPECT_EQ(md_escape("- not a list"), "\\- not a list");
  EXPECT_EQ(md_escape("12. not a list"), "12\\. not a list");
  EXPECT_EQ(md_escape("## h"), "\\## h");
  EXPECT_EQ(md_escape("a\n---"), "a\\\n\\---");  // not a setext underline
  EXPECT_EQ(md_escape("-5 ulps"), "-5 ulps");
  EXPECT_EQ(md_escape("a\n> not a quote"), "a\\\n\\> not a quote");
  EXPECT_EQ(md_escape("a\n    not code"), "a\\\nnot code");
  EXPECT_EQ(md_cell("two\nlines"), "two<br>lines");
}

TEST(MarkdownEscape, CodeSpansAndBlocksOutgrowTheirContent) {
  EXPECT_EQ(md_code_span("a`b", false), "``a`b``");
  EXPECT_EQ(md_code_span("`x`", false), "`` `x` ``");
  EXPECT_EQ(md_code_span("a|b", true), "`a\\|b`");
  EXPECT_EQ(md_code_block("x\n```\ny"), "````text\nx\n```\ny\n````\n");
}

TEST(TextEscape, InvalidUtf8AndControlsBecomeReplacementCharacters) {
  EXPECT_EQ(sanitize_text("ok δ"), "ok δ");
  EXPECT_EQ(sanitize_text("a\x01z"), "a\xEF\xBF\xBDz");
  EXPECT_EQ(sanitize_text("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(sanitize_text("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
  EXPECT_EQ(sanitize_text("tab\tnl\n"), "tab\tnl\n");
  EXPECT_EQ(xml_attr("a\"b\nc"), "a&quot;b&#10;c");
}

}  // namespace
}  // namespace dpcheck::reports
