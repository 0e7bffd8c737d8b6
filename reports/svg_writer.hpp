#pragma once
// A small SVG plotter of our own for reports::Figure. Debian packages no C++ plotting
// library we could depend on, and the reports must be byte-identical for the same record:
// every coordinate and label here is formatted with fixed precision, without locale.
#include <string>
#include <vector>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// A labelled tick. Log axes label decades as 10^k: `text` = "10", `superscript` = "k".
struct Tick {
  double value = 0;
  std::string text;
  std::string superscript;
};

/// An axis's range (what the plot edges map to) and its ticks.
struct Axis {
  bool log = false;
  double lo = 0;
  double hi = 1;
  std::vector<Tick> major;
  std::vector<double> minor;  ///< unlabelled (2..9 × 10^k on log axes with few decades)
};

/// Linear axis covering [min, max], extended to whole multiples of a 1-2-5 step giving
/// about five intervals.
Axis linear_axis(double min, double max);

/// Log axis covering [min, max], extended to whole decades. Throws std::invalid_argument
/// unless 0 < min <= max: a non-positive value has no place on a log axis, and dropping it
/// silently would hide it from the reader.
Axis log_axis(double min, double max);

/// Linear axis with the given ends; ticks at the multiples of step inside them (step 0: the
/// 1-2-5 step linear_axis would choose). Throws std::invalid_argument unless lo < hi.
Axis linear_axis_within(double lo, double hi, double step);

/// How a curve is drawn: indices into the writer's colours (Okabe-Ito), line patterns and
/// marker shapes.
struct CurveStyle {
  int colour = 0;
  int dash = 0;
  int marker = 0;
};

/// One curve as drawn: the series it stands for (more than one where they coincide within a
/// pixel everywhere, so one would hide the other: drawn once, its legend entry naming each)
/// and its style. Any two curves of a figure differ in marker, or in both colour and line,
/// so that they stay apart in grey-scale and to a colour-blind reader: the series' own style
/// where that holds, else the first combination (in a fixed order) that does.
struct DrawnCurve {
  std::vector<std::size_t> members;  ///< indices into Figure::series, ascending
  CurveStyle style;
};
std::vector<DrawnCurve> drawn_curves(const Figure& f);

/// "figure-1.svg" for id "figure-1". Throws std::invalid_argument unless the id is a
/// non-empty run of [a-z0-9-]: it becomes a file name and an HTML id.
std::string figure_file_name(const Figure& f);

/// Splits text at spaces into lines no wider than max_width user units at font_size, by a
/// conservative estimate of DejaVu Sans's advance widths (bold when `bold`); a word wider
/// than a line gets a line of its own. The Chromium test measures the real boxes.
std::vector<std::string> wrap_text(const std::string& text, double font_size, bool bold,
                                   double max_width);

/// The figure as a standalone SVG document (no XML declaration, so the same text can be
/// inlined in HTML). Throws std::invalid_argument on a bad id, a non-finite point or a
/// non-positive value on a log axis, naming the figure, series and point.
std::string to_svg(const Figure& f);

}  // namespace dpcheck::reports
