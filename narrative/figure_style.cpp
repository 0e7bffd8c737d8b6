#include "narrative/figure_style.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "variants/registry.hpp"

namespace dpcheck::narrative {

DesignStyle style_of(variants::Design d) {
  using variants::Design;
  switch (d) {
    case Design::approx_dp:
      return {true, 5, 0, 0};
    case Design::exact_dp:
      return {true, 4, 1, 1};
    case Design::unitized_endpoints:
      return {true, 3, 2, 2};
    case Design::cross_product:
      return {true, 1, 3, 3};
    case Design::generic:
      break;
  }
  return {false, 0, 0, 4};
}

std::size_t omit_unmeasurable(reports::Series& s) {
  const std::size_t all = s.points.size();
  const std::size_t omitted = std::erase_if(s.points, [](const std::pair<double, double>& p) {
    return !std::isfinite(p.first) || !std::isfinite(p.second);
  });
  if (omitted > 0)
    s.label += " (not measurable at " + std::to_string(omitted) + " of " + std::to_string(all) +
               " points, omitted)";
  return omitted;
}

void style_by_variant(reports::Series& s, std::string_view variant) {
  // The oracle's own curves by their names; a variant's by its design.
  if (variant == "ideal") {
    s.hue = 0;
    s.dash = 0;
    return;
  }
  if (variant == "derived") {
    s.hue = 2;
    s.dash = 4;
    return;
  }
  if (const DesignStyle st = style_of(variants::registry().design_of(variant)); st.styled) {
    s.hue = st.hue;
    s.dash = st.dash;
  }
}

std::pair<double, double> fit_rate_axis(reports::Figure& f) {
  // Per series: the index of its last point still at its first value and of its first point
  // already at its last value. The kept range spans every series' change, one point either
  // side.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : f.series) {
    const auto& p = s.points;
    if (p.empty()) continue;
    std::size_t a = 0, b = p.size() - 1;
    while (a + 1 < p.size() && p[a + 1].second == p.front().second) ++a;
    while (b > 0 && p[b - 1].second == p.back().second) --b;
    lo = std::min(lo, p[a].first);
    hi = std::max(hi, p[std::max(a, b)].first);
  }
  if (!(lo < hi)) return {lo, hi};
  for (auto& s : f.series)
    std::erase_if(s.points, [&](const auto& p) { return p.first < lo || p.first > hi; });
  f.log_x = false;
  f.x_range = {lo, hi};
  return {lo, hi};
}

}  // namespace dpcheck::narrative
