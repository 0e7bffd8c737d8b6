// The memo's anomaly (section 1.0): "the LOS rate cosine was greater than one in certain
// cases". approx_dp must show it; no other cosine test may, beyond its rounding.
#include "properties/generators.hpp"
#include "properties/pass_inputs.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::Weights anomaly_weights() {
  gen::Weights w;
  w.separation = {3, 6, 1, 1, 3, 1, 1};
  w.orientation = {4, 2, 1, 4};
  w.delta = {5, 1, 4};
  return w;
}

/// The largest cosine the variant's exact arithmetic can give, times 1 + its rounding, for
/// end points of lengths n1, n2 (the inputs are unit only to their rounding).
template <class T>
Hi cosine_ceiling(Design d, const Hi& n1, const Hi& n2, const Hi& abs_delta) {
  const Hi nn = n1 * n2 > 1 ? n1 * n2 : Hi(1);
  // A norm-keeping matrix: cos ≤ |U||V| exactly; budget::exact_dot is the rounding. This is
  // also the ceiling approx_dp is held to: "beyond rounding" as if its matrix kept norms.
  const Hi raw = nn * (1 + budget::exact_dot<T>(abs_delta));
  // Unit end points: cos ≤ 1 exactly; the lengths' errors and the dot are the rounding.
  const Hi unit = (1 + budget::unitized_norm<T>()) * (1 + budget::unitized_norm<T>()) *
                  (1 + 3 * budget::u<T>() * budget::second_order<T>());
  if (d == Design::unitized_endpoints) return unit;
  if (d != Design::generic) return raw;
  return raw > unit ? raw : unit;
}

template <class T>
Verdict check_cos_le_1(const Entry& e, const PassCase& c) {
  const auto in = inputs_for<T>(e, c);
  const auto& o = e.ops<T>();
  const auto m = o.dp(in.delta);
  const Hi cosine = truth::widen(o.los_value(o.endpoint(m, in.first), o.endpoint(m, in.last)));
  const HiVec f = truth::widen(in.first), l = truth::widen(in.last);
  const Hi ceiling =
      cosine_ceiling<T>(e.design(), oracle::norm(f), oracle::norm(l), abs(Hi(c.delta)));
  if (cosine <= ceiling) return Verdict::ok();
  return Verdict::fail("LOS rate cosine U.V = " + s(cosine) +
                       " > 1: exceeds the rounding ceiling " + s(ceiling) + " by " +
                       s(cosine - ceiling) + " (delta^2 = " + s(Hi(c.delta) * Hi(c.delta)) + ")");
}

}  // namespace

void add_anomaly_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-COS-LE-1",
      "the LOS rate cosine never exceeds 1 beyond rounding (approx_dp: the memo's anomaly)",
      "approx_dp yields a cosine above 1 for some near-parallel pairs (expected failure: the "
      "anomaly, recorded as evidence); every other cosine test stays <= 1 up to rounding",
      "memo 1.0 ('the LOS rate cosine was greater than one in certain cases'), eq. (2)",
      "21-sample passes; near-parallel (log-uniform 1e-9..1e-1 rad), identical, straddling and "
      "other end points, in the V3 = 0 plane, mirrored, around a pole and on the sphere; delta "
      "mostly +-0.002; the variant's own samples; variants whose LOS test is a cosine",
      "norm-keeping matrix: cos <= max(1, |S1||S2|)(1 + 2(lib + (2 + |delta|)u) + 3u)(1 + 32u) "
      "(both end-point errors, see P-NORM-UNIT, and the 3-term dot); unitized end points: "
      "(1 + (2.5u + sq))^2 (1 + 3u); approx_dp is held to the norm-keeping ceiling, so a cosine "
      "above it is the anomaly, not rounding; a user-added cosine variant gets the larger one",
      kEveryScalar, [](const Entry& e) { return e.kind() == variants::LosKind::cosine; },
      [](const Entry& e) {
        return e.design() == Design::approx_dp ? Expectation::anomaly_expected : Expectation::holds;
      },
      [] { return gen::pass_case(anomaly_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_cos_le_1<decltype(t)>(e, c);
      })});
  // In hfp32 the allowance is wider than the effect sought (see unresolved_why).
  out.back().unresolved_in = {Scalar::h32};
  out.back().unresolved_why =
      "hfp32: the norm-keeping ceiling allows about 9u = 9e-6 (u = 1.0e-6, truncation) above "
      "|U||V|, more than the stretch delta^2 = 4e-6 at 0.002 rad: the anomaly exists but lies "
      "inside the allowance, so approx_dp is held to the ceiling there";
}

}  // namespace dpcheck::properties::detail
