// Accept/reject decisions of the LOS rate test (memo 2.2) on 21-sample passes. The variant
// decides on its own two samples (first_sample/last_sample); the truth is the ideal test on
// the true end points U = sample 1 and V = sample 21: accept iff ρ̄ < acos(TOL12), with
// TOL12 as the variant holds it (rounded into its scalar type).
//
// A decision is judged only outside a margin around the limit, derived per case from the
// variant's rounding budget and, for the memo's fixes, from what the fix changes by design:
//   cosine tests: judged iff |cos ρ̄ − TOL12| > A + e;
//   sine tests:   judged iff ρ̄ ≥ π/2 (the test must reject) or |sin ρ̄ − sin(acos TOL12)| > A + e.
// Inside the margin either answer is right and the case is discarded.
//
// F-2 (see props_los_error.cpp) for eq. (5): mirrored pairs (V3 = −U3) have the largest
// U1V1 + U2V2 for their angle, (1 + cos ρ̄)/2, so approx_dp accepts up to
// acos((TOL12 − δ²/2)/(1 + δ²/2)), beyond eq. (5)'s acos(TOL12/(1 + δ²)) by ≈ δ²/4 relative.
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/next.hpp>
#include <cmath>

#include "properties/generators.hpp"
#include "properties/pass_inputs.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::Weights decision_weights() {
  gen::Weights w;
  w.separation = {1, 3, 8, 5, 1, 1, 1};
  w.orientation = {3, 3, 1, 5};
  w.delta = {5, 1, 4};
  return w;
}

// The rule is checked where the test is used: ties at close-pair cosines near 1 and at the
// domain's edge (the largest lambda a mission may configure), with a few wide and
// antiparallel pairs whose limits fall outside the domain and are reported as information.
gen::Weights rule_weights() {
  gen::Weights w = decision_weights();
  w.separation = {1, 4, 6, 3, 1, 1, 2, 4};
  return w;
}

gen::Weights eq5_weights() {
  gen::Weights w;
  w.separation = {1, 2, 4, 10, 1, 1, 1};
  w.orientation = {4, 6, 1, 3};
  w.delta = {7, 1, 2};
  return w;
}

struct Margin {
  Hi design;    ///< A: what the variant's exact arithmetic may differ from the ideal by
  Hi rounding;  ///< e: the rounding of the compared quantity
};

/// Margin for a cosine test, in the cosine.
template <class T>
Margin cosine_margin(Design design, const truth::PairTruth& pt) {
  const Hi ad = abs(pt.delta), nn = pt.nu * pt.nv;
  const Hi lengths = abs(nn - 1);  // the inputs are unit only to their rounding
  // exact_dp: a rotation keeps U·V = |U||V| cos ρ̄; e = lengths + the dot budget.
  const Hi exact = lengths + budget::exact_dot<T>(ad) * nn;
  // unitized_endpoints: cos ψ, ψ = angle(ΔU, ΔV). x ↦ Ax/|Ax| has Lipschitz constant
  // ≤ σmax/σmin = k = sqrt(1 + δ²) on the sphere, both ways, so |ψ − ρ̄| ≤ (k − 1)k ρ̄ ≤
  // d = (δ²/2)(1 + δ²/2) ρ̄ and |cos ψ − cos ρ̄| ≤ d·min(1, ρ̄ + d). Lengths do not matter.
  const Hi d = pt.d2 / 2 * (1 + pt.d2 / 2) * pt.theta;
  const Hi unit_design = d * (pt.theta + d < 1 ? pt.theta + d : Hi(1));
  const Hi unit = budget::unitized_dot<T>(ad);
  if (design == Design::exact_dp) return {Hi(0), exact};
  if (design == Design::unitized_endpoints) return {unit_design, unit};
  // approx_dp is held to rounding only: its δ² stretch is what P-DECIDE-ORACLE exposes.
  if (design == Design::approx_dp)
    return {Hi(0), lengths + budget::small_angle_dot<T>(ad) * nn * (1 + pt.d2)};
  return {unit_design, exact > unit ? exact : unit};
}

/// Margin for a sine test, in the sine.
template <class T>
Margin sine_margin(const truth::PairTruth& pt) {
  const Hi ad = abs(pt.delta), nn = pt.nu * pt.nv, k2 = 1 + pt.d2;
  // |ΔU×ΔV| ∈ [k, k²]·|U||V|·sin ρ̄: off sin ρ̄ by ≤ (δ² + |nn − 1|(1 + δ²))·sin ρ̄.
  const Hi design = (pt.d2 + abs(nn - 1) * k2) * pt.sin_theta;
  const Hi top = k2 * nn * pt.sin_theta;
  const Hi computed = budget::cross_abs<T>(ad) * k2 * nn +
                      budget::cross_rel<T>(ad) * (top + budget::cross_abs<T>(ad) * k2 * nn);
  // sin_tol = sqrt((1 − t)(1 + t)) in Mp (one product, one root), rounded once into T.
  const Hi limit =
      (budget::u<T>() + budget::sq<variants::Mp>() + 3 * budget::u<variants::Mp>()) * pt.sin_tol;
  return {design, computed + limit};
}

std::string decision(bool accepted) { return accepted ? "accepts" : "rejects"; }

template <class T>
Verdict check_oracle(const Entry& e, const PassCase& c) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const auto in = inputs_for<T>(e, c);
  const auto& o = e.ops<T>();
  const auto m = o.dp(in.delta);
  const bool accepted = o.accepts(o.endpoint(m, in.first), o.endpoint(m, in.last), in.th);
  const bool ideal = pt->theta < pt->theta_tol;
  Hi distance, allowance;
  if (e.kind() == variants::LosKind::cosine) {
    const Margin m = cosine_margin<T>(e.design(), *pt);
    distance = abs(pt->cos_theta - pt->t);
    allowance = m.design + m.rounding + truth_error();
  } else if (pt->theta >= boost::math::constants::half_pi<Hi>()) {
    distance = Hi(1);
    allowance = Hi(0);
  } else {
    const Margin m = sine_margin<T>(*pt);
    distance = abs(pt->sin_theta - pt->sin_tol);
    allowance = m.design + m.rounding + truth_error();
  }
  if (distance <= allowance) return Verdict::discard("within the decision margin");
  if (accepted == ideal) return Verdict::ok();
  return Verdict::fail(std::string("variant ") + decision(accepted) + ", ideal test " +
                       decision(ideal) + ": rho_bar = " + s(pt->theta) + " rad, acos(TOL12) = " +
                       s(pt->theta_tol) + " (rate " + s(pt->theta / pt->theta_tol) +
                       " x the limit); distance " + s(distance) + " > margin " + s(allowance));
}

/// approx_dp's decisions against its exact-arithmetic model and eq. (5) (memo_bound) or the
/// true largest accepted angle (F-2).
template <class T>
Verdict check_eq5(const Entry& e, const PassCase& c, bool memo_bound) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const auto in = inputs_for<T>(e, c);
  const auto& o = e.ops<T>();
  const auto m = o.dp(in.delta);
  const bool accepted = o.accepts(o.endpoint(m, in.first), o.endpoint(m, in.last), in.th);
  const Hi nn = pt->nu * pt->nv;
  // P of unit inputs (the memo's expansion) and the computed cosine's distance from it.
  const Hi p = pt->cos_theta + pt->d2 * pt->xy / nn;
  const Hi err = abs(nn - 1) * abs(p) +
                 budget::small_angle_dot<T>(abs(pt->delta)) * nn * (1 + pt->d2) + truth_error();
  const std::string where =
      " (rho_bar = " + s(pt->theta) + " rad = " + s(pt->theta / pt->theta_eq5) +
      " x eq. (5)'s angle; U3 = " + s(Hi(c.u[2])) + ", V3 = " + s(Hi(c.v[2])) + ")";
  // (c) The decision is P > TOL12, P = U·V + δ²(U1V1 + U2V2), beyond rounding.
  if (accepted && p <= pt->t - err)
    return Verdict::fail("accepts with P = " + s(p) + " below TOL12 - e = " + s(pt->t - err) +
                         where);
  if (!accepted && p >= pt->t + err)
    return Verdict::fail("rejects with P = " + s(p) + " above TOL12 + e = " + s(pt->t + err) +
                         where);
  // (a) No further: the largest P at angle ρ̄ is (1 + δ²) cos ρ̄ (memo) or
  // cos ρ̄ + δ²(1 + cos ρ̄)/2 (mirrored pairs, F-2).
  const Hi ceiling =
      memo_bound ? (1 + pt->d2) * pt->cos_theta : pt->cos_theta + pt->d2 * (1 + pt->cos_theta) / 2;
  if (accepted && ceiling <= pt->t - err)
    return Verdict::fail(std::string("accepts beyond ") +
                         (memo_bound ? "eq. (5)" : "the mirrored-pair limit") +
                         ": the ceiling of P at this angle, " + s(ceiling) +
                         ", is below TOL12 - e = " + s(pt->t - err) + where);
  // (b) Up to eq. (5): in the V3 = 0 plane P = (1 + δ²) cos ρ̄ exactly, so the limit is reached.
  if (c.u[2] == 0 && c.v[2] == 0 && !accepted && (1 + pt->d2) * pt->cos_theta >= pt->t + err)
    return Verdict::fail("rejects an in-plane pair inside eq. (5)" + where);
  return Verdict::ok();
}

/// The accept rule itself, on the variant's own computed LOS value x, judged by its
/// engineering effect: a cosine test must accept whenever the limit lies below x by more
/// than the rounding margin e of the compared quantity (the same e P-DECIDE-ORACLE derives
/// for the role: cosine_margin/sine_margin's rounding), and reject whenever it lies above x
/// by more than e; a sine test the other way round (and U.V > 0). Two correct evaluations
/// of U.V differ by up to that much, so how a rewrite decides a limit within e of its own
/// value (a tie broken with >= rather than >, a limit a few units off) is no defect: it is
/// not judged (issue 20, item 6). The two limits are placed just outside e, where the
/// generated pairs of P-DECIDE-ORACLE rarely fall.
///
/// Each of the two substituted limits is a TOL12 (or its sine) a mission would have to
/// configure; it gates only if it lies in the operating domain. A limit of 0 or -0.995 (a
/// pair 90 deg or 180 deg apart) is no LOS rate test anyone runs, and a rewrite exact for
/// every limit in the domain, say 1 - U.V < 1 - TOL12 (exact by Sterbenz for TOL12 >= 1/2),
/// is correct: such limits are still checked and reported, as information.
template <class T>
Verdict check_rule(const Entry& e, const PassCase& c, const Domain& d) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const auto in = inputs_for<T>(e, c);
  const auto& o = e.ops<T>();
  const auto m = o.dp(in.delta);
  const auto a = o.endpoint(m, in.first), b = o.endpoint(m, in.last);
  const T x = o.los_value(a, b);
  using std::isfinite;
  if (!isfinite(x)) return Verdict::discard("LOS value not finite");
  const bool cosine = e.kind() == variants::LosKind::cosine;
  // The sine test also needs U.V > 0: judged only on pairs well inside the hemisphere.
  if (!cosine && pt->theta > 1) return Verdict::discard("rho_bar > 1 rad: U.V > 0 not certain");
  const Hi margin =
      (cosine ? cosine_margin<T>(e.design(), *pt).rounding : sine_margin<T>(*pt).rounding) +
      truth_error();
  // x -/+ the margin, rounded in T and stepped outward until strictly beyond it.
  const T guess = static_cast<T>(static_cast<double>(margin) * 1.0625);
  const Hi wx = truth::widen(x);
  T below = x - guess, above = x + guess;
  while (!(wx - truth::widen(below) > margin)) below = step_down(below);
  while (!(truth::widen(above) - wx > margin)) above = step_up(above);
  // Cosine: accept with the limit below x, reject above; sine: accept above, reject below.
  const T acc_limit = cosine ? below : above, rej_limit = cosine ? above : below;
  variants::Thresholds<T> acc = in.th, rej = in.th;
  (cosine ? acc.tol12 : acc.sin_tol) = acc_limit;
  (cosine ? rej.tol12 : rej.sin_tol) = rej_limit;
  const bool acc_in = cosine ? d.tol12_in(acc_limit) : d.sin_tol_in(acc_limit);
  const bool rej_in = cosine ? d.tol12_in(rej_limit) : d.sin_tol_in(rej_limit);
  const std::string value = truth::str(wx, 20), by = " by more than the margin " + s(margin);
  const bool acc_fails = !o.accepts(a, b, acc);
  const bool rej_fails = o.accepts(a, b, rej);
  const std::string acc_msg = "rejects with the limit " + truth::str(truth::widen(acc_limit), 20) +
                              " on the accepting side of its own LOS value " + value + by;
  const std::string rej_msg = "accepts with the limit " + truth::str(truth::widen(rej_limit), 20) +
                              " on the rejecting side of its own LOS value " + value + by;
  if (acc_fails && acc_in) return Verdict::fail(acc_msg);
  if (rej_fails && rej_in) return Verdict::fail(rej_msg);
  Verdict v = Verdict::ok();
  if (acc_fails || rej_fails)
    v = Verdict::fail((acc_fails ? acc_msg : rej_msg) + "; that limit lies outside the domain (" +
                      d.text + ")");
  // Inside when no limit broke the rule and at least one was judged there.
  v.outside = acc_fails || rej_fails || !(acc_in || rej_in);
  return v;
}

}  // namespace

void add_decision_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-DECIDE-ORACLE", "away from the limit every fixed variant decides as the ideal test",
      "with the exact matrix, unitized end points or the cross product the LOS rate test accepts "
      "exactly the passes the ideal test accepts (rate below lambda_ideal), away from the limit "
      "by a derived margin; approx_dp does not (expected: it accepts debris, the anomaly)",
      "memo 2.2 (Figure 3, dashed lines: exact matrix or unitized end points restore "
      "lambda_ideal; bottom curve: cross product), 3.0",
      "21-sample passes; the variant uses its own first/last samples (slerp on the great "
      "circle, rounded into T); pairs straddling acos(TOL12) and eq. (5)'s angle (offsets "
      "10^-0.5..10^-12), near-parallel, antiparallel, wide; every orientation; TOL12 from "
      "lambda_ideal in [0.005, 0.5] deg/s over 3.2 s; every role",
      "judged iff |cos rho_bar - TOL12| > A + e (cosine tests) or |sin rho_bar - sin acos TOL12| "
      "> A + e (sine tests; rho_bar >= pi/2 always judged). exact_dp: A = 0, e = ||U||V| - 1| + "
      "(2(lib + (2 + |delta|)u) + 3u)|U||V|; unitized: A = d min(1, rho_bar + d), d = "
      "(delta^2/2)(1 + delta^2/2) rho_bar (Lipschitz bound of the unitized map), e = 2(2.5u + "
      "sq) + 2(2 + |delta|)u + 3u; cross: A = (delta^2 + ||U||V| - 1|(1 + delta^2)) sin rho_bar, "
      "e = cross budget + (u + Mp's) sin_tol; approx_dp: A = 0, e its dot budget; all x (1 + 32u)",
      kEveryScalar, [](const Entry&) { return true; },
      [](const Entry& e) {
        return e.design() == Design::approx_dp ? Expectation::anomaly_expected : Expectation::holds;
      },
      [] { return gen::pass_case(decision_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_oracle<decltype(t)>(e, c);
      })});
  // In hfp32 the allowance is wider than the effect sought (see unresolved_why).
  out.back().unresolved_in = {Scalar::h32};
  out.back().unresolved_why =
      "hfp32: the decision margin derived for truncation (several u = 1.0e-6 in the "
      "cosine) exceeds the cosine stretch delta^2 = 4e-6 that makes approx_dp decide "
      "differently, so its anomaly is not resolved there";
  out.push_back(PropertyDef{
      "P-DECIDE-RULE",
      "the LOS test accepts iff its computed value is past the limit beyond rounding",
      "measurement data are accepted whenever U.V > TOL12 (strict), the cross-product test "
      "whenever |U x V| < sin(acos TOL12) (and U.V > 0): the decision is the comparison of the "
      "test's own LOS value with the limit as held in the scalar type, nothing else, wherever "
      "the limit lies beyond the rounding of that value",
      "memo 2.2 ('Measurement data are accepted whenever U.V > TOL12'); 3.0 (cross product)",
      "21-sample passes of every separation and orientation, the variant's own samples, "
      "weighted to close pairs and to pairs straddling the domain's smallest TOL12 (its largest "
      "lambda); the limit replaced by values of T just beyond the rounding margin either side "
      "of the variant's computed LOS value x; each substituted limit gates only inside the "
      "requirement's "
      "TOL12 domain (outside: reported as information); sine tests on pairs below 1 rad only; "
      "every role",
      "the limit placed just outside x -/+ e, e the rounding margin of the compared quantity "
      "P-DECIDE-ORACLE derives for the role (exact_dp: ||U||V| - 1| + (2(lib + (2 + |delta|)u) "
      "+ 3u)|U||V|; sine tests: the cross budget + (u + Mp's) sin_tol): there the decision "
      "must follow the rule; within e either answer is right (a tie broken by >=, a limit a "
      "few units off: no engineering effect)",
      kEveryScalar, [](const Entry&) { return true; },
      [](const Entry&) { return Expectation::holds; },
      [](const Domain& d) { return gen::pass_case(rule_weights(), d); },
      by_scalar_in([](auto t, const Entry& e, const PassCase& c, const Domain& d) {
        return check_rule<decltype(t)>(e, c, d);
      })});
  const char* eq5_tolerance =
      "e = ||U||V| - 1| |P| + (2(1 + |delta|) + 3)u|U||V|(1 + delta^2)(1 + 32u): the computed "
      "cosine's distance from the exact-arithmetic P of unit inputs (P-LOS-ERR-*); (c) accepted "
      "iff P > TOL12 beyond e; (a) accepted => ceiling(rho_bar) > TOL12 - e; (b) an in-plane "
      "pair with (1 + delta^2) cos rho_bar > TOL12 + e is accepted";
  out.push_back(PropertyDef{
      "P-DECIDE-EQ5",
      "approx_dp accepts rates up to eq. (5) and no further",
      "approx_dp accepts P = U.V + delta^2(U1V1 + U2V2) > TOL12; the error in P is greatest for "
      "U3 = V3 = 0, so it accepts angles up to eq. (5)'s acos[TOL12/(1 + delta^2)] and none "
      "beyond (finding F-2: mirrored pairs are accepted up to acos[(TOL12 - delta^2/2)/(1 + "
      "delta^2/2)], ~delta^2/4 relative further)",
      "memo 2.2, eqs. (2), (5), Figure 3",
      "21-sample passes weighted to pairs straddling eq. (5)'s angle and to mirrored and "
      "in-plane pairs; delta mostly +-0.002. Float is left out: its rounding margin (~1e-6 in the "
      "cosine) hides the ~1e-11 excess of F-2, so there only P-DECIDE-MAX is checked",
      eq5_tolerance,
      {Scalar::f64, Scalar::f80, Scalar::mp},
      [](const Entry& e) { return e.design() == Design::approx_dp; },
      [](const Entry&) { return Expectation::finding; },
      [] { return gen::pass_case(eq5_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_eq5<decltype(t)>(e, c, true);
      })});
  out.push_back(PropertyDef{
      "P-DECIDE-MAX",
      "approx_dp accepts up to eq. (5) in the plane and no further than the mirrored-pair limit",
      "corrected eq. (5) (F-2): approx_dp accepts exactly P > TOL12; P <= cos rho_bar + "
      "delta^2 (1 + cos rho_bar)/2, so no rate beyond acos[(TOL12 - delta^2/2)/(1 + delta^2/2)] "
      "/ 3.2 s is accepted; in the V3 = 0 plane eq. (5) is reached",
      "memo 2.2, eqs. (2), (5); derivation in properties/props_los_error.cpp",
      "as P-DECIDE-EQ5, every scalar", eq5_tolerance, kEveryScalar,
      [](const Entry& e) { return e.design() == Design::approx_dp; },
      [](const Entry&) { return Expectation::holds; }, [] { return gen::pass_case(eq5_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_eq5<decltype(t)>(e, c, false);
      })});
}

}  // namespace dpcheck::properties::detail
