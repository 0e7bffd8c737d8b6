// The memo's expansion of the corrupted inner product (2.2):
//   P = ΔU·ΔV = U·V + δ²(U1V1 + U2V2),   P̄ = Δ̄U·Δ̄V = U·V.
// Checked in oracle precision: the variant runs in Mp (50 digits), the truth in 80.
#include "properties/generators.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;
using variants::Mp;

HiVec times(const variants::Mat3<Mp>& m, const HiVec& v) {
  auto w = [](const Mp& x) { return truth::widen(x); };
  return {w(m(0, 0)) * v.x + w(m(0, 1)) * v.y + w(m(0, 2)) * v.z,
          w(m(1, 0)) * v.x + w(m(1, 1)) * v.y + w(m(1, 2)) * v.z,
          w(m(2, 0)) * v.x + w(m(2, 1)) * v.y + w(m(2, 2)) * v.z};
}

Verdict check_identity(const Entry& e, const PassCase& c) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const auto& o = e.ops<Mp>();
  const Mp delta(c.delta);
  const auto m = o.dp(delta);
  const auto u = vec<Mp>(c.u), v = vec<Mp>(c.v);
  const Hi ad = abs(pt->delta);
  const Hi scale = pt->nu * pt->nv * (1 + pt->d2);  // ≥ |ΔU||ΔV|
  Hi p, tol;
  if (e.design() == Design::approx_dp || e.design() == Design::exact_dp) {
    // The variant's own LOS cosine is P: its rounding is the dot budget of its form.
    p = truth::widen(o.los_value(o.endpoint(m, u), o.endpoint(m, v)));
    tol = (e.design() == Design::approx_dp ? budget::small_angle_dot<Mp>(ad)
                                           : budget::exact_dot<Mp>(ad)) *
          scale;
  } else if (e.design() == Design::cross_product) {
    // cross_product's LOS value is a sine; P is formed here (80 digits) from its end points.
    p = oracle::dot(truth::widen(o.endpoint(m, u)), truth::widen(o.endpoint(m, v)));
    tol = 2 * budget::small_angle_vector<Mp>(ad) * scale;
  } else {
    // unitized_endpoints unitizes before the dot: its matrix is applied here in 80 digits
    // (entries 1, ±δ and 0 are exact), so only the truth's own error remains.
    p = oracle::dot(times(m, truth::widen(u)), times(m, truth::widen(v)));
    tol = Hi(0);
  }
  tol += truth_error();
  const Hi expected = e.design() == Design::exact_dp ? Hi(0) : pt->d2 * pt->xy;
  const Hi measured = p - pt->dot;
  if (abs(measured - expected) <= tol) return Verdict::ok();
  return Verdict::fail("P - P_bar = " + s(measured) + ", expected " +
                       (e.design() == Design::exact_dp ? std::string("0")
                                                       : "delta^2 (U1V1 + U2V2) = " + s(expected)) +
                       ", |difference| " + s(abs(measured - expected)) + " > tolerance " + s(tol));
}

}  // namespace

void add_identity_properties(std::vector<PropertyDef>& out) {
  gen::Weights w;
  w.separation = {2, 4, 2, 1, 1, 2, 4};
  w.orientation = {3, 3, 2, 6};
  out.push_back(PropertyDef{
      "P-IDENTITY-DOT",
      "P - P_bar = delta^2 (U1V1 + U2V2) in oracle precision",
      "the corrupted inner product expands as P = U1V1 + U2V2 + U3V3 + delta^2 (U1V1 + U2V2) "
      "while the ideal P_bar = U.V (for exact_dp, the fix, P - P_bar = 0)",
      "memo 2.2, expanded forms of P and P_bar before eq. (2)",
      "generated end-point pairs of every separation and orientation (in-plane, mirrored, "
      "around a pole, sphere); delta +-0.002, 0, log-uniform; the variant's Mp ops (50 digits) "
      "against the oracle's 80-digit truth; roles approx_dp, exact_dp, unitized_endpoints "
      "(its matrix), cross_product (its end points)",
      "approx_dp: (2(1 + |delta|) + 3)u|U||V|(1 + delta^2)(1 + 32u) (both end points and the "
      "dot, see budgets.hpp); exact_dp: 2(lib + (2 + |delta|)u) + 3u likewise; cross_product: "
      "the two end-point errors only (the dot is taken in 80 digits); unitized_endpoints: 0; "
      "plus 4(1e-60 + 1e-80) for the truth (each quantity proven within 1e-60 by its Arb ball, "
      "then rounded to 80 digits)",
      {Scalar::mp},
      [](const Entry& e) { return memo_design(e); },
      [](const Entry&) { return Expectation::holds; },
      [w] { return gen::pass_case(w); },
      [](const Entry& e, Scalar, const PassCase& c) { return check_identity(e, c); }});
}

}  // namespace dpcheck::properties::detail
