// Opens report.html in headless Chromium (Debian's `chromium`): the figures and tables must
// reach the rendered DOM, the page must paint, and the console must stay silent (a blocked
// resource, a CSP violation or a script error would log there). Then measures the text boxes
// in the DOM: every text of a figure inside the figure, its legend and title off the plot;
// the summary and the traceability matrix inside a 1200-px window and an A4 page's width.
// Skipped, not passed, without chromium.
//
// DPCHECK_REPORT_SCREENSHOT=<file.png> keeps a copy of the screenshot for review, and
// DPCHECK_REPORT_SCREENSHOT_DIR=<dir> the screenshots of each figure and of the summary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/report_dir.hpp"
#include "reports/report_text.hpp"
#include "reports/svg_writer.hpp"
#include "reports/text_escape.hpp"
#include "tests/reports/occurrences.hpp"
#include "tests/reports/token_check.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

namespace fs = std::filesystem;

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// Console messages reach stderr as "...:INFO:CONSOLE(n)] "message", source: ..." lines.
bool console_output(const std::string& log) {
  return log.find(":CONSOLE") != std::string::npos || log.find("Uncaught") != std::string::npos;
}

class Chromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_program("chromium")) {
      GTEST_SKIP() << "chromium not installed (apt-get install chromium) — NOT checked";
    }
    write_report_dir(testing::fixture_record(), dir.path() / "report");
  }

  struct Run {
    int rc = -1;
    std::string out, log;
  };

  // A fresh profile per run: a shared one would carry state between runs.
  Run chromium(const std::string& name, const std::string& args, const fs::path& page) {
    const auto out = dir.path() / (name + ".out"), log = dir.path() / (name + ".log");
    const std::string cmd =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--no-first-run --disable-background-networking --disable-component-update "
        "--disable-sync --enable-logging=stderr --v=0 --user-data-dir=" +
        testing::shell_quote((dir.path() / ("profile-" + name)).string()) + " " + args + " " +
        testing::shell_quote("file://" + page.string()) + " >" +
        testing::shell_quote(out.string()) + " 2>" + testing::shell_quote(log.string());
    Run r;
    r.rc = std::system(cmd.c_str());
    r.out = testing::read_file(out);
    r.log = testing::read_file(log);
    return r;
  }

  fs::path report() const { return dir.path() / "report" / "report.html"; }
  testing::TempDir dir;
};

// Measures the laid-out boxes and appends "MEASURED <n> figures, <m> cells" and one
// "OVERFLOW <what>" line per problem to the page (read back with --dump-dom). The report
// itself runs no script (its CSP forbids it), so the test pages are copies with this added.
const char* kMeasureScript = R"js(
(function () {
  const problems = [];
  const slack = 0.5;
  const name = (e) => e.tagName.toLowerCase() + (e.getAttribute('class') ? '.' + e.getAttribute('class') : '') +
      ' "' + (e.textContent || '').trim().slice(0, 60) + '"';
  const inside = (r, box) => r.left >= box.left - slack && r.right <= box.right + slack &&
      r.top >= box.top - slack && r.bottom <= box.bottom + slack;
  const meets = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
  document.querySelectorAll('svg.figure').forEach((svg) => {
    const box = svg.getBoundingClientRect();
    const id = svg.getAttribute('aria-labelledby') || 'svg';
    svg.querySelectorAll('text').forEach((t) => {
      if (!inside(t.getBoundingClientRect(), box)) problems.push(id + ': ' + name(t) + ' outside the figure');
    });
    const frame = svg.querySelector('rect.frame');
    const legend = svg.querySelector('g.legend');
    const title = svg.querySelector('text.title');
    if (frame && legend && legend.childElementCount > 0 && meets(legend.getBoundingClientRect(), frame.getBoundingClientRect()))
      problems.push(id + ': the legend overlaps the plot');
    if (frame && title && meets(title.getBoundingClientRect(), frame.getBoundingClientRect()))
      problems.push(id + ': the title overlaps the plot');
  });
  const scope = document.querySelectorAll('[data-measure]');
  const roots = scope.length ? scope : [];
  roots.forEach((root) => {
    root.querySelectorAll('.table-wrap').forEach((w) => {
      if (w.scrollWidth > w.clientWidth + 1) problems.push(root.id + ': a table is wider than its box (' + w.scrollWidth + ' > ' + w.clientWidth + ')');
    });
    root.querySelectorAll('td, th, p, li, h1, h2, h3').forEach((e) => {
      if (e.scrollWidth > e.clientWidth + 1) problems.push(root.id + ': ' + name(e) + ' overflows its box (' + e.scrollWidth + ' > ' + e.clientWidth + ')');
    });
  });
  if (document.documentElement.scrollWidth > window.innerWidth + 1)
    problems.push('page: wider than the window (' + document.documentElement.scrollWidth + ' > ' + window.innerWidth + ')');
  const pre = document.createElement('pre');
  pre.id = 'measured';
  pre.textContent = 'MEASURED ' + document.querySelectorAll('svg.figure').length + ' figures, ' +
      document.querySelectorAll('[data-measure] td').length + ' cells\n' + problems.map((p) => 'OVERFLOW ' + p).join('\n') + '\nEND';
  document.body.appendChild(pre);
})();
)js";

struct Measured {
  std::string summary;                // "MEASURED ..." line
  std::vector<std::string> overflow;  // one per problem
};

Measured parse_measured(const std::string& dom) {
  Measured m;
  const auto start = dom.find("<pre id=\"measured\">MEASURED");
  if (start == std::string::npos) return m;
  std::istringstream in(dom.substr(start + 19, dom.find("END", start) - start - 19));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("MEASURED", 0) == 0) m.summary = line;
    if (line.rfind("OVERFLOW", 0) == 0) m.overflow.push_back(line);
  }
  return m;
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The default run's own figure titles and labels: long enough to need wrapping at 720 units.
RunRecord record_with_real_titles() {
  RunRecord r = testing::fixture_record();
  const char* subject = " versus the outer roll to pitch gimbal nonorthogonality angle";
  r.figures[0].title = std::string("Figure 1. Star measurement vector directional error") + subject;
  r.figures[1].title = std::string("Figure 2. Star LOS rate test error") + subject;
  r.figures[2].title = std::string("Figure 3. LOS rate test sensitivity") + subject;
  for (auto& f : r.figures) f.x_label = "δ, outer roll to pitch gimbal nonorthogonality (rad)";
  r.figures[0].y_label = "ε, directional error (seconds of arc)";
  r.figures[2].series[3].label =
      "minimum recommended TOL12 (Ref. 3) (assumption): unitized_endpoints, measured in the "
      "AP-101's own short hexadecimal format with the wide add";
  return r;
}

TEST_F(Chromium, FiguresAndTablesReachTheDomWithoutConsoleErrors) {
  const Run r = chromium("dom", "--dump-dom", report());
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(count_occurrences(r.out, "<svg "), testing::fixture_record().figures.size());
  EXPECT_GE(count_occurrences(r.out, "<polyline "), 6u);  // the curves, not just empty frames
  EXPECT_GE(count_occurrences(r.out, "<table"), 10u);
  EXPECT_GE(count_occurrences(r.out, "<td"), 100u);
  EXPECT_EQ(count_occurrences(r.out, "<script"), 0u);
  EXPECT_FALSE(console_output(r.log)) << r.log;
}

TEST_F(Chromium, TheConsoleCheckSeesAScriptError) {
  // The negative control: without it a silent console could mean a blind check.
  const auto page = dir.path() / "broken.html";
  std::ofstream(page) << "<!DOCTYPE html><html><body><script>undefinedFn()</script></body></html>";
  const Run r = chromium("broken", "--dump-dom", page);
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_TRUE(console_output(r.log)) << r.log;
}

TEST_F(Chromium, PaintsANonEmptyScreenshot) {
  const auto png = dir.path() / "shot.png";
  const Run r = chromium("shot",
                         "--hide-scrollbars --window-size=1200,3000 --screenshot=" +
                             testing::shell_quote(png.string()),
                         report());
  ASSERT_EQ(r.rc, 0) << r.log;
  const std::string data = testing::read_file(png);
  ASSERT_GE(data.size(), 24u);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(be32(data, 16), 1200u);  // IHDR width
  EXPECT_EQ(be32(data, 20), 3000u);  // IHDR height
  // A blank 1200×3000 page compresses to a few kB; text, tables and curves do not.
  EXPECT_GT(data.size(), 100000u) << "screenshot looks blank";
  if (const char* keep = std::getenv("DPCHECK_REPORT_SCREENSHOT")) {
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
  }
}

class ChromiumMeasure : public Chromium {
 protected:
  Measured measure(const std::string& name, const std::string& html, int width) {
    const auto page = dir.path() / (name + ".html");
    std::ofstream(page, std::ios::binary) << html;
    const Run r =
        chromium(name, "--window-size=" + std::to_string(width) + ",1000 --dump-dom", page);
    EXPECT_EQ(r.rc, 0) << r.log;
    return parse_measured(r.out);
  }
  static std::string figure_page(const std::string& svg) {
    return "<!DOCTYPE html><html><head><meta charset=\"utf-8\"></head><body style=\"margin:0\">" +
           svg + "<script>" + kMeasureScript + "</script></body></html>";
  }
  // report.html without its CSP (which would block the measuring script), with the summary
  // and the traceability matrix marked for measuring.
  static std::string report_page(std::string html) {
    const auto csp = html.find("<meta http-equiv=\"Content-Security-Policy\"");
    html.erase(csp, html.find('>', csp) + 1 - csp);
    for (const char* id : {"summary", "traceability-matrix"}) {
      const std::string tag = std::string("<section id=\"") + id + "\"";
      html.replace(html.find(tag), tag.size(), tag + " data-measure");
    }
    return html.replace(html.rfind("</body>"), 7,
                        std::string("<script>") + kMeasureScript + "</script></body>");
  }
  void keep_screenshot(const std::string& name, const std::string& args, const fs::path& page) {
    const auto png = dir.path() / (name + ".png");
    const Run r = chromium(
        name, "--hide-scrollbars " + args + " --screenshot=" + testing::shell_quote(png.string()),
        page);
    ASSERT_EQ(r.rc, 0) << r.log;
    EXPECT_GT(testing::read_file(png).size(), 10000u) << name << " screenshot looks blank";
    if (const char* keep = std::getenv("DPCHECK_REPORT_SCREENSHOT_DIR"))
      fs::copy_file(png, fs::path(keep) / (name + ".png"), fs::copy_options::overwrite_existing);
  }
};

TEST_F(ChromiumMeasure, FigureTextStaysInsideTheFigureAndOffThePlot) {
  const RunRecord r = record_with_real_titles();
  for (const auto& f : r.figures) {
    const Measured m = measure(f.id, figure_page(to_svg(f)), 1200);
    EXPECT_EQ(m.summary, "MEASURED 1 figures, 0 cells") << f.id;
    EXPECT_TRUE(m.overflow.empty()) << f.id << ":\n" << join(m.overflow);
    const auto svg = dir.path() / (f.id + ".svg");
    std::ofstream(svg) << to_svg(f);
    keep_screenshot(f.id, "--window-size=720,700", svg);
  }
}

TEST_F(ChromiumMeasure, TheMeasurementSeesATitleOffTheFigureAndALegendOnThePlot) {
  // The negative control: the writer's former layout (one unwrapped title line) and a legend
  // moved onto the plot must both be reported.
  Figure f = record_with_real_titles().figures[0];
  std::string svg = to_svg(f);
  const auto t = svg.find("<text class=\"title\"");
  svg.replace(t, svg.find("</text>", t) + 7 - t,
              "<text class=\"title\" x=\"360\" y=\"26\" text-anchor=\"middle\" font-size=\"15\" "
              "font-weight=\"bold\">" +
                  xml_escape(f.title) + "</text>");
  const std::string legend = "<g class=\"legend\">";
  svg.replace(svg.find(legend), legend.size(),
              "<g class=\"legend\" transform=\"translate(0 -200)\">");
  const Measured m = measure("broken-figure", figure_page(svg), 1200);
  const std::string all = join(m.overflow);
  EXPECT_NE(all.find("text.title"), std::string::npos) << all;
  EXPECT_NE(all.find("the legend overlaps the plot"), std::string::npos) << all;
}

TEST_F(ChromiumMeasure, SummaryAndTraceabilityFitA1200PxWindowAndAnA4Page) {
  write_report_dir(record_with_real_titles(), dir.path() / "real");
  const std::string html = report_page(testing::read_file(dir.path() / "real" / "report.html"));
  // 794 px: an A4 page's width at 96 px per inch.
  for (int width : {1200, 794}) {
    const Measured m = measure("report-" + std::to_string(width), html, width);
    EXPECT_NE(m.summary.find("MEASURED 3 figures"), std::string::npos) << m.summary;
    EXPECT_TRUE(m.overflow.empty()) << width << " px:\n" << join(m.overflow);
  }
  keep_screenshot("summary", "--window-size=1200,1800", dir.path() / "real" / "report.html");
}

// Issue 22, item 4: no table breaks a word, a number or an id, in a 1200-px window, a
// 1000-px one (GitHub's width) and an A4 page's width; the default report's own tables are
// checked the same way in tests/verify.
TEST_F(ChromiumMeasure, NoTableBreaksAWordOrNumber) {
  write_report_dir(record_with_real_titles(), dir.path() / "real");
  const std::string html = testing::read_file(dir.path() / "real" / "report.html");
  for (int width : {1200, 1000, 794}) {
    const auto t = testing::check_tokens(html, width, dir.path());
    EXPECT_GT(t.tokens, 1000) << width << " px: the script did not measure the tables";
    EXPECT_EQ(join(t.broken), "") << width << " px";
  }
}

TEST_F(ChromiumMeasure, TheTokenCheckSeesTheBreaksOfTheFormerStyle) {
  // The negative control: the style before issue 22 (fixed column widths, emergency breaks
  // inside words, no token kept whole) broke "Requirement" and "R-LOS-CHAIN"; the check must
  // see such breaks.
  write_report_dir(record_with_real_titles(), dir.path() / "real");
  std::string html = testing::read_file(dir.path() / "real" / "report.html");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"table.fixed { table-layout: auto; }", "table.fixed { table-layout: fixed; }"},
           {"vertical-align: top; overflow-wrap: normal; }",
            "vertical-align: top; overflow-wrap: break-word; }"},
           {".tok { white-space: nowrap; overflow-wrap: normal; }", ".tok { }"}}) {
    const auto at = html.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    html.replace(at, from.size(), to);
  }
  const auto t = testing::check_tokens(html, 794, dir.path());
  EXPECT_NE(join(t.broken).find("traceability-matrix"), std::string::npos) << join(t.broken);
}

TEST_F(ChromiumMeasure, TheMeasurementSeesACellWiderThanItsTable) {
  const std::string page =
      "<!DOCTYPE html><html><body><section id=\"summary\" data-measure style=\"width:300px\">"
      "<div class=\"table-wrap\" style=\"overflow-x:auto\"><table><tr><td>" +
      std::string(200, 'x') + "</td></tr></table></div></section><script>" + kMeasureScript +
      "</script></body></html>";
  const Measured m = measure("broken-table", page, 1200);
  EXPECT_NE(join(m.overflow).find("a table is wider than its box"), std::string::npos)
      << join(m.overflow);
}

// ---- the first screen (issue 22, item 1) -----------------------------------------------
// The board's first screen must fit the first A4 page of the PDF and one screen of the
// summary as GitHub renders it. Page 1: report.html printed with every section hidden, so
// what prints is the title, the subtitle and the first screen; one page means it fits (and
// the control, with the summary section shown too, must print more than one). GitHub:
// summary.md through cmark-gfm in a 1000-px column with GitHub's markdown metrics (16 px
// type, line height 1.5, 6 x 13 px cells, 16 px between blocks); the first screen ends
// where "## Summary" starts, which must lie within 900 px of the top (a 1000 x 900 view).

int pdf_pages(const std::string& pdf) {
  return static_cast<int>(count_occurrences(pdf, "/Type /Page")) -
         static_cast<int>(count_occurrences(pdf, "/Type /Pages"));
}

class FirstScreen : public Chromium {
 protected:
  int print_pages(const std::string& name, std::string html, const std::string& hide) {
    html.replace(
        html.rfind("</head>"), 7,
        "<style>@media print { " + hide + " { display: none !important; } }</style></head>");
    const auto page = dir.path() / (name + ".html"), pdf = dir.path() / (name + ".pdf");
    std::ofstream(page, std::ios::binary) << html;
    const Run r = chromium(
        name, "--no-pdf-header-footer --print-to-pdf=" + testing::shell_quote(pdf.string()), page);
    EXPECT_EQ(r.rc, 0) << r.log;
    return pdf_pages(testing::read_file(pdf));
  }
};

TEST_F(FirstScreen, FitsTheFirstA4Page) {
  const std::string html = testing::read_file(report());
  ASSERT_NE(html.find("<div class=\"lead\" id=\"decision\">"), std::string::npos);
  EXPECT_EQ(print_pages("lead", html, "body > section"), 1);
  // The control: the first screen and the summary do not fit one page, so a count of one
  // above is a measurement, not the printer's default.
  EXPECT_GT(print_pages("lead-and-summary", html, "body > section:not(#summary)"), 1);
}

const char* kGitHubCss =
    "body{margin:0;width:1000px;font:16px/1.5 -apple-system,'Segoe UI','Noto Sans',Helvetica,"
    "Arial,sans-serif}h1{font-size:2em;padding-bottom:.3em;border-bottom:1px solid #d0d7de;"
    "margin:0 0 16px}h2{font-size:1.5em;padding-bottom:.3em;margin:24px 0 16px}p,ul,table{"
    "margin:0 0 16px}ul{padding-left:2em}table{border-collapse:collapse;display:block;"
    "overflow:auto}td,th{padding:6px 13px;border:1px solid #d0d7de}code{font-size:85%}";

TEST_F(FirstScreen, FitsOneScreenAsGitHubRendersTheSummary) {
  if (!testing::have_program("cmark-gfm"))
    GTEST_SKIP() << "cmark-gfm not installed (apt-get install cmark-gfm) — NOT checked";
  const auto md = dir.path() / "report" / "summary.md", body = dir.path() / "summary-body.html";
  ASSERT_EQ(std::system(("cmark-gfm -e table " + testing::shell_quote(md.string()) + " > " +
                         testing::shell_quote(body.string()))
                            .c_str()),
            0);
  // Where "## Summary" starts, in px from the top of the rendered page.
  auto summary_top = [&](const std::string& name, const std::string& html) {
    const std::string script =
        "<script>const h=[...document.querySelectorAll('h2')].find(e=>e.textContent==='Summary');"
        "const p=document.createElement('pre');p.id='measured';p.textContent='MEASURED '+"
        "(h?Math.round(h.getBoundingClientRect().top):-1)+' END';document.body.appendChild(p);"
        "</script>";
    const auto page = dir.path() / (name + ".html");
    std::ofstream(page, std::ios::binary)
        << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>" << kGitHubCss
        << "</style></head><body>" << html << script << "</body></html>";
    const Run r = chromium(name, "--window-size=1000,900 --dump-dom", page);
    EXPECT_EQ(r.rc, 0) << r.log;
    const std::string mark = "<pre id=\"measured\">MEASURED ";
    const auto at = r.out.find(mark);
    return at == std::string::npos ? -1 : std::stoi(r.out.substr(at + mark.size()));
  };
  const std::string html = testing::read_file(body);
  const int top = summary_top("github", html);
  EXPECT_GT(top, 200) << "the first screen is missing or empty";
  EXPECT_LE(top, 900) << "the first screen ends " << top << " px down: more than one screen";
  // The control: ten more list items in the first screen push it past one screen.
  std::string longer = html;
  std::string items;
  for (int i = 0; i < 10; ++i)
    items += "<li>" + std::string(150, 'x') + " " + std::string(150, 'y') + "</li>";
  longer.insert(longer.find("</ul>"), items);
  EXPECT_GT(summary_top("github-longer", longer), 900);
}

}  // namespace
}  // namespace dpcheck::reports
