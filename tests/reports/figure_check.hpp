#pragma once
// What a reader can tell apart in a figure, read back from its SVG text alone (not from the
// writer's bookkeeping): each drawn curve's colour, line pattern, marker shape and vertices
// in pixels. Two curves look alike when they share the marker and either the colour or the
// line pattern: one colour in two patterns reads as one curve broken up, and colour alone is
// lost in grey-scale printing and to a colour-blind reader. One hides the other when every
// vertex of each lies within a pixel of the other's line.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dpcheck::reports::testing {

struct DrawnLine {
  std::string colour, dash, marker, label;
  std::vector<std::pair<double, double>> points;
};

inline std::string svg_attr(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = tag.find(key);
  if (at == std::string::npos) return "";
  const auto from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

/// Every <polyline> of the figure with its style: the colour and marker from the enclosing
/// <g class="series"> where the polyline does not carry them.
inline std::vector<DrawnLine> drawn_lines(const std::string& svg) {
  std::vector<DrawnLine> out;
  for (auto p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) {
    const std::string tag = svg.substr(p, svg.find('>', p) - p);
    DrawnLine d;
    const auto g = svg.rfind("<g class=\"series\"", p);
    const bool in_group = g != std::string::npos && svg.find("</g>", g) > p;
    const std::string gtag = in_group ? svg.substr(g, svg.find('>', g) - g) : "";
    d.colour = svg_attr(tag, "stroke");
    if (d.colour.empty()) d.colour = svg_attr(gtag, "stroke");
    d.dash = svg_attr(tag, "stroke-dasharray");
    d.marker = svg_attr(gtag, "data-marker");
    if (d.marker.empty()) d.marker = "none";
    std::istringstream in(svg_attr(tag, "points"));
    for (std::string xy; in >> xy;) {
      const auto comma = xy.find(',');
      d.points.emplace_back(std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1)));
    }
    out.push_back(std::move(d));
  }
  // Legend entries in drawing order: the first line of each <text> in g.legend.
  const auto legend = svg.find("<g class=\"legend\">");
  std::size_t i = 0;
  for (auto t = svg.find("<text", legend);
       legend != std::string::npos && t != std::string::npos && i < out.size();
       t = svg.find("<text", t + 1), ++i) {
    const auto from = svg.find('>', t) + 1;
    out[i].label = svg.substr(from, svg.find('<', from) - from);
  }
  return out;
}

inline double distance_to_line(const std::pair<double, double>& q,
                               const std::vector<std::pair<double, double>>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double ax = p[i].first, ay = p[i].second;
    const double dx = p[i + 1].first - ax, dy = p[i + 1].second - ay;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((q.first - ax) * dx + (q.second - ay) * dy) / len2 : 0;
    t = std::max(0.0, std::min(1.0, t));
    best = std::min(best, std::hypot(q.first - ax - t * dx, q.second - ay - t * dy));
  }
  return best;
}

/// One line per problem; empty when every curve can be told apart and seen.
inline std::vector<std::string> legibility_problems(const std::string& svg) {
  const auto lines = drawn_lines(svg);
  std::vector<std::string> problems;
  const auto name = [&](std::size_t i) {
    return "curve " + std::to_string(i) + " '" + lines[i].label + "' (" + lines[i].colour + ", " +
           (lines[i].dash.empty() ? "solid" : "dash " + lines[i].dash) + ", marker " +
           lines[i].marker + ")";
  };
  const auto within = [](const DrawnLine& a, const DrawnLine& b) {
    return std::all_of(a.points.begin(), a.points.end(),
                       [&](const auto& q) { return distance_to_line(q, b.points) <= 1.0; });
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const auto &a = lines[i], &b = lines[j];
      if (a.marker == b.marker && (a.colour == b.colour || a.dash == b.dash))
        problems.push_back(name(i) + " and " + name(j) + " look alike");
      if (within(a, b) && within(b, a))
        problems.push_back(name(i) + " and " + name(j) + " lie within a pixel of each other");
    }
  }
  return problems;
}

}  // namespace dpcheck::reports::testing
