#include "reports/system_section.hpp"

#include <fmt/format.h>

#include "reports/doc_helpers.hpp"
#include "reports/metric_keys.hpp"
#include "reports/number_format.hpp"
#include "reports/section_titles.hpp"

namespace dpcheck::reports {

namespace {

using doc::Cell;
using doc::cell;
using doc::Span;
using doc::text;
using doc::Tone;

Cell num(double v, int sig = 6) { return doc::num_cell(v, sig); }
std::string pct(double x) { return fmt::format("{:+.2f} %", x * 100); }

const SystemAcceptance* ideal_of(const SystemAnalysis& s) {
  for (const auto& a : s.acceptance)
    if (a.variant == "ideal") return &a;
  return nullptr;
}

/// λ_ideal as the oracle certified it for the reference case (memo eq. (4)); 0 when the run
/// has no memo values. Asked of the record, not of any variant's row.
double lambda_ideal(const RunRecord& r) {
  const auto it = r.memo_values.find(metric_key::memo("lambda_ideal_deg_s"));
  return it == r.memo_values.end() ? 0 : it->second.value;
}

/// A rate or ratio with its standard error: "0.04098 ± 0.00002".
std::string with_se(double v, double se) {
  return se > 0 ? fmt::format("{} ± {}", format_number(v, 5), format_number(se, 2))
                : format_number(v, 5);
}

/// A fraction of the debris as a percentage with its interval, "30.59 % [30.5, 30.68]" (the
/// findings' and README's way), marked (W) where the interval is the pooled Wilson one
/// rather than the stratified design's.
std::string fraction(double p, double lo, double hi, bool stratified) {
  return fmt::format("{} % [{}, {}]", format_number(100 * p, 4), format_number(100 * lo, 4),
                     format_number(100 * hi, 4)) +
         (stratified ? "" : " (W)");
}

}  // namespace

std::vector<doc::Block> system_summary(const RunRecord& r) {
  const SystemAnalysis& s = r.system;
  if (!s.ran) return {};
  std::vector<doc::Block> out;
  out.push_back(doc::Heading{"Flight geometry (TNB_CL, trackers, debris)"});
  const double ideal = lambda_ideal(r);
  doc::Rich p{
      text("Through the four-gimbal chain the stretch acts only where the boresight lies "
           "in the DP matrix's plane after the outer roll. approx_dp: ")};
  for (const auto& l : s.lambdas) {
    if (l.variant != "approx_dp") continue;
    p.push_back(text(fmt::format(
        "{} tracker λ = {} deg/s at outer roll 0°, {} deg/s at 90°, worst {} ({} over "
        "λ_ideal), mean over attitudes {} ({}); ",
        l.tracker, format_number(l.at0_deg_s, 6), format_number(l.at90_deg_s, 6),
        format_number(l.worst_deg_s, 6), ideal > 0 ? pct(l.worst_deg_s / ideal - 1) : "?",
        format_number(l.mean_deg_s, 6), ideal > 0 ? pct(l.mean_deg_s / ideal - 1) : "?")));
  }
  p.push_back(text("the worst case over attitudes equals eq. (5) (SYSTEM-LAMBDA)."));
  out.push_back(doc::Paragraph{p});
  if (const SystemAcceptance* id = ideal_of(s)) {
    doc::Rich q{text(fmt::format(
        "Debris Monte Carlo ({} trials, σ = {} arcsec, rates "
        "log-uniform {}–{} deg/s; assumptions): the ideal test accepts "
        "50 % at {} deg/s and {} of the debris; ",
        s.trials, format_number(s.sigma_arcsec, 4), format_number(s.rate_min_deg_s, 4),
        format_number(s.rate_max_deg_s, 4), with_se(id->rate50_deg_s, id->rate50_se_deg_s),
        fraction(id->debris_fraction, id->debris_lo, id->debris_hi, id->debris_stratified)))};
    for (const auto& a : s.acceptance) {
      if (a.variant == "ideal") continue;
      q.push_back(text(fmt::format(
          "{} in {}: 50 % at {} deg/s ({}× ideal), debris {}, {}; ", a.variant, a.arithmetic,
          with_se(a.rate50_deg_s, a.rate50_se_deg_s), with_se(a.ratio_to_ideal, a.ratio_se),
          fraction(a.debris_fraction, a.debris_lo, a.debris_hi, a.debris_stratified),
          a.excess_trials + a.missed_trials == 0
              ? std::string("identical decisions to the ideal test on every trial")
              : fmt::format("{} trials decided otherwise than the ideal test ({} accepted that "
                            "it rejects, {} rejected that it accepts)",
                            a.excess_trials + a.missed_trials, a.excess_trials, a.missed_trials))));
      if (a.interrupted_trials > 0)
        q.push_back(text(fmt::format("on {} trials its test took a program interrupt and "
                                     "decided nothing (counted as rejected); ",
                                     a.interrupted_trials)));
    }
    q.push_back(
        text("50 % rates ± their standard error; 95 % intervals of the stratified design "
             "in brackets, (W): pooled Wilson interval where fewer than 10 trials count."));
    out.push_back(doc::Paragraph{q});
  }
  return out;
}

doc::Section system_section(const RunRecord& r) {
  doc::Section s;
  s.title = "Flight geometry";
  s.anchor = heading_anchor(s.title);
  const SystemAnalysis& sys = r.system;
  if (!sys.ran) {
    s.blocks.push_back(doc::Paragraph{{text("The flight-geometry analyses did not run.")}});
    return s;
  }
  s.blocks.push_back(doc::Paragraph{
      {text("Every variant is used through TNB_CL, navigation base to cluster, composed from "
            "its own DP matrix; measurement vectors come from the two star trackers. The "
            "conventions are assumptions (the memo states none):")}});
  doc::List conv;
  for (const auto& a : sys.assumptions) conv.items.push_back({text(a)});
  s.blocks.push_back(std::move(conv));

  s.blocks.push_back(doc::Heading{"λ versus outer roll (Figure 4)"});
  s.blocks.push_back(doc::Paragraph{
      {text("Measured from each variant's accept decisions in double; the derivation (oracle) "
            "for approx_dp is acos((TOL12 − δ²(g − 1)/2)/(1 + δ²(g + 1)/2))/interval with g the "
            "squared length of the boresight's first two components after the outer roll: cos² "
            "for −Y, sin² for −Z. At g = 1 it is eq. (5), so the worst case over attitudes is "
            "the memo's; at g = 0 the test is δ²/4 stricter than λ_ideal.")}});
  // Eight columns, pairs of one quantity joined by " / ", so that the table fits a 1000-px
  // page without scrolling and without breaking a number (issue 22, item 4).
  const auto pair = [](double a, double b) {
    return cell(format_number(a, 9) + " / " + format_number(b, 9));
  };
  doc::Table t{{"Variant", "Tracker", "λ at 0° / 90° (deg/s)", "Worst (deg/s), at outer roll",
                "Mean (deg/s)", "Derived worst / mean (deg/s)", "Max deviation", "Check"},
               {}};
  for (const auto& l : sys.lambdas)
    t.rows.push_back({cell(l.variant), cell(l.tracker), pair(l.at0_deg_s, l.at90_deg_s),
                      cell(format_number(l.worst_deg_s, 9) + " at " +
                           format_number(l.worst_outer_roll_deg, 4) + "°"),
                      num(l.mean_deg_s, 9), pair(l.derived_worst_deg_s, l.derived_mean_deg_s),
                      num(l.max_rel_dev, 3),
                      !l.checked        ? cell("reported", Tone::muted)
                      : l.within_window ? cell("PASS", Tone::pass)
                                        : cell("FAIL", Tone::fail)});
  s.blocks.push_back(std::move(t));

  s.blocks.push_back(doc::Heading{"Debris acceptance (Figure 5)"});
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "{} trials, seed {}, each run through every variant in every listed arithmetic and "
      "through the ideal test on the same noisy samples; σ = {} arcsec per sample and field "
      "axis, debris rates log-uniform on [{}, {}] deg/s in {} bins, the trials spread evenly "
      "over the bins (a stratified design; assumptions). {} trials lay so close to the limit "
      "that the ideal test was decided at 40 digits. The 50 % rate is read on cells {} times "
      "finer than the bins (a quadratic in log rate fitted where the curve falls from about "
      "0.8 to 0.2), so it does not move with the bin count; ± is its standard error. "
      "Fractions are percentages of all debris, with the stratified design's 95 % interval; (W) "
      "marks the "
      "pooled Wilson interval, used where fewer than 10 trials count.",
      sys.trials, sys.seed, format_number(sys.sigma_arcsec, 4),
      format_number(sys.rate_min_deg_s, 4), format_number(sys.rate_max_deg_s, 4), sys.rate_bins,
      sys.near_limit, sys.counts.bins > 0 ? sys.counts.trials.size() / sys.counts.bins : 1))}});
  doc::Table a{
      {"Variant", "Arithmetic", "50 % rate (deg/s)", "Ratio to ideal", "Debris accepted [95 %]",
       "Accepted, ideal rejects [95 %]", "Rejected, ideal accepts [95 %]", "Rests on"},
      {}};
  for (const auto& c : sys.acceptance) {
    const bool ideal = c.variant == "ideal";
    a.rows.push_back(
        {cell(c.variant), cell(c.arithmetic),
         c.rate50_deg_s > 0 ? cell(with_se(c.rate50_deg_s, c.rate50_se_deg_s))
                            : cell("no crossing", Tone::muted),
         ideal ? cell("1", Tone::muted) : cell(with_se(c.ratio_to_ideal, c.ratio_se)),
         cell(fraction(c.debris_fraction, c.debris_lo, c.debris_hi, c.debris_stratified)),
         ideal ? cell("—", Tone::muted)
               : cell(fraction(c.excess_fraction, c.excess_lo, c.excess_hi, c.excess_stratified)),
         ideal ? cell("—", Tone::muted)
         : c.interrupted_trials == 0
             ? cell(fraction(c.missed_fraction, c.missed_lo, c.missed_hi, c.missed_stratified))
             : cell(fraction(c.missed_fraction, c.missed_lo, c.missed_hi, c.missed_stratified) +
                        fmt::format(" ({} trials interrupted)", c.interrupted_trials),
                    Tone::fail),
         cell(doc::join_ids(c.rests_on))});
  }
  s.blocks.push_back(std::move(a));
  return s;
}

}  // namespace dpcheck::reports
