#include "narrative/findings.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>
#include <string_view>

#include "narrative/assumptions.hpp"
#include "narrative/robustness.hpp"
#include "reports/metric_keys.hpp"
#include "variants/registry.hpp"

namespace dpcheck::narrative {

namespace {

std::optional<double> metric(const reports::RunRecord& r, const std::string& k) {
  const auto it = r.metrics.find(k);
  if (it == r.metrics.end()) return std::nullopt;
  return it->second;
}

const reports::PropertyRun* first_failure(const reports::RunRecord& r, const std::string& property,
                                          const std::string& variant) {
  for (const auto& p : r.properties)
    if (p.property_id == property && p.variant == variant && p.status == "failed") return &p;
  return nullptr;
}

/// The degradation as the flight computer would have computed it, when measured.
std::string flight_degradation(const reports::RunRecord& r, const MemoVariants& n) {
  std::string out;
  for (const char* s : {"hfp32", "hfp64"}) {
    const auto g = metric(r, reports::metric_key::lambda_excess(n.approx, s, "guard-digit"));
    const auto w = metric(r, reports::metric_key::lambda_excess(n.approx, s, "wide"));
    if (!g || !w) continue;
    out += fmt::format("{}{} {:.3f} % (guard digit) / {:.3f} % (wide add)", out.empty() ? "" : ", ",
                       s, *g * 100, *w * 100);
  }
  if (out.empty()) return out;
  return " In the AP-101's own arithmetic (hexadecimal, truncating; delta = 0.002, STS-1) the "
         "degradation is " +
         out + ".";
}

}  // namespace

std::vector<reports::Finding> write_findings(const reports::RunRecord& r) {
  return write_findings(r, memo_variants(variants::registry()));
}

std::vector<reports::Finding> write_findings(const reports::RunRecord& r, const MemoVariants& n) {
  std::vector<reports::Finding> out;
  const auto ideal = metric(r, reports::metric_key::memo("lambda_ideal_deg_s"));

  // Memo conclusion: the approximation makes the LOS rate test less sensitive.
  if (const auto lam = metric(r, reports::metric_key::lambda(n.approx, "double")); lam && ideal) {
    const double excess = *metric(r, reports::metric_key::lambda_excess(n.approx, "double"));
    out.push_back(
        {"M-1", "The small-angle DP matrix degrades the LOS rate test",
         fmt::format(
             "Measured from {approx}'s own accept decisions (worst case U3 = V3 = 0, double), the "
             "test accepts LOS rates up to {:.6g} deg/s against lambda_ideal = {:.6g} deg/s: "
             "{:.3f} % "
             "greater. The memo reports 0.065 deg/s and 59%; the oracle's eq. (5) gives {:.6g} "
             "deg/s.{}",
             *lam, *ideal, excess * 100,
             metric(r, reports::metric_key::memo("lambda_approx_deg_s")).value_or(0),
             flight_degradation(r, n), fmt::arg("approx", n.approx)),
         true});
  }
  if (const auto* p = first_failure(r, "P-COS-LE-1", n.approx)) {
    out.push_back({"M-2", n.approx + " computes LOS cosines greater than one",
                   fmt::format("The property suite found and shrank an end-point pair whose "
                               "computed cosine exceeds 1 "
                               "({}): {}. This is the anomaly that started the memo (section 1.0).",
                               p->scalar, p->counterexample),
                   true});
  }
  // Memo recommendation: the three fixes restore the sensitivity.
  {
    std::string text;
    bool all = true;
    for (const std::string& v : n.fixes()) {
      const auto ex = metric(r, reports::metric_key::lambda_excess(v, "double"));
      if (!ex) continue;
      text +=
          fmt::format("{}{}: lambda/lambda_ideal - 1 = {:+.3g}", text.empty() ? "" : "; ", v, *ex);
      for (const auto& q : r.requirements)
        if (q.requirement_id == "R-LOS-SENS" && q.variant == v &&
            q.verdict != reports::RequirementResult::Verdict::pass)
          all = false;
    }
    // What the same fixes do in the AP-101's arithmetic, from the plan verdicts: the finding
    // must not read as "works everywhere" beside a plan table that says otherwise.
    std::string flight;
    for (const std::string& v : n.fixes()) {
      std::string failed, passed;
      for (const auto& pv : r.plans.verdicts) {
        if (pv.variant != v) continue;
        if (pv.passed)
          passed += (passed.empty() ? "" : ", ") + pv.plan;
        else
          failed += fmt::format("{}{} ({})", failed.empty() ? "" : ", ", pv.plan,
                                fmt::join(pv.failing, ", "));
      }
      if (failed.empty() && passed.empty()) continue;
      flight += fmt::format(
          "{}{} {}", flight.empty() ? "" : "; ", v,
          failed.empty() ? "passes every plan (" + passed + ")"
                         : "fails in " + failed + (passed.empty() ? "" : ", passes in " + passed));
    }
    if (!text.empty())
      out.push_back({"M-3",
                     "In IEEE arithmetic the three proposed fixes keep the ideal sensitivity",
                     "Measured in double at the configured delta: " + text + ". " +
                         (all ? "Each meets R-LOS-SENS in float, double, long double, mp50 and "
                                "its own plan."
                              : "At least one does not meet R-LOS-SENS: see the traceability "
                                "matrix.") +
                         (flight.empty() ? ""
                                         : " Judged in the AP-101's arithmetic plans (the "
                                           "summary's first table): " +
                                               flight + "."),
                     all});
  }
  // Finding F-1: eq. (1) is not the worst case.
  if (const auto eq1 = metric(r, reports::metric_key::memo("eps_direction_max_arcsec")),
      sphere = metric(r, reports::metric_key::memo("eps_direction_sphere_max_arcsec")),
      sphere_rad = metric(r, reports::metric_key::memo("eps_direction_sphere_max_rad"));
      eq1 && sphere && sphere_rad) {
    const auto* p = first_failure(r, "P-DIR-EQ1", n.approx);
    out.push_back(
        {"F-1", "The direction error is not greatest for V3 = 0",
         fmt::format(
             "The memo (section 2.1) bounds the direction error by eq. (1), its value for "
             "V3 = 0: {:.4g} "
             "arcsec at delta = 0.002 rad. Out of that plane the small-angle matrix also "
             "tilts the vector "
             "(x-y stretched by sqrt(1 + delta^2), z not): the true maximum, near 45 deg "
             "elevation, is "
             "{:.4g} arcsec ({:.1e} rad, about delta^2/4), {:.0f} times eq. (1){}. It remains far "
             "below the STS-1 "
             "alignment accuracy "
             "of 68 arcsec (1 sigma per axis), so the memo's conclusion that alignment is "
             "not degraded "
             "stands; its bound does not.",
             *eq1, *sphere, *sphere_rad, *sphere / *eq1,
             p ? "; property P-DIR-EQ1 counterexample: " + p->counterexample : ""),
         false});
  }
  // Finding F-2: U3 = V3 = 0 is not the worst case of the LOS rate test either.
  if (const auto excess = metric(r, reports::metric_key::kEq3StraddleExcess); excess) {
    const auto* p = first_failure(r, "P-LOS-ERR-EQ3", n.approx);
    const auto* q = first_failure(r, "P-DECIDE-EQ5", n.approx);
    out.push_back(
        {"F-2", "The LOS rate test error is not greatest for U3 = V3 = 0",
         fmt::format(
             "The memo (section 2.2) takes U3 = V3 = 0 as the worst case of P - P_ideal = delta^2 "
             "(U1 V1 + U2 V2). End points mirrored across the x-y plane (V3 = -U3) make U1 V1 + U2 "
             "V2 "
             "larger than U.V: run on {approx}, the memo's own construction of eq. (3) reads "
             "angles "
             "up to {:.4g} relative beyond eq. (3) as zero{}{}. The excess is of order delta^2/4 "
             "relative, far too small to change the 59% degradation.",
             *excess, p ? "; P-LOS-ERR-EQ3 counterexample: " + p->counterexample : "",
             q ? "; " + n.approx + " also accepts a mirrored pair beyond eq. (5) (P-DECIDE-EQ5: " +
                     q->counterexample + ")"
               : "",
             fmt::arg("approx", n.approx)),
         false});
  }
  // Not in the memo: the cross-product test with the small-angle matrix.
  if (const auto ex = metric(r, reports::metric_key::lambda_excess(n.cross, "double")); ex) {
    out.push_back(
        {"F-3", "The cross-product test is slightly stricter than ideal, not exactly ideal",
         fmt::format("With the small-angle matrix |U x V| is stretched by (1 + delta^2), "
                     "so the cross-product "
                     "test accepts up to asin(sin(acos TOL12)/(1 + delta^2)): measured "
                     "lambda/lambda_ideal - 1 = "
                     "{:.2e} in double (oracle: {:.6g} deg/s). The memo's 'not degraded' "
                     "holds on the safe side.",
                     *ex, metric(r, reports::metric_key::memo("lambda_cross_deg_s")).value_or(0)),
         true});
  }
  // The memo's "inherently inaccurate" inner product, in the AP-101's short format.
  if (const auto he =
          metric(r, reports::metric_key::lambda_excess(n.exact, "hfp32", "guard-digit")),
      hw = metric(r, reports::metric_key::lambda_excess(n.exact, "hfp32", "wide")),
      hc = metric(r, reports::metric_key::lambda_excess(n.cross, "hfp32", "guard-digit")),
      fe = metric(r, reports::metric_key::lambda_excess(n.exact, "float")),
      fc = metric(r, reports::metric_key::lambda_excess(n.cross, "float"));
      he && hw && hc && fe && fc) {
    out.push_back(
        {"F-4",
         "In the flight computer's short format the inner-product test is coarse; the "
         "cross product is not",
         fmt::format("In the AP-101's hexadecimal short format (hfp32, truncating), {exact}'s "
                     "measured lambda deviates from lambda_ideal by {:+.3g} % with one guard "
                     "digit ({:+.3g} % with the wide add), {cross}'s by {:+.3g} %. Near TOL12 "
                     "one step of the short format (2^-24) in cos rho moves the limit angle by "
                     "{:.3g} % of lambda. IEEE float, which rounds, gives {:+.3g} % and {:+.3g} %. "
                     "Agrees with the memo's words on the two tests (sec. 2.2: \"the present "
                     "inner product algorithm is inherently inaccurate\"; \"The cross product "
                     "algorithm has proved to be very accurate\"); not with its dashed curve, "
                     "\"the LOS rate sensitivity that could be obtained by using the exact DP "
                     "matrix\", which is lambda_ideal: {exact} misses it by the deviation above.",
                     *he * 100, *hw * 100, *hc * 100, r.flight.cosine_step_fraction * 100,
                     *fe * 100, *fc * 100, fmt::arg("exact", n.exact), fmt::arg("cross", n.cross)),
         true});
  }
  // A memo fix that does not restore λ in the flight computer's own arithmetic: its λ
  // exceeds λ_ideal by more than one step of the short format's cosine near TOL12 (the
  // finest difference the inner-product test can make there).
  {
    std::string text;
    std::vector<std::string> named;
    bool unitized = false;
    const double step = r.flight.cosine_step_fraction;
    for (const std::string& v : n.fixes()) {
      const auto g = metric(r, reports::metric_key::lambda_excess(v, "hfp32", "guard-digit"));
      const auto w = metric(r, reports::metric_key::lambda_excess(v, "hfp32", "wide"));
      if (!g || !w || step <= 0 || std::max(*g, *w) <= step) continue;
      unitized = unitized || v == n.unitized;
      named.emplace_back(v);
      text += fmt::format(
          "{}{} accepts LOS rates {:+.2f} % (guard digit) / {:+.2f} % (wide add) "
          "beyond lambda_ideal",
          text.empty() ? "" : "; ", v, *g * 100, *w * 100);
    }
    const auto ud = metric(r, reports::metric_key::lambda_excess(n.unitized, "double"));
    const auto ig =
        metric(r, reports::metric_key::lambda_excess(n.unitized, "hfp32", "guard-digit", true));
    const auto iw =
        metric(r, reports::metric_key::lambda_excess(n.unitized, "hfp32", "wide", true));
    std::string why;
    if (unitized && ud && ig && iw)
      why = fmt::format(
          " This rests on the HAL/S run-time routines as coded (flight/halsrt.hpp; assumptions "
          "RT-SQRT, RT-UNIT): UNIT is VV10S3, and its SQRT adds one unit of the last digit "
          "before the last Newton pass, so in effect it rounds (X'41100004' gives X'41100002', "
          "where the exact root truncated is X'41100001'). With the idealized square root, the "
          "exact root truncated, and UNIT as V/sqrt(V.V), {unitized} accepts {:+.3g} % "
          "(guard digit) / {:+.3g} % (wide add): unitized lengths sit near 1 + delta^2/2, just "
          "above 1, where the short format's spacing is 2^-20 (16 times its spacing below 1), "
          "and truncating r.r and its root leaves the end points longer than 1 by up to about "
          "2^-19, the order of the stretch that unitizing was to remove (delta^2 = 4e-6 against "
          "1 - TOL12 = 2.6e-6). In double the same code deviates by {:+.3g} %.",
          *ig * 100, *iw * 100, *ud * 100, fmt::arg("unitized", n.unitized));
    // Its claim of each number: lambda beyond one step of the cosine above lambda_ideal.
    const Robustness f6_robust =
        robustness(r.sensitivity, "lambda_excess", "hfp32", named,
                   [&](const reports::SensitivityCell& c) { return c.measured && c.value > step; });
    if (!text.empty())
      out.push_back(
          {"F-6", "In the AP-101's short format a memo fix does not restore the sensitivity",
           fmt::format(
               "{}Measured from the variants' own decisions in hfp32 (System/360 hexadecimal, "
               "truncating; delta = 0.002, STS-1): {}, more than one step of the short format's "
               "cosine near TOL12 ({:.3g} % of lambda).{}",
               f6_robust.only_if.empty() ? "" : f6_robust.only_if + " ", text, step * 100,
               why + (f6_robust.every.empty() ? "" : " " + f6_robust.every)),
           false});
  }
  // Unitizing restores lengths, not directions.
  if (const auto ue =
          metric(r, reports::metric_key::accuracy(n.unitized, "double", "max_err_arcsec")),
      ee = metric(r, reports::metric_key::accuracy(n.exact, "double", "max_err_arcsec"));
      ue && ee) {
    out.push_back(
        {"F-5", "Unitized end points still carry the small-angle matrix's direction distortion",
         fmt::format(
             "In double, {unitized}' inferred LOS angle is off by up to {:.3g} arcsec "
             "against "
             "the oracle, {exact}'s by {:.3g} arcsec: the small-angle matrix is not a rotation, "
             "and "
             "unitizing corrects only the lengths. The distortion is of order delta^2 relative and "
             "vanishes in the memo's U3 = V3 = 0 geometry, where lambda is measured.",
             *ue, *ee, fmt::arg("unitized", n.unitized), fmt::arg("exact", n.exact)),
         true});
  }
  // Through the four-gimbal chain in the short format, a test that decides as the ideal test
  // in double may reject real star passes: its 50 % rate below the ideal test's by more than
  // four standard errors of the ratio (issue 19, item 5). Read from the debris Monte Carlo's
  // curve in the plan SCALAR (LOS test and TNB_CL in hfp32: the production plan, A-PLAN), and
  // beside it the plan MIXED (TNB_CL formed in DOUBLE) when the run judged it.
  {
    constexpr std::string_view kShort = "SCALAR", kMixed = "MIXED";
    std::string text;
    std::vector<std::string> named;
    const auto& acc = r.system.acceptance;
    auto find = [&](const std::string& v, std::string_view a) -> const reports::SystemAcceptance* {
      for (const auto& c : acc)
        if (c.variant == v && c.arithmetic == a) return &c;
      return nullptr;
    };
    for (const auto& c : acc) {
      if (c.arithmetic != kShort || c.ratio_se <= 0 || c.rate50_deg_s <= 0) continue;
      const reports::SystemAcceptance* d = find(c.variant, "double");
      // Only a test that is a fix in double: its double decisions are the ideal test's on all
      // but a few in 10^5 trials.
      if (!d || d->excess_fraction + d->missed_fraction > 1e-5) continue;
      if (c.ratio_to_ideal >= 1 - 4 * c.ratio_se) continue;
      named.push_back(c.variant);
      text += fmt::format(
          "{}{} in SCALAR (hfp32) has its 50 % rate at {:.4g} deg/s, {:.3f} × the ideal test's "
          "(± {:.2g}), and rejects {:.3g} % of all debris that the ideal test accepts [{:.3g}, "
          "{:.3g}] %",
          text.empty() ? "" : "; ", c.variant, c.rate50_deg_s, c.ratio_to_ideal, c.ratio_se,
          c.missed_fraction * 100, c.missed_lo * 100, c.missed_hi * 100);
      if (const reports::SystemAcceptance* m = find(c.variant, kMixed); m && m->ratio_se > 0)
        text += fmt::format(
            " (with TNB_CL formed in DOUBLE, the plan MIXED: {:.3f} ± {:.2g}, "
            "{:.3g} %)",
            m->ratio_to_ideal, m->ratio_se, m->missed_fraction * 100);
    }
    // Its claim of each number: the 50 % rate more than four standard errors below the ideal's.
    const Robustness f7_robust =
        robustness(r.sensitivity, "ratio", kShort, named, [](const reports::SensitivityCell& c) {
          return c.measured && c.se > 0 && c.value < 1 - 4 * c.se;
        });
    if (!text.empty())
      out.push_back(
          {"F-7", "Through TNB_CL in the short format a fix rejects real star passes",
           fmt::format(
               "{}Debris Monte Carlo through the four-gimbal chain ({} trials): {}, while in "
               "double it "
               "decides as the ideal test. The short format's truncation in the chain shortens "
               "the end points, so the inner product falls below TOL12 for passes slower than "
               "lambda_ideal. The memo says each of its fixes restores the ideal sensitivity "
               "(\"the LOS rate sensitivity that could be obtained by using the exact DP matrix "
               "or by unitizing the end-point measurement vectors\"); in this arithmetic the "
               "ones named here do not.{}",
               f7_robust.only_if.empty() ? "" : f7_robust.only_if + " ", r.system.trials, text,
               f7_robust.every.empty() ? "" : " " + f7_robust.every),
           false,
           ids({assumption::chain_precision, assumption::los_precision, assumption::add,
                assumption::constants, assumption::routines, assumption::noise, assumption::debris,
                assumption::trackers, assumption::chain})});
  }
  // Any property a production variant failed that it was expected to pass.
  for (const auto& p : r.properties)
    if (!p.as_expected && p.expectation == "holds")
      out.push_back(
          {"U-" + p.property_id + "-" + p.variant + "-" + p.scalar, "Unexpected property failure",
           fmt::format("{} failed for {} in {}: {} (counterexample {}; replay: {})", p.property_id,
                       p.variant, p.scalar, p.message, p.counterexample, p.replay),
           false});
  // What each finding rests on beyond the memo and the oracle: the flight-arithmetic ones on
  // the emulation's assumptions (register under Assumptions); the others are computed in
  // IEEE arithmetic and the oracle only.
  namespace a = assumption;
  for (auto& f : out) {
    if (f.id == "M-1")  // its last sentence gives the degradation in hfp32 and hfp64
      f.rests_on = ids({a::add, a::constants, a::routines, a::los_precision});
    else if (f.id == "F-4")
      f.rests_on = ids({a::add, a::constants, a::routines, a::cross, a::abval, a::los_precision});
    else if (f.id == "F-6")
      f.rests_on = ids({a::add, a::sqrt, a::unit, a::constants, a::routines, a::los_precision});
  }
  return out;
}

}  // namespace dpcheck::narrative
