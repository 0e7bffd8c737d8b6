// summary.md: golden output, the 60,000-character bound in the worst case (every variant
// failing every requirement), GitHub-flavoured tables as cmark-gfm renders them, and the
// links into the full report.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/markdown_writer.hpp"
#include "reports/report_document.hpp"
#include "reports/report_text.hpp"
#include "reports/section_titles.hpp"
#include "reports/summary_document.hpp"
#include "tests/reports/occurrences.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;
using Verdict = RequirementResult::Verdict;

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  while (out.size() < n) out += s;
  return out.substr(0, n);
}

// Every variant fails every requirement with a long detail, and every config-sourced
// string is as long as the config accepts (500 characters) and hostile. `variants` and
// `requirements` give the catalogue's size: 6 and 30 are above today's (5 with the harness
// row, 22 requirements); 200 × 200, with a gate per variant and 60 findings, stands for a
// catalogue nobody has written yet.
RunRecord worst_case(std::size_t variants, std::size_t requirements) {
  RunRecord r = testing::fixture_record();
  const std::string hostile = repeat(std::string(testing::kHostile) + " ", 500);
  r.case_name = hostile;
  r.change_request = hostile;
  r.change_title = hostile;
  r.change_description = hostile;
  r.passed = false;
  r.requirements.clear();
  std::string failed;
  for (std::size_t v = 0; v < variants; ++v) {
    for (std::size_t q = 0; q < requirements; ++q) {
      RequirementResult row;
      row.requirement_id = "R-REQUIREMENT-" + std::to_string(q);
      row.variant = "variant_with_a_long_name_" + std::to_string(v);
      row.verdict = Verdict::fail;
      row.gating = true;
      row.detail = repeat("judged on TOL12 in [0.5, 1); | counterexample <x> ", 3000);
      r.requirements.push_back(row);
      if (v == 0) failed += "failed: " + row.requirement_id + " (judged on TOL12 in [0.5, 1)) ";
    }
  }
  r.candidate = "variant_with_a_long_name_0";
  r.gates = {{"self-check", false, failed},
             {"candidate: " + r.candidate, false, failed},
             {"baseline", false, failed}};
  r.findings.clear();
  const int findings = variants > 100 ? 60 : 12;
  for (int i = 0; i < findings; ++i)
    r.findings.push_back({"F-" + std::to_string(i), hostile, repeat(hostile, 3000), false});
  if (variants > 100)  // one gate per variant, as a lead might add
    for (std::size_t v = 0; v < variants; ++v)
      r.gates.push_back({hostile + std::to_string(v), false, repeat(hostile, 5000)});
  return r;
}

TEST(Summary, Golden) {
  EXPECT_GOLDEN("summary.md", to_summary_markdown(testing::fixture_record()));
}

TEST(Summary, WorstCaseOfTodaysCatalogueFitsWithoutCuttingARow) {
  const RunRecord r = worst_case(6, 30);
  const std::string md = to_summary_markdown(r);
  EXPECT_LE(md.size(), kSummaryMaxBytes);
  // Every variant keeps its row and its FAIL; nothing was shortened away.
  for (int v = 0; v < 6; ++v)
    EXPECT_NE(md.find("variant_with_a_long_name_" + std::to_string(v) + "` |"), std::string::npos)
        << v;
  EXPECT_EQ(md.find("shortened"), std::string::npos);
  EXPECT_GE(count_occurrences(md, "**FAIL**"), 6u + 3u);  // each variant, each gate
}

TEST(Summary, AnyRecordFitsAndSaysWhenShortened) {
  const std::string md = to_summary_markdown(worst_case(200, 200));
  EXPECT_LE(md.size(), kSummaryMaxBytes);
  EXPECT_NE(md.find("This summary was shortened to fit 60,000 characters"), std::string::npos);
  EXPECT_NE(md.find("variants shown here"), std::string::npos);
}

TEST(Summary, TheBoundIsNotVacuous) {
  // The full-scale rendering of the big record is far over the limit: the cut above is real.
  RunRecord r = worst_case(200, 200);
  doc::Document d;
  d.sections.push_back(build_summary_section(r, "report.md", 1.0));
  EXPECT_GT(render_markdown(d).size(), kSummaryMaxBytes);
}

TEST(Summary, LinksIntoEverySectionOfTheReport) {
  const std::string md = to_summary_markdown(testing::fixture_record());
  for (const auto& title : report_section_titles()) {
    if (title == "Summary") continue;
    EXPECT_NE(md.find("](report.md#" + heading_anchor(title) + ")"), std::string::npos) << title;
  }
}

TEST(Summary, ReportSectionTitlesAreTheDocumentsOwn) {
  const auto d = build_document(testing::fixture_record());
  ASSERT_EQ(d.sections.size(), report_section_titles().size());
  for (std::size_t i = 0; i < d.sections.size(); ++i)
    EXPECT_EQ(d.sections[i].title, report_section_titles()[i]);
}

// cmark-gfm's HTML for each table: its rows, each the text of its cells (tags dropped,
// entities decoded). GFM pads or drops cells to the header's count, so a stray pipe shows
// as a cell whose text is cut, not as a longer row: compare texts, not counts.
std::string unescape(std::string s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const auto semi = s.find(';', i);
    const std::string e = s.substr(i, semi + 1 - i);
    out += e == "&lt;" ? "<" : e == "&gt;" ? ">" : e == "&amp;" ? "&" : e == "&quot;" ? "\"" : e;
    i = semi;
  }
  return out;
}

std::vector<std::vector<std::vector<std::string>>> rendered_tables(const std::string& html) {
  std::vector<std::vector<std::vector<std::string>>> out;
  for (auto t = html.find("<table>"); t != std::string::npos; t = html.find("<table>", t + 1)) {
    const std::string table = html.substr(t, html.find("</table>", t) - t);
    std::vector<std::vector<std::string>> rows;
    for (auto r = table.find("<tr>"); r != std::string::npos; r = table.find("<tr>", r + 1)) {
      const std::string row = table.substr(r, table.find("</tr>", r) - r);
      std::vector<std::string> cells;
      for (auto c = row.find("<t", 1); c != std::string::npos; c = row.find("<t", c + 1)) {
        if (row.compare(c, 3, "<td") != 0 && row.compare(c, 3, "<th") != 0) continue;
        const auto start = row.find('>', c) + 1;
        const auto end = row.find("</t", start);
        std::string text;
        bool tag = false;
        for (char ch : row.substr(start, end - start)) {
          if (ch == '<') tag = true;
          if (!tag) text += ch;
          if (ch == '>') tag = false;
        }
        cells.push_back(unescape(text));
      }
      rows.push_back(cells);
    }
    out.push_back(rows);
  }
  return out;
}

class SummaryCmark : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_program("cmark-gfm"))
      GTEST_SKIP() << "cmark-gfm not installed (apt-get install cmark-gfm) — NOT checked";
  }
  std::string render(const std::string& md) {
    const auto in = dir.path() / "summary.md", out = dir.path() / "summary.html";
    std::ofstream(in, std::ios::binary) << md;
    const std::string cmd = "cmark-gfm -e table " + testing::shell_quote(in.string()) + " > " +
                            testing::shell_quote(out.string());
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return testing::read_file(out);
  }
  testing::TempDir dir;
};

TEST_F(SummaryCmark, EveryTableRendersWithItsCellsIntact) {
  RunRecord hostile = worst_case(6, 30);
  for (auto& g : hostile.gates) g.detail = std::string(testing::kHostile) + " | " + g.id;
  for (const RunRecord& r : {testing::fixture_record(), hostile, worst_case(200, 200)}) {
    const std::string html = render(to_summary_markdown(r));
    const auto tables = rendered_tables(html);
    // With plan verdicts, first the variant x plan table and the TOL12 design (issue 20);
    // then gates, variants, the memo's figures, λ: each a table, not a paragraph of pipes.
    const std::size_t first = r.plans.verdicts.empty() ? 0 : 1;
    ASSERT_EQ(tables.size(), first + 4u) << html.substr(0, 2000);
    if (first > 0) {
      const auto& plans = tables[0];
      ASSERT_EQ(plans.size(), 3u);  // exact_dp in SCALAR and in DOUBLE
      EXPECT_EQ(plans[1], (std::vector<std::string>{"exact_dp", "SCALAR (gated)", "FAIL",
                                                    "R-LOS-SENS, R-LOS-CHAIN", "-3.45 %",
                                                    "0.810 ± 0.005", "1323 (0 above, 1323 below)",
                                                    "X'40FFFFD1' (-3 steps, λ +0.3 %)"}));
      EXPECT_EQ(plans[2][2], "PASS");
      EXPECT_EQ(plans[2][3], "none");
      EXPECT_EQ(plans[2][7], "none below 1");
    }
    const auto& gates = tables[first];
    ASSERT_GE(gates.size(), 2u);
    EXPECT_EQ(gates[0], (std::vector<std::string>{"Gate", "Verdict", "Detail"}));
    for (std::size_t i = 1; i < gates.size(); ++i) {
      const Gate& g = r.gates[i - 1];
      ASSERT_EQ(gates[i].size(), 3u);
      EXPECT_EQ(gates[i][0].substr(0, 40), g.id.substr(0, 40));
      EXPECT_EQ(gates[i][1], g.passed ? "PASS" : "FAIL");
      EXPECT_EQ(gates[i][2].substr(0, 40), g.detail.substr(0, 40)) << "a cell was split";
    }
    std::vector<std::string> names;
    for (const auto& q : r.requirements)
      if (std::find(names.begin(), names.end(), q.variant) == names.end())
        names.push_back(q.variant);
    const auto& variants = tables[first + 1];
    ASSERT_GE(variants.size(), 2u);
    for (std::size_t i = 1; i < variants.size(); ++i) {
      ASSERT_EQ(variants[i].size(), variants[0].size());
      EXPECT_EQ(variants[i][0], names[i - 1]);
      EXPECT_TRUE(variants[i][6] == "PASS" || variants[i][6] == "FAIL") << variants[i][6];
    }
    EXPECT_EQ(html.find("<script"), std::string::npos);
  }
}

TEST_F(SummaryCmark, TheCellCheckSeesASplitCell) {
  // The negative control: an unescaped pipe in a cell cuts its text.
  const auto tables =
      rendered_tables(render("| a | b |\n|---|---|\n| x \\| y | z |\n| x | y | z |\n"));
  ASSERT_EQ(tables.size(), 1u);
  EXPECT_EQ(tables[0][1][0], "x | y");
  EXPECT_EQ(tables[0][2][0], "x");
  EXPECT_EQ(tables[0][2][1], "y");  // z is gone: GFM drops the extra cell
}

// The first screen (issue 22, item 1), as summary.md shows it before "## Summary".
std::string first_screen(const RunRecord& r) {
  const std::string md = to_summary_markdown(r);
  return md.substr(0, md.find("\n## Summary"));
}

TEST(FirstScreen, SaysWhatIsProposedDecidedAndWhereAndWhatElseFailed) {
  RunRecord r = testing::fixture_record();
  r.change_request = "CR-79-0043";
  r.change_title = "Cross-product LOS rate test";
  r.change_description = "Replace U.V > TOL12 by |U x V| < sin(acos TOL12) with U.V > 0";
  const std::string s = first_screen(r);
  EXPECT_NE(s.find("**Change request:** **CR-79-0043** · Cross-product LOS rate test. Proposed "
                   "change: Replace U.V \\> TOL12"),
            std::string::npos)
      << s;
  // The fixture's candidate gate passed and its baseline gate failed: the decision is FAIL
  // and says which gate decided it.
  EXPECT_NE(s.find("**Decision: FAIL** — `exact_dp` meets every candidate requirement, judged "
                   "in float, double, long double, mp50 and the AP-101 plan SCALAR."),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("**Gate baseline failed**"), std::string::npos) << s;
  // The numbers carry their kind and the caveats their register ids.
  for (const char* part : {"(measured from the variant's own accept decisions", "derived: 5 steps",
                           "± one standard error", "A-PLAN", "A-DEBRIS", "[Assumptions]("})
    EXPECT_NE(s.find(part), std::string::npos) << part << "\n" << s;
}

TEST(FirstScreen, ARunWithoutAChangeRequestSaysSoAndHowToNameOne) {
  RunRecord r = testing::fixture_record();
  r.change_request.clear();
  const std::string s = first_screen(r);
  EXPECT_NE(s.find("**Change request:** none named. Name it with change\\_request"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("Change request **none named**"), std::string::npos) << s;
}

TEST(FirstScreen, AFailedCandidateNamesTheRequirementsAndThePlan) {
  RunRecord r = testing::fixture_record();
  r.gates[3].passed = false;
  for (auto& q : r.requirements)
    if (q.variant == r.candidate && q.gating && q.requirement_id == "R-LOS-SENS-1")
      q.verdict = Verdict::fail;
  for (auto& v : r.plans.verdicts)
    if (v.variant == r.candidate && v.gating) {
      v.passed = false;
      v.failing = {"R-LOS-CHAIN"};
      v.why = "50 % rate 0.8095 of the ideal test's";
    }
  const std::string s = first_screen(r);
  EXPECT_NE(s.find("**Decision: FAIL** — `exact_dp` fails "), std::string::npos) << s;
  EXPECT_NE(s.find("In SCALAR: 50 % rate 0.8095 of the ideal test's."), std::string::npos) << s;
}

}  // namespace
}  // namespace dpcheck::reports
