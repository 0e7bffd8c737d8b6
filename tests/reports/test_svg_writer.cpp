// The SVG plotter: ticks for known ranges, explicit rejection of what cannot be drawn, empty
// data drawn as an empty frame, and golden output for the fixture's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/svg_writer.hpp"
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
  EXPECT_EQ(count_occurrences(svg, "<circle"), 1u);
  // Once on the dashed curve, once on its legend sample.
  EXPECT_EQ(count_occurrences(svg, "stroke-dasharray"), 2u);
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
