#pragma once
// How every figure draws what it compares: one table of colour, line and marker per design,
// and the two filters every figure applies to its series.
#include <cstddef>
#include <string_view>
#include <utility>

#include "reports/run_record.hpp"
#include "variants/variant.hpp"

namespace dpcheck::narrative {

/// How a design's curves are drawn, in every figure: colour and line (Figures 4 and 5), marker
/// (Figure 3). A generic design keeps the series' default colour and line and gets the fifth
/// marker.
struct DesignStyle {
  bool styled;
  int hue, dash, marker;
};
DesignStyle style_of(variants::Design d);

/// Removes s's points that are not finite (where a variant's measurement failed: its λ is
/// not measurable there) and, when any were, says so in the label: "(not measurable at N of
/// M points, omitted)". The SVG writer refuses non-finite points, so every figure filters
/// them where its series are assembled. Returns the number removed.
std::size_t omit_unmeasurable(reports::Series& s);

/// The colour and line a variant has in every figure that compares variants (Figures 4 and
/// 5; svg_writer's palette): approx_dp vermillion solid, exact_dp blue dashed,
/// unitized_endpoints green dotted, cross_product orange dash-dot, the ideal test ("ideal")
/// black solid, the derivation ("derived") sky blue dash-dot-dot; a variant by its design in
/// the production registry. The marker is left to what the figure tells apart.
void style_by_variant(reports::Series& s, std::string_view variant);

/// Figure 5's rate axis fitted to where its curves change: from the last rate at which every
/// curve still has its first value to the first at which every curve has reached its last,
/// points outside dropped, on a linear axis. Returns the [lo, hi] kept.
std::pair<double, double> fit_rate_axis(reports::Figure& f);

}  // namespace dpcheck::narrative
