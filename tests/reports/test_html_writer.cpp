// report.html: golden output, self-containment, escaping, print styles, inline figures.
#include <gtest/gtest.h>

#include <algorithm>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/html_writer.hpp"
#include "reports/report_text.hpp"
#include "reports/svg_writer.hpp"
#include "tests/reports/occurrences.hpp"

namespace dpcheck::reports {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](char c) {
    return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  });
  return s;
}

TEST(Html, Golden) { EXPECT_GOLDEN("report.html", to_html(testing::fixture_record())); }

TEST(Html, Deterministic) {
  const auto r = testing::fixture_record();
  EXPECT_EQ(to_html(r), to_html(r));
}

// The text of the page without the spans and break hints the table cells add around escaped
// text (html_writer.cpp: tokens kept whole, paths that may break after a slash).
std::string without_cell_markup(std::string html) {
  for (const std::string tag :
       {"<span class=\"tok\">", "<span class=\"free\">", "</span>", "<wbr>"})
    for (auto p = html.find(tag); p != std::string::npos; p = html.find(tag, p))
      html.erase(p, tag.size());
  return html;
}

TEST(Html, NoScriptAndEveryRecordStringEscaped) {
  const std::string html = to_html(testing::fixture_record());
  EXPECT_EQ(lower(html).find("<script"), std::string::npos);
  EXPECT_GE(count_occurrences(
                without_cell_markup(html),
                "&lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39;"),
            10u);
  // Event-handler attributes would run script without a <script> element.
  for (const char* attr : {" onload=", " onerror=", " onclick=", "javascript:"}) {
    EXPECT_EQ(lower(html).find(attr), std::string::npos) << attr;
  }
}

TEST(Html, SelfContained) {
  const std::string html = lower(to_html(testing::fixture_record()));
  for (const char* external : {"<link", " src=", "url(", "@import", "<img", "<iframe", "<object"}) {
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  }
  // The only URL is the SVG namespace name, which is never fetched.
  EXPECT_EQ(count_occurrences(html, "://"),
            count_occurrences(html, "xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_NE(html.find("content-security-policy"), std::string::npos);
}

TEST(Html, FiguresInlinedVerbatimAndSectionsPresent) {
  const auto r = testing::fixture_record();
  const std::string html = to_html(r);
  for (const auto& f : r.figures) EXPECT_NE(html.find(to_svg(f)), std::string::npos) << f.id;
  EXPECT_EQ(count_occurrences(html, "<section id="),
            12u);  // the summary, ten sections, the appendix
  EXPECT_GE(count_occurrences(html, "<table"), 10u);
  EXPECT_NE(html.find("<figcaption><strong>Figure 2.</strong>"), std::string::npos);
}

TEST(Html, ReadablePrinted) {
  const std::string html = to_html(testing::fixture_record());
  EXPECT_NE(html.find("@media print"), std::string::npos);
  EXPECT_NE(html.find("break-before: page"), std::string::npos);
  EXPECT_NE(html.find("overflow-wrap: anywhere", html.find("@media print")), std::string::npos);
  EXPECT_NE(html.find("max-width: 100%"), std::string::npos);  // figures shrink to the page
  // Every page names the change request and numbers itself.
  EXPECT_NE(html.find("@top-left { content: "), std::string::npos);
  EXPECT_NE(html.find("counter(page) \" of \" counter(pages)"), std::string::npos);
}

}  // namespace
}  // namespace dpcheck::reports
