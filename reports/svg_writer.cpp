#include "reports/svg_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "reports/number_format.hpp"
#include "reports/text_escape.hpp"

namespace dpcheck::reports {
namespace {

// Layout in SVG user units. The legend sits below the plot, one entry a line, so long
// series labels never cover the curves.
constexpr double kWidth = 720, kLeft = 84, kRight = 24, kTop = 48, kPlotHeight = 300;
constexpr double kPlotWidth = kWidth - kLeft - kRight;
constexpr double kLegendLine = 18;
constexpr std::array<const char*, 8> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                                 "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"};

constexpr double kTitleSize = 15, kTitleLine = 19, kTitleMargin = 16;
constexpr double kLegendText = kLeft + 40;  // x of a legend label, after its line sample

std::string px(double v) { return format_fixed(v, 2); }

// Advance width in em of one character, rounded up from DejaVu Sans Bold (the regular face
// is about 8 % narrower); anything not listed (Greek, symbols) as a wide lower-case letter.
double char_em(std::uint32_t c) {
  if (c == ' ' || c == 'i' || c == 'j' || c == 'l' || c == '.' || c == ',' || c == ':' ||
      c == ';' || c == '\'' || c == '!' || c == '|')
    return 0.36;
  if (c == 'f' || c == 'r' || c == 't' || c == '(' || c == ')' || c == '[' || c == ']' ||
      c == '-' || c == '/')
    return 0.52;
  if (c == 'm' || c == 'w' || c == 'M' || c == 'W') return 1.06;
  if (c >= 'A' && c <= 'Z') return 0.84;
  return 0.72;
}

double text_width(std::string_view s, double font_size, bool bold) {
  double em = 0;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t n = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
    em += char_em(n == 1 ? b : 0x100);
    i += n;
  }
  return em * font_size * (bold ? 1.0 : 0.92);
}

// As many digits as the step needs, so neighbouring ticks never share a label.
std::string linear_label(double v, double step, double max_abs) {
  if (v == 0) return "0";
  const int step_exp = static_cast<int>(std::floor(std::log10(step)));
  if (step_exp >= -6 && max_abs < 1e6) return format_fixed(v, std::max(0, -step_exp));
  const int top_exp = static_cast<int>(std::floor(std::log10(max_abs)));
  return format_number(v, std::max(1, top_exp - step_exp + 1));
}

double transform(const Axis& a, double v) { return a.log ? std::log10(v) : v; }

// Fraction of the way from lo to hi, in the axis's own metric.
double fraction(const Axis& a, double v) {
  const double lo = transform(a, a.lo), hi = transform(a, a.hi);
  return (transform(a, v) - lo) / (hi - lo);
}
double to_x(const Axis& a, double v) { return kLeft + fraction(a, v) * kPlotWidth; }
double to_y(const Axis& a, double v) { return kTop + (1 - fraction(a, v)) * kPlotHeight; }

void check_points(const Figure& f) {
  for (const auto& s : f.series) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto [x, y] = s.points[i];
      const auto where = [&](char axis, double v) {
        return fmt::format("figure '{}', series '{}': point {} has {} = {}", f.id, s.label, i, axis,
                           format_number(v, 17));
      };
      if (!std::isfinite(x)) throw std::invalid_argument(where('x', x) + " (not finite)");
      if (!std::isfinite(y)) throw std::invalid_argument(where('y', y) + " (not finite)");
      if (f.log_x && x <= 0) throw std::invalid_argument(where('x', x) + " on a log x axis");
      if (f.log_y && y <= 0) throw std::invalid_argument(where('y', y) + " on a log y axis");
    }
  }
}

Axis make_axis(const Figure& f, bool is_x) {
  bool any = false;
  double lo = 0, hi = 0;
  for (const auto& s : f.series) {
    for (const auto& p : s.points) {
      const double v = is_x ? p.first : p.second;
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
  }
  const bool log = is_x ? f.log_x : f.log_y;
  if (!any) return log ? log_axis(1, 10) : linear_axis(0, 1);  // an empty frame, labelled
  return log ? log_axis(lo, hi) : linear_axis(lo, hi);
}

std::string tick_text(const Tick& t, double x, double y, const char* anchor) {
  std::string s = fmt::format(R"(<text x="{}" y="{}" text-anchor="{}">{})", px(x), px(y), anchor,
                              xml_escape(t.text));
  if (!t.superscript.empty()) {
    s += fmt::format(R"(<tspan dy="-6" font-size="9">{}</tspan>)", xml_escape(t.superscript));
  }
  return s + "</text>\n";
}

std::string draw_axes(const Axis& xa, const Axis& ya) {
  const double bottom = kTop + kPlotHeight, right = kLeft + kPlotWidth;
  std::string grid, ticks, labels;  // labels apart: text under a stroke would smear
  for (const auto& t : xa.major) {
    const double x = to_x(xa, t.value);
    grid +=
        fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>)", px(x), px(kTop), px(bottom)) +
        "\n";
    ticks += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>)", px(x), px(bottom),
                         px(bottom + 6)) +
             "\n";
    labels += tick_text(t, x, bottom + 20, "middle");
  }
  for (const auto& t : ya.major) {
    const double y = to_y(ya, t.value);
    grid +=
        fmt::format(R"(<line x1="{1}" y1="{0}" x2="{2}" y2="{0}"/>)", px(y), px(kLeft), px(right)) +
        "\n";
    ticks += fmt::format(R"(<line x1="{1}" y1="{0}" x2="{2}" y2="{0}"/>)", px(y), px(kLeft - 6),
                         px(kLeft)) +
             "\n";
    labels += tick_text(t, kLeft - 9, y + 4, "end");
  }
  for (double v : xa.minor) {
    ticks += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>)", px(to_x(xa, v)),
                         px(bottom), px(bottom + 3)) +
             "\n";
  }
  for (double v : ya.minor) {
    ticks += fmt::format(R"(<line x1="{1}" y1="{0}" x2="{2}" y2="{0}"/>)", px(to_y(ya, v)),
                         px(kLeft - 3), px(kLeft)) +
             "\n";
  }
  return "<g class=\"grid\" stroke=\"#dddddd\" stroke-width=\"1\">\n" + grid + "</g>\n" +
         fmt::format(
             R"(<rect class="frame" x="{}" y="{}" width="{}" height="{}" fill="none" stroke="#333333"/>)",
             px(kLeft), px(kTop), px(kPlotWidth), px(kPlotHeight)) +
         "\n<g class=\"ticks\" stroke=\"#333333\">\n" + ticks + "</g>\n" +
         "<g class=\"tick-labels\" fill=\"#1b1f24\">\n" + labels + "</g>\n";
}

std::string draw_series(const Series& s, std::size_t index, const Axis& xa, const Axis& ya) {
  const char* color = kPalette[index % kPalette.size()];
  if (s.points.size() == 1) {  // a polyline of one point would be invisible
    return fmt::format(R"(<circle class="series" cx="{}" cy="{}" r="3" fill="{}"/>)",
                       px(to_x(xa, s.points[0].first)), px(to_y(ya, s.points[0].second)), color) +
           "\n";
  }
  if (s.points.empty()) return "";
  std::string pts;
  for (const auto& [x, y] : s.points) {
    if (!pts.empty()) pts += ' ';
    pts += px(to_x(xa, x)) + "," + px(to_y(ya, y));
  }
  return fmt::format(
             R"(<polyline class="series" fill="none" stroke="{}" stroke-width="2"{} points="{}"/>)",
             color, s.dashed ? R"( stroke-dasharray="7 4")" : "", pts) +
         "\n";
}

// A legend label's lines: wrapped to the figure's width, so a long one stays inside it.
std::vector<std::string> legend_lines(const Series& s) {
  return wrap_text(s.label + (s.points.empty() ? " (no data)" : ""), 12, false,
                   kWidth - kLegendText - kTitleMargin);
}

std::string draw_legend(const Figure& f, double top) {
  std::string out = "<g class=\"legend\">\n";
  double y = top;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const auto& s = f.series[i];
    out += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="{}" stroke-width="2"{}/>)",
                       px(kLeft), px(y - 4), px(kLeft + 32), px(y - 4),
                       kPalette[i % kPalette.size()], s.dashed ? R"( stroke-dasharray="7 4")" : "");
    const auto lines = legend_lines(s);
    out += fmt::format(R"(<text x="{}" y="{}">)", px(kLegendText), px(y));
    for (std::size_t k = 0; k < lines.size(); ++k) {
      out += k == 0 ? xml_escape(lines[k])
                    : fmt::format(R"(<tspan x="{}" dy="{}">{}</tspan>)", px(kLegendText),
                                  px(kLegendLine), xml_escape(lines[k]));
    }
    out += "</text>\n";
    y += static_cast<double>(lines.size()) * kLegendLine;
  }
  return out + "</g>\n";
}

}  // namespace

std::vector<std::string> wrap_text(const std::string& text, double font_size, bool bold,
                                   double max_width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    auto sp = text.find(' ', pos);
    if (sp == std::string::npos) sp = text.size();
    const std::string word = text.substr(pos, sp - pos);
    pos = sp + 1;
    if (word.empty()) continue;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(joined, font_size, bold) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line = joined;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

Axis linear_axis(double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max) || min > max) {
    throw std::invalid_argument(fmt::format("linear axis: bad range [{}, {}]",
                                            format_number(min, 17), format_number(max, 17)));
  }
  if (min == max) {  // one value: centre it in a range of its own scale
    const double d = (min == 0) ? 1 : std::abs(min) * 0.1;
    min -= d, max += d;
  }
  const double raw = (max - min) / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double n = raw / mag;
  const double step = (n < 1.5 ? 1 : n < 3 ? 2 : n < 7 ? 5 : 10) * mag;
  const double k0 = std::floor(min / step), k1 = std::ceil(max / step);
  Axis a;
  a.lo = k0 * step, a.hi = k1 * step;
  const double max_abs = std::max(std::abs(a.lo), std::abs(a.hi));
  for (double k = k0; k <= k1; ++k) {  // k * step: no accumulated rounding across ticks
    a.major.push_back({k * step, linear_label(k * step, step, max_abs), ""});
  }
  return a;
}

Axis log_axis(double min, double max) {
  if (!(min > 0) || !std::isfinite(max) || min > max) {
    throw std::invalid_argument(
        fmt::format("log axis: range [{}, {}] is not positive (a log axis needs 0 < min <= max)",
                    format_number(min, 17), format_number(max, 17)));
  }
  const int d0 = static_cast<int>(std::floor(std::log10(min)));
  int d1 = static_cast<int>(std::ceil(std::log10(max)));
  if (d1 <= d0) d1 = d0 + 1;
  Axis a;
  a.log = true;
  a.lo = std::pow(10.0, d0), a.hi = std::pow(10.0, d1);
  const int every = (d1 - d0 + 7) / 8;  // at most nine labelled decades
  for (int d = d0; d <= d1; ++d) {
    if ((d - d0) % every == 0) a.major.push_back({std::pow(10.0, d), "10", std::to_string(d)});
    if (d < d1 && d1 - d0 <= 5) {
      for (int m = 2; m <= 9; ++m) a.minor.push_back(m * std::pow(10.0, d));
    }
  }
  return a;
}

std::string figure_file_name(const Figure& f) {
  const bool ok = !f.id.empty() && std::all_of(f.id.begin(), f.id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
  if (!ok) {
    throw std::invalid_argument("figure id '" + f.id +
                                "' is not a non-empty run of [a-z0-9-] (it names a file)");
  }
  return f.id + ".svg";
}

std::string to_svg(const Figure& f) {
  figure_file_name(f);
  check_points(f);
  const Axis xa = make_axis(f, true), ya = make_axis(f, false);
  // A title wider than the figure wraps; the plot below moves down by the extra lines.
  const auto title = wrap_text(f.title, kTitleSize, true, kWidth - 2 * kTitleMargin);
  const double shift = static_cast<double>(title.size() - 1) * kTitleLine;
  const double legend_top = kTop + kPlotHeight + 62;
  std::size_t legend_rows = 0;
  for (const auto& s : f.series) legend_rows += legend_lines(s).size();
  const double height = shift + legend_top + static_cast<double>(legend_rows) * kLegendLine +
                        (f.series.empty() ? 0 : 4);

  std::string out = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" class="figure" viewBox="0 0 {0} {1}" width="{0}" height="{1}" font-family="sans-serif" font-size="12" role="img" aria-labelledby="{2}-title">)",
      px(kWidth), px(height), f.id);
  out += "\n" + fmt::format(R"(<title id="{}-title">{}</title>)", f.id, xml_escape(f.title)) + "\n";
  out += fmt::format(R"(<rect x="0" y="0" width="{}" height="{}" fill="#ffffff"/>)", px(kWidth),
                     px(height)) +
         "\n";
  out += fmt::format(
      R"(<text class="title" x="{}" y="26" text-anchor="middle" font-size="{}" font-weight="bold">)",
      px(kWidth / 2), px(kTitleSize));
  for (std::size_t k = 0; k < title.size(); ++k) {
    out += k == 0 ? xml_escape(title[k])
                  : fmt::format(R"(<tspan x="{}" dy="{}">{}</tspan>)", px(kWidth / 2),
                                px(kTitleLine), xml_escape(title[k]));
  }
  out += "</text>\n";
  if (shift > 0) out += fmt::format(R"svg(<g transform="translate(0 {})">)svg", px(shift)) + "\n";
  out += draw_axes(xa, ya);
  out +=
      fmt::format(R"(<text class="x-label" x="{}" y="{}" text-anchor="middle">{}</text>)",
                  px(kLeft + kPlotWidth / 2), px(kTop + kPlotHeight + 42), xml_escape(f.x_label)) +
      "\n";
  out +=
      fmt::format(
          R"svg(<text class="y-label" x="{0}" y="{1}" text-anchor="middle" transform="rotate(-90 {0} {1})">{2}</text>)svg",
          px(18), px(kTop + kPlotHeight / 2), xml_escape(f.y_label)) +
      "\n";
  bool any_point = false;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    out += draw_series(f.series[i], i, xa, ya);
    any_point = any_point || !f.series[i].points.empty();
  }
  if (!any_point) {
    out +=
        fmt::format(
            R"(<text class="no-data" x="{}" y="{}" text-anchor="middle" fill="#777777">no data</text>)",
            px(kLeft + kPlotWidth / 2), px(kTop + kPlotHeight / 2)) +
        "\n";
  }
  out += draw_legend(f, legend_top);
  if (shift > 0) out += "</g>\n";
  return out + "</svg>\n";
}

}  // namespace dpcheck::reports
