#include "reports/svg_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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
// Okabe and Ito's colours (told apart in the common colour blindnesses; yellow left out, too
// pale on white), five line patterns and seven marker shapes. Colour alone does not survive
// grey-scale printing: two curves always differ in marker, or in both colour and line.
constexpr std::array<const char*, 7> kColours = {"#000000", "#e69f00", "#56b4e9", "#009e73",
                                                 "#0072b2", "#d55e00", "#cc79a7"};
constexpr std::array<const char*, 5> kDashes = {"", "8 4", "2 3", "9 3 2 3", "12 3 2 3 2 3"};
constexpr std::array<const char*, 7> kMarkers = {"circle",        "square", "triangle", "diamond",
                                                 "triangle-down", "cross",  "plus"};
constexpr double kMarkerSize = 3.6;
constexpr int kMarkersPerCurve = 8;
constexpr double kPixel = 1.0;  // curves closer than this everywhere are drawn once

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
  const auto& range = is_x ? f.x_range : f.y_range;
  if (range.size() == 2) {
    if (is_x ? f.log_x : f.log_y) {
      Axis a = log_axis(range[0], range[1]);
      a.lo = range[0], a.hi = range[1];
      std::erase_if(a.major, [&](const Tick& t) { return t.value < a.lo || t.value > a.hi; });
      std::erase_if(a.minor, [&](double v) { return v < a.lo || v > a.hi; });
      return a;
    }
    return linear_axis_within(range[0], range[1], is_x ? f.x_step : 0);
  }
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

std::string marker_at(int marker, double x, double y) {
  const double r = kMarkerSize;
  switch (marker) {
    case 0:
      return fmt::format(R"(<circle cx="{}" cy="{}" r="{}"/>)", px(x), px(y), px(r));
    case 1:
      return fmt::format(R"(<path d="M{} {}h{}v{}h-{}z"/>)", px(x - r), px(y - r), px(2 * r),
                         px(2 * r), px(2 * r));
    case 2:
      return fmt::format(R"(<path d="M{} {}L{} {}L{} {}z"/>)", px(x), px(y - 1.25 * r),
                         px(x + 1.15 * r), px(y + 0.8 * r), px(x - 1.15 * r), px(y + 0.8 * r));
    case 3:
      return fmt::format(R"(<path d="M{} {}L{} {}L{} {}L{} {}z"/>)", px(x), px(y - 1.35 * r),
                         px(x + 1.35 * r), px(y), px(x), px(y + 1.35 * r), px(x - 1.35 * r), px(y));
    case 4:
      return fmt::format(R"(<path d="M{} {}L{} {}L{} {}z"/>)", px(x), px(y + 1.25 * r),
                         px(x + 1.15 * r), px(y - 0.8 * r), px(x - 1.15 * r), px(y - 0.8 * r));
    case 5:
      return fmt::format(R"(<path fill="none" stroke-width="2" d="M{} {}L{} {}M{} {}L{} {}"/>)",
                         px(x - r), px(y - r), px(x + r), px(y + r), px(x - r), px(y + r),
                         px(x + r), px(y - r));
    default:
      return fmt::format(R"(<path fill="none" stroke-width="2" d="M{} {}h{}M{} {}v{}"/>)",
                         px(x - 1.2 * r), px(y), px(2.4 * r), px(x), px(y - 1.2 * r), px(2.4 * r));
  }
}

using Pixels = std::vector<std::pair<double, double>>;

Pixels to_pixels(const Series& s, const Axis& xa, const Axis& ya) {
  Pixels p;
  for (const auto& [x, y] : s.points) p.emplace_back(to_x(xa, x), to_y(ya, y));
  return p;
}

// Distance from q to the polyline p (to its one point when it has one).
double distance_to(const std::pair<double, double>& q, const Pixels& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto a = p[i], b = i + 1 < p.size() ? p[i + 1] : p[i];
    const double dx = b.first - a.first, dy = b.second - a.second, len2 = dx * dx + dy * dy;
    const double t =
        len2 == 0
            ? 0
            : std::clamp(((q.first - a.first) * dx + (q.second - a.second) * dy) / len2, 0.0, 1.0);
    best = std::min(best, std::hypot(q.first - (a.first + t * dx), q.second - (a.second + t * dy)));
  }
  return best;
}

// Each point of either within a pixel of the other curve: one would hide the other.
bool coincide(const Pixels& a, const Pixels& b) {
  if (a.empty() || b.empty()) return false;
  const auto near = [](const Pixels& from, const Pixels& to) {
    return std::all_of(from.begin(), from.end(),
                       [&](const auto& q) { return distance_to(q, to) <= kPixel; });
  };
  return near(a, b) && near(b, a);
}

// The rule the styles keep: another marker, or both another colour and another line.
bool alike(const CurveStyle& a, const CurveStyle& b) {
  return a.marker == b.marker && (a.colour == b.colour || a.dash == b.dash);
}

int wrap_index(int v, std::size_t n) {
  const int m = static_cast<int>(n);
  return ((v % m) + m) % m;
}

std::string style_attrs(const CurveStyle& st) {
  const char* dash = kDashes[static_cast<std::size_t>(st.dash)];
  return fmt::format(R"(stroke="{}" stroke-width="2"{})",
                     kColours[static_cast<std::size_t>(st.colour)],
                     *dash ? fmt::format(R"( stroke-dasharray="{}")", dash) : std::string());
}

std::string draw_curve(const DrawnCurve& c, std::size_t index, const Pixels& p) {
  if (p.empty()) return "";
  const char* colour = kColours[static_cast<std::size_t>(c.style.colour)];
  std::string out =
      fmt::format(R"(<g class="series" data-marker="{}" fill="{}" stroke="{}">)",
                  kMarkers[static_cast<std::size_t>(c.style.marker)], colour, colour) +
      "\n";
  if (p.size() > 1) {
    std::string pts;
    for (const auto& [x, y] : p) {
      if (!pts.empty()) pts += ' ';
      pts += px(x) + "," + px(y);
    }
    out +=
        fmt::format(R"(<polyline fill="none" {} points="{}"/>)", style_attrs(c.style), pts) + "\n";
  }
  // A few markers along the curve, offset per curve so that neighbours' do not stack.
  const std::size_t every =
      std::max<std::size_t>(1, (p.size() + kMarkersPerCurve - 1) / kMarkersPerCurve);
  for (std::size_t i = (index * 3) % every; i < p.size(); i += every)
    out += marker_at(c.style.marker, p[i].first, p[i].second);
  return out + "\n</g>\n";
}

std::string legend_label(const Figure& f, const DrawnCurve& c) {
  std::string label;
  bool empty = true;
  for (std::size_t m : c.members) {
    label += (label.empty() ? "" : "; ") + f.series[m].label;
    empty = empty && f.series[m].points.empty();
  }
  if (c.members.size() > 1) label += " (coincide within a pixel: drawn once)";
  return label + (empty ? " (no data)" : "");
}

// A legend label's lines: wrapped to the figure's width, so a long one stays inside it.
std::vector<std::string> legend_lines(const std::string& label) {
  return wrap_text(label, 12, false, kWidth - kLegendText - kTitleMargin);
}

std::string draw_legend(const Figure& f, const std::vector<DrawnCurve>& curves, double top) {
  std::string out = "<g class=\"legend\">\n";
  double y = top;
  for (const auto& c : curves) {
    const char* colour = kColours[static_cast<std::size_t>(c.style.colour)];
    out += fmt::format(R"(<g fill="{}" stroke="{}"><line x1="{}" y1="{}" x2="{}" y2="{}" {}/>)",
                       colour, colour, px(kLeft), px(y - 4), px(kLeft + 32), px(y - 4),
                       style_attrs(c.style)) +
           marker_at(c.style.marker, kLeft + 16, y - 4) + "</g>\n";
    const auto lines = legend_lines(legend_label(f, c));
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

std::string draw_x_markers(const Figure& f, const Axis& xa) {
  std::string out;
  for (const auto& m : f.x_markers) {
    if (!std::isfinite(m.x) || m.x < xa.lo || m.x > xa.hi) continue;
    const double x = to_x(xa, m.x);
    const bool right_half = x > kLeft + kPlotWidth / 2;
    out +=
        fmt::format(
            R"(<g class="x-marker"><line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#57606a" stroke-width="1.5" stroke-dasharray="4 3"/>)",
            px(x), px(kTop - 4), px(kTop + kPlotHeight)) +
        fmt::format(
            R"(<text x="{}" y="{}" text-anchor="{}" font-size="11" fill="#57606a">{}</text></g>)",
            px(right_half ? x - 4 : x + 4), px(kTop - 6), right_half ? "end" : "start",
            xml_escape(m.label)) +
        "\n";
  }
  return out;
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

Axis linear_axis_within(double lo, double hi, double step) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || !std::isfinite(step) || step < 0) {
    throw std::invalid_argument(fmt::format("linear axis: bad range [{}, {}] or step {}",
                                            format_number(lo, 17), format_number(hi, 17),
                                            format_number(step, 17)));
  }
  if (step == 0) {  // the 1-2-5 step of the data-fitted axis, ticks kept inside
    const Axis a = linear_axis(lo, hi);
    step = a.major.size() > 1 ? a.major[1].value - a.major[0].value : hi - lo;
  }
  Axis a;
  a.lo = lo, a.hi = hi;
  const double slack = step * 1e-9;
  const double k0 = std::ceil((lo - slack) / step), k1 = std::floor((hi + slack) / step);
  const double max_abs = std::max(std::abs(lo), std::abs(hi));
  for (double k = k0; k <= k1; ++k)
    a.major.push_back({k * step, linear_label(k * step, step, max_abs), ""});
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

std::vector<DrawnCurve> drawn_curves(const Figure& f) {
  check_points(f);
  const Axis xa = make_axis(f, true), ya = make_axis(f, false);
  std::vector<Pixels> pixels;
  for (const auto& s : f.series) pixels.push_back(to_pixels(s, xa, ya));
  std::vector<DrawnCurve> curves;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const auto same = std::find_if(curves.begin(), curves.end(), [&](const DrawnCurve& c) {
      return coincide(pixels[c.members.front()], pixels[i]);
    });
    if (same != curves.end()) {
      same->members.push_back(i);
      continue;
    }
    const Series& s = f.series[i];
    const int n = static_cast<int>(curves.size());
    const int hue = s.hue >= 0 ? s.hue : n;
    CurveStyle want{wrap_index(hue, kColours.size()), wrap_index(s.dash, kDashes.size()),
                    wrap_index(s.marker >= 0 ? s.marker : hue, kMarkers.size())};
    // Alike an earlier curve: the next marker, then other lines, then other colours; the
    // first combination unlike every earlier curve, in a fixed order (deterministic).
    const auto clash = [&](const CurveStyle& st) {
      return std::any_of(curves.begin(), curves.end(),
                         [&](const DrawnCurve& c) { return alike(c.style, st); });
    };
    CurveStyle st = want;
    for (std::size_t k = 0; clash(st) && k < kColours.size() * kDashes.size() * kMarkers.size();
         ++k) {
      const int km = static_cast<int>(k % kMarkers.size());
      const int kd = static_cast<int>(k / kMarkers.size() % kDashes.size());
      const int kc = static_cast<int>(k / (kMarkers.size() * kDashes.size()));
      st = {wrap_index(want.colour + kc, kColours.size()),
            wrap_index(want.dash + kd, kDashes.size()),
            wrap_index(want.marker + km + 1, kMarkers.size())};
    }
    curves.push_back({{i}, st});
  }
  return curves;
}

std::string to_svg(const Figure& f) {
  figure_file_name(f);
  const std::vector<DrawnCurve> curves = drawn_curves(f);
  const Axis xa = make_axis(f, true), ya = make_axis(f, false);
  // A title wider than the figure wraps; the plot below moves down by the extra lines.
  const auto title = wrap_text(f.title, kTitleSize, true, kWidth - 2 * kTitleMargin);
  const double shift = static_cast<double>(title.size() - 1) * kTitleLine;
  const double legend_top = kTop + kPlotHeight + 62;
  std::size_t legend_rows = 0;
  for (const auto& c : curves) legend_rows += legend_lines(legend_label(f, c)).size();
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
  out += draw_x_markers(f, xa);
  bool any_point = false;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Pixels p = to_pixels(f.series[curves[i].members.front()], xa, ya);
    out += draw_curve(curves[i], i, p);
    any_point = any_point || !p.empty();
  }
  if (!any_point) {
    out +=
        fmt::format(
            R"(<text class="no-data" x="{}" y="{}" text-anchor="middle" fill="#777777">no data</text>)",
            px(kLeft + kPlotWidth / 2), px(kTop + kPlotHeight / 2)) +
        "\n";
  }
  out += draw_legend(f, curves, legend_top);
  if (shift > 0) out += "</g>\n";
  return out + "</svg>\n";
}

}  // namespace dpcheck::reports
