// The LOS angle error ε = |ρ − ρ̄| (memo 2.2): ρ the angle the variant infers from its LOS
// value (run_pair: acos or asin, clamped), ρ̄ the true angle between U and V.
//
// Finding F-2 (this file and props_decisions.cpp). The memo's "the error in P will be
// greatest when U3 = V3 = 0" is false. P − P̄ = δ²(U1V1 + U2V2), and for unit U, V at angle
// ρ̄ the largest U1V1 + U2V2 is (1 + cos ρ̄)/2, not cos ρ̄: it is reached by pairs mirrored
// in the x-y plane (V3 = −U3), since U1V1 + U2V2 = cos ρ̄ − U3V3 and −U3V3 ≤ (1 − cos ρ̄)/2.
// So the computed cosine reaches 1 already at ρ̄* with cos ρ̄* = (1 − δ²/2)/(1 + δ²/2), i.e.
// ρ̄* = 2·atan(|δ|/√2), which exceeds eq. (3)'s atan(|δ|·sqrt(2 + δ²)) by ≈ δ³/(2√2)
// (2.8e-9 rad at δ = 0.002). P-LOS-ERR-EQ3 keeps the memo's bound; P-LOS-ERR-MAX the true one.
#include "properties/generators.hpp"
#include "properties/pass_inputs.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::Weights los_weights() {
  gen::Weights w;
  w.separation = {2, 4, 1, 1, 8, 2, 2};
  w.orientation = {3, 6, 1, 3};
  w.delta = {7, 1, 2};
  return w;
}

gen::Weights cross_weights() {
  gen::Weights w;
  w.separation = {2, 6, 4, 2, 2, 0, 0};  // the cross-product test's domain: ρ̄ well below π/2
  w.orientation = {3, 2, 2, 5};
  w.delta = {6, 1, 3};
  return w;
}

template <class T>
Hi inferred_angle(const Entry& e, const VariantInputs<T>& in) {
  return truth::widen(variants::run_pair(e, in.delta, in.first, in.last, in.th).angle);
}

/// approx_dp's LOS error against bound (eq. (3) or the true maximum). The rounding allowance
/// is specific to the case: the computed cosine P̂ is within e of the exact-arithmetic cosine
/// of unit inputs, P = cos ρ̄ + δ²(U1V1 + U2V2)/(|U||V|), so ρ̂ lies in
/// [acos(P + e)(1 − lib), acos(P − e)(1 + lib)] (clamped to [−1, 1]), where
/// e = ||U||V| − 1|·|P| (the inputs' own length error) + small_angle_dot·|U||V|(1 + δ²).
template <class T>
Verdict check_los_approx(const Entry& e, const PassCase& c, bool memo_bound) {
  const auto pt = truth::pair(c);
  const auto dt = truth::delta(c.delta);
  if (!pt->certified) return Verdict::discard(pt->note);
  if (!dt->certified) return Verdict::discard(dt->note);
  const auto in = inputs_for<T>(e, c);
  const Hi rho = inferred_angle<T>(e, in);
  const Hi nn = pt->nu * pt->nv;
  const Hi p = pt->cos_theta + pt->d2 * pt->xy / nn;
  const Hi err = abs(nn - 1) * abs(p) +
                 budget::small_angle_dot<T>(abs(pt->delta)) * nn * (1 + pt->d2) +
                 budget::lib_backward<T>() * (abs(p) + 1);
  const Hi lib = budget::lib<T>();
  const Hi design = acos(clamp1(p));
  const Hi lo = acos(clamp1(p + err)) * (1 - lib), hi = acos(clamp1(p - err)) * (1 + lib);
  const Hi tau = (hi - design > design - lo ? hi - design : design - lo) + truth_error();
  const Hi bound = memo_bound ? dt->eq3 : dt->los_max;
  const Hi error = abs(rho - pt->theta);
  if (error <= bound + tau) return Verdict::ok();
  return Verdict::fail("|rho - rho_bar| = " + s(error) + " rad > " +
                       (memo_bound ? "eq. (3) " : "2 atan(|delta|/sqrt 2) ") + s(bound) +
                       " + rounding " + s(tau) + " (rho = " + s(rho) + ", rho_bar = " +
                       s(pt->theta) + ", U3 = " + s(Hi(c.u[2])) + ", V3 = " + s(Hi(c.v[2])) + ")");
}

/// cross_product's LOS error. With the small-angle form ΔU×ΔV = diag(k, k, k²)(U×V),
/// k = sqrt(1 + δ²), so the exact-arithmetic sine lies in [k, k²]·|U||V|·sin ρ̄: the error
/// is at the δ²ρ̄ level. ρ̂ must lie in [asin(k·nn·s − e)(1 − lib), asin(k²·nn·s + e)(1 + lib)]
/// with e = cross_abs·|ΔU||ΔV| + cross_rel·ŝ (budgets.hpp).
template <class T>
Verdict check_los_cross(const Entry& e, const PassCase& c) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  if (pt->theta > 1) return Verdict::discard("rho_bar > 1 rad: outside the sine test's domain");
  const auto in = inputs_for<T>(e, c);
  const Hi rho = inferred_angle<T>(e, in);
  const Hi ad = abs(pt->delta);
  const Hi k2 = 1 + pt->d2, k = sqrt(k2), nn = pt->nu * pt->nv;
  const Hi top = k2 * nn * pt->sin_theta;
  const Hi err = budget::cross_abs<T>(ad) * k2 * nn +
                 budget::cross_rel<T>(ad) * (top + k2 * nn * budget::cross_abs<T>(ad)) +
                 budget::lib_backward<T>() * (top + 1);
  const Hi lib = budget::lib<T>();
  const Hi lo = asin(clamp1(k * nn * pt->sin_theta - err)) * (1 - lib) - truth_error();
  const Hi hi = asin(clamp1(top + err)) * (1 + lib) + truth_error();
  if (lo <= rho && rho <= hi) return Verdict::ok();
  return Verdict::fail("rho = " + s(rho) + " rad outside [" + s(lo) + ", " + s(hi) +
                       "] (rho_bar = " + s(pt->theta) +
                       ", delta^2 rho_bar = " + s(pt->d2 * pt->theta) +
                       ", |rho - rho_bar| = " + s(abs(rho - pt->theta)) + ")");
}

const char* kApproxTolerance =
    "per case: the computed cosine is within e = ||U||V| - 1| |P| + (2(1 + |delta|) + 3)u "
    "|U||V|(1 + delta^2)(1 + 32u) of the exact-arithmetic P of unit inputs; the allowance is "
    "the largest move of acos over [P - e, P + e] (clamped) plus lib (4 ulp assumed, 1024 for "
    "Mp) relative for T's acos; for Mp e also carries 1024 ulp of backward error (Boost's acos "
    "is not accurate forward near 1); near cos = 1 that is ~sqrt(2e), ~1e-3 rad in float";

}  // namespace

void add_los_error_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-LOS-ERR-EQ3",
      "approx_dp: LOS angle error |rho - rho_bar| <= eq. (3) for every pair",
      "the error in P is greatest when U3 = V3 = 0, so the LOS angle error is at most eq. (3) "
      "= acos[1/(1 + delta^2)] (finding F-2: mirrored pairs, V3 = -U3, exceed it by "
      "~delta^3/(2 sqrt 2) = 2.8e-9 rad at delta = 0.002)",
      "memo 2.2, eqs. (2), (3), Figure 2",
      "21-sample passes, weighted to pairs straddling eq. (3)'s angle (offsets 10^-0.5..10^-12 "
      "relative) and to mirrored pairs; near-parallel, antiparallel and wide pairs; delta mostly "
      "+-0.002. Float is left out: its acos allowance near cos = 1 (~1e-3 rad) hides a 3e-9 "
      "excess, so there only P-LOS-ERR-MAX is checked",
      kApproxTolerance,
      {Scalar::f64, Scalar::f80, Scalar::mp},
      [](const Entry& e) { return e.design() == Design::approx_dp; },
      [](const Entry&) { return Expectation::finding; },
      [] { return gen::pass_case(los_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_los_approx<decltype(t)>(e, c, true);
      })});
  out.push_back(PropertyDef{
      "P-LOS-ERR-MAX", "approx_dp: LOS angle error <= 2 atan(|delta|/sqrt 2), the true maximum",
      "corrected eq. (3) (F-2): the computed cosine is at most cos rho_bar + delta^2 (1 + cos "
      "rho_bar)/2 (mirrored pairs), which reaches 1 at rho_bar = 2 atan(|delta|/sqrt 2); no "
      "pair's LOS error exceeds that",
      "memo 2.2, eqs. (2), (3); derivation in properties/props_los_error.cpp",
      "as P-LOS-ERR-EQ3, every scalar", kApproxTolerance, kEveryScalar,
      [](const Entry& e) { return e.design() == Design::approx_dp; },
      [](const Entry&) { return Expectation::holds; }, [] { return gen::pass_case(los_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_los_approx<decltype(t)>(e, c, false);
      })});
  out.push_back(PropertyDef{
      "P-LOS-ERR-CROSS",
      "cross_product: LOS angle error stays at the delta^2 rho_bar level plus rounding",
      "the cross product algorithm's accuracy is not degraded by the approximation of the DP "
      "matrix: |Delta U x Delta V| = |diag(k, k, k^2)(U x V)|, k = sqrt(1 + delta^2), so sin rho "
      "is within a factor [k, k^2] of sin rho_bar",
      "memo 2.2 (Figure 3's bottom curve: 'its accuracy is not degraded by the approximation')",
      "21-sample passes with rho_bar below 0.1 rad (identical, near-parallel, straddling the "
      "tolerance, eq. (5) and eq. (3) angles), every orientation; cases with rho_bar > 1 rad "
      "are discarded (asin folds them)",
      "rho must lie in [asin(k |U||V| s - e)(1 - lib), asin(k^2 |U||V| s + e)(1 + lib)], s = "
      "sin rho_bar, e = (2(1 + |delta|) + 1.4143)u|Delta U||Delta V| + (2.5u + sq) s_computed "
      "(end-point errors, the cross product's two products and difference per component, the "
      "dot and root of the length; budgets.hpp)",
      kEveryScalar, [](const Entry& e) { return e.design() == Design::cross_product; },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(cross_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_los_cross<decltype(t)>(e, c);
      })});
}

}  // namespace dpcheck::properties::detail
