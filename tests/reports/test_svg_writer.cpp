// The SVG plotter: ticks for known ranges, explicit rejection of what cannot be drawn, empty
// data drawn as an empty frame, and golden output for the fixture's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/svg_writer.hpp"
#include "tests/reports/figure_check.hpp"
#include "tests/reports/occurrences.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

std::vector<std::string> labels(const Axis& a) {
  std::vector<std::string> v;
  for (const auto& t : a.major)
    v.push_back(t.text + (t.superscript.empty() ? "" : "^" + t.superscript));
  return v;
}

TEST(LinearAxis, DeltaRangeGetsHalfMilliradianSteps) {
  // [0, 0.002] / 5 = 4e-4 → the 1-2-5 step above it is 5e-4: five intervals.
  const Axis a = linear_axis(0, 0.002);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0", "0.0005", "0.0010", "0.0015", "0.0020"}));
  EXPECT_DOUBLE_EQ(a.lo, 0);
  EXPECT_DOUBLE_EQ(a.hi, 0.002);
}

TEST(LinearAxis, RangeIsExtendedToWholeSteps) {
  // [0.041, 0.0652]: raw step 0.00484 → 0.005; ends floor/ceil to 0.040 and 0.070.
  const Axis a = linear_axis(0.041, 0.0652);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0.040", "0.045", "0.050", "0.055", "0.060",
                                                 "0.065", "0.070"}));
  EXPECT_NEAR(a.lo, 0.040, 1e-15);
  EXPECT_NEAR(a.hi, 0.070, 1e-15);
}

TEST(LinearAxis, ArcsecondRange) {
  // [0, 583.4]: raw step 116.68 = 1.17 × 100, below 1.5 × 100 → step 100, ends 0 and 600.
  const Axis a = linear_axis(0, 583.4);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0", "100", "200", "300", "400", "500", "600"}));
}

TEST(LinearAxis, SingleValueGetsARangeAroundIt) {
  const Axis a = linear_axis(5, 5);
  EXPECT_LT(a.lo, 5);
  EXPECT_GT(a.hi, 5);
  const Axis z = linear_axis(0, 0);
  EXPECT_LT(z.lo, 0);
  EXPECT_GT(z.hi, 0);
}

TEST(LinearAxis, NeighbouringTicksNeverShareALabel) {
  // A narrow range far from zero needs more digits than the fixed 6-decimal format has.
  const Axis a = linear_axis(1.0000000001, 1.0000000009);
  auto l = labels(a);
  ASSERT_GE(l.size(), 2u);
  EXPECT_EQ(std::adjacent_find(l.begin(), l.end()), l.end()) << l.front() << " … " << l.back();
}

TEST(LogAxis, DecadeTicksCoverTheRange) {
  const Axis a = log_axis(1e-4, 2e-3);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"10^-4", "10^-3", "10^-2"}));
  EXPECT_DOUBLE_EQ(a.lo, 1e-4);
  EXPECT_DOUBLE_EQ(a.hi, 1e-2);
  EXPECT_EQ(a.minor.size(), 16u);  // 2..9 in each of the two decades
}

TEST(LogAxis, ManyDecadesThinTheLabels) {
  const Axis a = log_axis(1e-20, 1);  // 20 decades → every 3rd labelled
  EXPECT_LE(a.major.size(), 9u);
  EXPECT_EQ(a.major.front().superscript, "-20");
  EXPECT_TRUE(a.minor.empty());
}

TEST(LogAxis, SingleDecadeValueGetsOneDecade) {
  const Axis a = log_axis(1e-3, 1e-3);
  EXPECT_EQ(a.major.size(), 2u);
}

TEST(LogAxis, RejectsNonPositiveValuesExplicitly) {
  EXPECT_THROW(log_axis(0, 1), std::invalid_argument);
  EXPECT_THROW(log_axis(-1e-3, 1), std::invalid_argument);
  Figure f{"figure-9", "t", "x", "y", true, false, {{"s", false, {{1e-3, 1}, {0.0, 2}}}}, ""};
  try {
    to_svg(f);
    FAIL() << "a zero on a log x axis was drawn";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("figure-9"), std::string::npos) << m;
    EXPECT_NE(m.find("series 's'"), std::string::npos) << m;
    EXPECT_NE(m.find("point 1"), std::string::npos) << m;
    EXPECT_NE(m.find("log x axis"), std::string::npos) << m;
  }
  f.log_x = false, f.log_y = true, f.series[0].points = {{1, -2}};
  EXPECT_THROW(to_svg(f), std::invalid_argument);
}

TEST(Svg, RejectsNonFinitePointsAndBadIds) {
  Figure f{"figure-9",
           "t",
           "x",
           "y",
           false,
           false,
           {{"s", false, {{1, 1}, {2, std::numeric_limits<double>::quiet_NaN()}}}},
           ""};
  EXPECT_THROW(to_svg(f), std::invalid_argument);
  f.series[0].points = {{1, 1}};
  for (const char* id : {"", "../evil", "Figure-1", "a b", "x.svg"}) {
    f.id = id;
    EXPECT_THROW(to_svg(f), std::invalid_argument) << "id '" << id << "'";
  }
}

TEST(Svg, EmptyFigureDrawsALabelledFrame) {
  Figure f{
      "figure-9", "Nothing yet", "δ (rad)", "ε (arcsec)", true, true, {{"empty series", true, {}}},
      ""};
  const std::string svg = to_svg(f);
  EXPECT_NE(svg.find(">no data<"), std::string::npos);
  EXPECT_NE(svg.find("empty series (no data)"), std::string::npos);
  EXPECT_EQ(count_occurrences(svg, "<polyline"), 0u);
  EXPECT_NE(svg.find("δ (rad)"), std::string::npos);
  Figure none{"figure-8", "No series", "x", "y", false, false, {}, ""};
  EXPECT_NE(to_svg(none).find(">no data<"), std::string::npos);
}

TEST(Svg, SolidDashedAndSinglePointSeries) {
  Figure f{"figure-9",
           "t",
           "x",
           "y",
           false,
           false,
           {{"solid", false, {{0, 0}, {1, 1}}},
            {"dashed", true, {{0, 1}, {1, 0}}},
            {"one", false, {{0.5, 0.5}}}},
           ""};
  const std::string svg = to_svg(f);
  EXPECT_EQ(count_occurrences(svg, "<polyline"), 2u);
  // Markers: the circle of the first curve on each of its two points and on its legend sample;
  // the single point is drawn as its marker alone (a polyline of one point would not show).
  EXPECT_EQ(count_occurrences(svg, "<circle"), 3u);
  EXPECT_EQ(count_occurrences(svg, "data-marker=\"triangle\""), 1u);
  // Once on the dashed curve, once on its legend sample.
  EXPECT_EQ(count_occurrences(svg, "stroke-dasharray=\"8 4\""), 2u);
  // Linear [0, 1]: data corners map onto the plot frame's corners (84, 348) and (696, 48).
  EXPECT_NE(svg.find(R"(points="84.00,348.00 696.00,48.00")"), std::string::npos) << svg;
}

TEST(Svg, EscapesLabels) {
  Figure f{"figure-9",
           testing::kHostile,
           testing::kHostile,
           testing::kHostile,
           false,
           false,
           {{testing::kHostile, false, {{0, 0}, {1, 1}}}},
           ""};
  const std::string svg = to_svg(f);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt; | a &amp; b &quot;q&quot; &#39;a&#39;"),
            std::string::npos);
  EXPECT_EQ(testing::xml_wellformed_error(svg), "");
}

TEST(Svg, ALongTitleWrapsAndMovesThePlotDown) {
  Figure f = testing::fixture_record().figures[0];
  const std::string short_svg = to_svg(f);
  f.title =
      "Figure 1. Star measurement vector directional error versus the outer roll to pitch "
      "gimbal nonorthogonality angle";
  const std::string svg = to_svg(f);
  const auto title = svg.substr(svg.find("<text class=\"title\""));
  const std::string text = title.substr(0, title.find("</text>"));
  EXPECT_NE(text.find("<tspan x=\"360.00\" dy=\"19.00\">"), std::string::npos) << text;
  EXPECT_NE(svg.find("<g transform=\"translate(0 19.00)\">"), std::string::npos);
  EXPECT_EQ(short_svg.find("<g transform="), std::string::npos);  // a short title: as before
  // Every line fits the estimate's width; the Chromium test measures the real boxes.
  for (const auto& line : wrap_text(f.title, 15, true, 720 - 32))
    EXPECT_LT(line.size(), 80u) << line;
  EXPECT_EQ(wrap_text("one", 15, true, 10), std::vector<std::string>{"one"});  // a long word stays
  EXPECT_EQ(wrap_text("", 15, true, 100), std::vector<std::string>{""});
}

// Figures a reader can read (issue 22): any two curves differ in marker or in both colour and
// line, curves within a pixel of each other are drawn once and named together, and the
// check that says so sees the defects of the figures as drawn before.

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& l : v) out += l + "\n";
  return out;
}

TEST(SvgLegibility, FiguresAsDrawnBeforeIssue22FailTheCheck) {
  // The negative control: the default report's Figures 3-5 as main drew them on 2026-12-18.
  const auto dir = testing::golden_dir() / "before-issue-22";
  const auto f3 = testing::legibility_problems(testing::read_file(dir / "figure-3.svg"));
  const std::string all3 = joined(f3);
  // STS-1 exact_dp and unitized_endpoints (AP-101 hfp32): the same red dash.
  EXPECT_NE(all3.find("'STS-1: exact_dp' (#d62728, dash 7 4, marker none) and curve 9 'STS-1: "
                      "unitized_endpoints (AP-101 hfp32)' (#d62728, dash 7 4, marker none) look "
                      "alike"),
            std::string::npos)
      << all3;
  // approx_dp and exact_dp (AP-101 hfp32): the same blue.
  EXPECT_NE(all3.find("'STS-1: approx_dp' (#1f77b4, solid, marker none) and curve 8 'STS-1: "
                      "exact_dp (AP-101 hfp32)' (#1f77b4, dash 7 4, marker none) look alike"),
            std::string::npos)
      << all3;
  const std::string all5 =
      joined(testing::legibility_problems(testing::read_file(dir / "figure-5.svg")));
  EXPECT_NE(all5.find("'ideal test (oracle&#39;s true angle)' (#1f77b4, dash 7 4, marker none) "
                      "and curve 8 'cross_product SCALAR' (#1f77b4, solid, marker none) look "
                      "alike"),
            std::string::npos)
      << all5;
  EXPECT_NE(all5.find("lie within a pixel"), std::string::npos) << all5;
  const std::string all4 =
      joined(testing::legibility_problems(testing::read_file(dir / "figure-4.svg")));
  EXPECT_NE(all4.find("'exact_dp -Y' (#2ca02c, solid, marker none) and curve 3 'exact_dp -Z' "
                      "(#9467bd, solid, marker none) lie within a pixel of each other"),
            std::string::npos)
      << all4;
}

Figure crowded_figure() {
  // Eight series all asking for one style, two of them the same curve, one half a pixel off.
  Figure f{"figure-9", "t", "x", "y", false, false, {}, ""};
  for (int k = 0; k < 8; ++k) {
    Series s{"s" + std::to_string(k), 0, {}, 0, 0};
    const double lift = k == 1 ? 0 : k == 2 ? 0.001 : 0.1 * k;  // 0.001 of 300 px: 0.3 px
    for (int i = 0; i <= 10; ++i) s.points.emplace_back(i, i * i / 100.0 + lift);
    f.series.push_back(std::move(s));
  }
  return f;
}

TEST(SvgLegibility, SeriesAskingForOneStyleAreDrawnApart) {
  const Figure f = crowded_figure();
  const std::string svg = to_svg(f);
  EXPECT_EQ(testing::legibility_problems(svg), std::vector<std::string>{});
  const auto curves = drawn_curves(f);
  ASSERT_EQ(curves.size(), 6u);  // s0 = s1 (the same points) = s2 (within a pixel)
  EXPECT_EQ(curves[0].members, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(count_occurrences(svg, "<polyline"), 6u);
  EXPECT_NE(svg.find(">s0; s1; s2 (coincide within a pixel: drawn once)<"), std::string::npos);
  // The first keeps the style it asked for; the others move to the next marker.
  EXPECT_EQ(curves[0].style.marker, 0);
  EXPECT_EQ(curves[1].style.marker, 1);
}

TEST(SvgLegibility, TheCheckSeesALookAlikeAndAHiddenCurve) {
  // Also a negative control, on the writer's own output with one curve's marker and points
  // overwritten to match another's.
  std::string svg = to_svg(crowded_figure());
  const auto first = svg.find("data-marker=\"");
  const auto second = svg.find("data-marker=\"", first + 1);
  svg.replace(second, svg.find('"', second + 13) + 1 - second,
              svg.substr(first, svg.find('"', first + 13) + 1 - first));
  const std::string all = joined(testing::legibility_problems(svg));
  EXPECT_NE(all.find("look alike"), std::string::npos) << all;
  const auto p1 = svg.find("points=\""), p2 = svg.find("points=\"", p1 + 1);
  const std::string pts = svg.substr(p1, svg.find('"', p1 + 8) + 1 - p1);
  svg.replace(p2, svg.find('"', p2 + 8) + 1 - p2, pts);
  EXPECT_NE(joined(testing::legibility_problems(svg)).find("lie within a pixel"),
            std::string::npos);
}

TEST(SvgLegibility, FixtureFiguresPass) {
  for (const auto& f : testing::fixture_record().figures)
    EXPECT_EQ(testing::legibility_problems(to_svg(f)), std::vector<std::string>{}) << f.id;
}

TEST(Svg, FittedAxisAndMarker) {
  Figure f{"figure-9", "t", "outer roll (deg)", "y", false, false, {{"a", 0, {{0, 1}, {360, 2}}}},
           ""};
  f.x_range = {0, 360};
  f.x_step = 45;
  f.x_markers = {{90, "λ_ideal"}};
  const std::string svg = to_svg(f);
  EXPECT_NE(svg.find(">360</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">400</text>"), std::string::npos);
  EXPECT_NE(svg.find(">315</text>"), std::string::npos);
  // 90 of 360 is a quarter of the plot's 612 units from its left edge at 84.
  EXPECT_NE(svg.find(R"(<line x1="237.00")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">λ_ideal</text>"), std::string::npos);
  const Axis a = linear_axis_within(0.0234, 0.0731, 0);
  EXPECT_DOUBLE_EQ(a.lo, 0.0234);
  EXPECT_DOUBLE_EQ(a.hi, 0.0731);
  EXPECT_EQ(labels(a), (std::vector<std::string>{"0.03", "0.04", "0.05", "0.06", "0.07"}));
}

TEST(Svg, Deterministic) {
  const auto r = testing::fixture_record();
  for (const auto& f : r.figures) EXPECT_EQ(to_svg(f), to_svg(f));
}

TEST(Svg, GoldenFigures) {
  for (const auto& f : testing::fixture_record().figures) {
    const std::string svg = to_svg(f);
    EXPECT_EQ(testing::xml_wellformed_error(svg), "") << f.id;
    const std::string name = "figures/" + figure_file_name(f);
    const std::string diff = testing::compare_golden(name, svg);  // writes in update mode
    if (!testing::update_golden_mode()) {
      EXPECT_EQ(diff, "") << name;
    }
  }
  if (testing::update_golden_mode()) GTEST_SKIP() << "updated figures/*.svg";
}

}  // namespace
}  // namespace dpcheck::reports
