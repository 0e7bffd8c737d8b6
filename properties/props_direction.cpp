// Direction error of the alignment vector (memo 2.1): ε = angle(UNIT(Δv), Δ̄v).
//
// Finding F-1 (the lead's): the memo's "ε will be greatest when V3 = 0" is false. With
// h = V1² + V2² the memo's own cos ε = (h(cos δ + δ sin δ) + 1 − h)/sqrt(1 + δ²h) is least
// near h = 1/2 (45° elevation), where ε ≈ δ²/4 (1.0e-6 rad at δ = 0.002, ~375 × eq. (1)):
// the x-y part is stretched, z is not, which tilts the vector out of its plane. So
// P-DIR-EQ1 (the memo's claim, kept strict) fails for every small-angle variant, and
// P-DIR-SPHERE (the corrected bound: the oracle's sphere maximum) holds.
#include "properties/generators.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::Weights direction_weights() {
  gen::Weights w;
  w.separation = {1, 2, 1, 0, 0, 1, 4};
  w.orientation = {3, 1, 1, 6};
  w.vector_region = {1, 3, 1, 5, 2, 3};
  w.delta = {6, 1, 3};
  return w;
}

/// The rounding allowance on ε for the variant's matrix form (a generic design: the larger).
template <class T>
Hi direction_tolerance(const Entry& e, const Hi& abs_delta) {
  const Hi sa = budget::small_angle_direction<T>(abs_delta);
  const Hi ex = budget::exact_direction<T>(abs_delta);
  if (small_angle_design(e)) return sa + truth_error();
  if (e.design() == Design::exact_dp) return ex + truth_error();
  return (sa > ex ? sa : ex) + truth_error();
}

enum class Bound { eq1, sphere, zero };

template <class T>
Verdict direction_of(const Entry& e, const PassCase& c, const std::array<double, 3>& a,
                     const char* which, Bound bound) {
  const auto vt = truth::vector(c.delta, a);
  const auto dt = truth::delta(c.delta);
  if (!vt->certified) return Verdict::discard(vt->note);
  if (!dt->certified) return Verdict::discard(dt->note);
  const auto& o = e.ops<T>();
  const HiVec al = truth::widen(o.alignment(o.dp(static_cast<T>(c.delta)), vec<T>(a)));
  const Hi eps = oracle::angle_between(al, vt->exact);
  const Hi tol = direction_tolerance<T>(e, abs(Hi(c.delta)));
  const Hi limit = bound == Bound::eq1 ? dt->eq1 : bound == Bound::sphere ? dt->sphere_max : Hi(0);
  const char* limit_name = bound == Bound::eq1      ? "eq. (1)"
                           : bound == Bound::sphere ? "the sphere maximum"
                                                    : "0 (exact rotation)";
  if (eps > limit + tol)
    return Verdict::fail(std::string("direction error of ") + which + " = " + s(eps) + " rad > " +
                         limit_name + " " + s(limit) + " + tolerance " + s(tol) +
                         " (V3 = " + s(Hi(a[2])) + ", oracle's epsilon for this vector " +
                         s(vt->direction_error) + ")");
  // In the V3 = 0 plane the small-angle form turns v by atan δ instead of δ: ε = eq. (1).
  if (bound != Bound::zero && a[2] == 0 && small_angle_design(e) && abs(eps - dt->eq1) > tol)
    return Verdict::fail(std::string("direction error of in-plane ") + which + " = " + s(eps) +
                         " rad, expected eq. (1) = " + s(dt->eq1) + " within " + s(tol));
  return Verdict::ok();
}

template <class T>
Verdict check_direction(const Entry& e, const PassCase& c, Bound bound) {
  Verdict v = direction_of<T>(e, c, c.u, "U", bound);
  if (v.kind != Verdict::Kind::holds) return v;
  return direction_of<T>(e, c, c.v, "V", bound);
}

const char* kDomain =
    "U and V of generated passes, weighted to the V3 = 0 plane (eq. (1)'s case) and the "
    "45-degree ring (the true maximum), plus axes, poles, near-plane and uniform vectors; "
    "delta mostly +-0.002, also 0 and log-uniform";
const char* kDirectionTolerance =
    "angle between the variant's unitized vector (exact in 80 digits) and the exact rotation "
    "Delta_bar v: small-angle form (2 + |delta|)u(1 + 32u) (vector error (1 + |delta|)u, see "
    "P-NORM-APPROX, plus u for the division; unitizing by a scalar turns nothing); exact form "
    "lib + (3 + |delta|)u; equality in the plane to the same tolerance";

}  // namespace

void add_direction_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-DIR-EQ1", "direction error of the alignment vector <= eq. (1), = eq. (1) for V3 = 0",
      "epsilon = angle(UNIT(Delta v), Delta_bar v) is greatest when V3 = 0, so epsilon <= "
      "eq. (1) = acos[(cos d + d sin d)/sqrt(1 + d^2)] for every vector, with equality for "
      "V3 = 0 (finding F-1: false out of the plane, epsilon reaches ~delta^2/4 at 45 degrees)",
      "memo 2.1, eq. (1), Figure 1", kDomain, kDirectionTolerance, kEveryScalar,
      [](const Entry& e) { return small_angle_design(e); },
      [](const Entry&) { return Expectation::finding; },
      [] { return gen::pass_case(direction_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_direction<decltype(t)>(e, c, Bound::eq1);
      })});
  // In hfp32 the allowance is wider than the effect sought (see unresolved_why).
  out.back().unresolved_in = {Scalar::h32};
  out.back().unresolved_why =
      "hfp32: the direction allowance (a few u = 1.0e-6 rad) exceeds the true maximum "
      "delta^2/4 = 1e-6 rad of finding F-1, so the finding cannot be resolved there";
  out.push_back(PropertyDef{
      "P-DIR-SPHERE",
      "direction error <= the oracle's maximum over the sphere, = eq. (1) for V3 = 0",
      "corrected form of eq. (1)'s claim (F-1): epsilon <= direction_error_sphere_max(delta) "
      "(the memo's own cos epsilon minimised over h = V1^2 + V2^2, near h = 1/2) for every "
      "vector; for the small-angle form epsilon = eq. (1) exactly when V3 = 0",
      "memo 2.1, eq. (1); oracle/memo_equations.hpp direction_error_sphere_max", kDomain,
      kDirectionTolerance, kEveryScalar, [](const Entry&) { return true; },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(direction_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_direction<decltype(t)>(e, c, Bound::sphere);
      })});
  out.push_back(PropertyDef{
      "P-DIR-EXACT", "the exact DP matrix introduces no direction error beyond rounding",
      "with the exact matrix (the memo's recommendation) the alignment vector's direction is "
      "the exact rotation's: epsilon = 0 up to rounding",
      "memo 3.0 (recommendation: replace the approximation by the exact matrix)", kDomain,
      kDirectionTolerance, kEveryScalar,
      [](const Entry& e) { return e.design() == Design::exact_dp; },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(direction_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_direction<decltype(t)>(e, c, Bound::zero);
      })});
}

}  // namespace dpcheck::properties::detail
