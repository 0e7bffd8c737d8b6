// Vector lengths through the DP matrix (memo 2.1 and 2.2): the small-angle form stretches
// the x-y part by sqrt(1 + δ²); the exact rotation and every unitized vector keep length 1.
#include "properties/generators.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::Weights vector_weights() {
  gen::Weights w;
  w.separation = {1, 2, 1, 0, 0, 1, 4};  // V is a second test vector: mostly independent
  w.orientation = {2, 1, 1, 6};
  w.vector_region = {2, 3, 2, 2, 2, 4};
  w.delta = {5, 1, 4};
  return w;
}

/// P-NORM-APPROX for one vector: |fl(Δv)| against sqrt(|v|² + δ²(v1² + v2²)).
template <class T>
Verdict approx_norm_of(const Entry& e, const PassCase& c, const std::array<double, 3>& a,
                       const char* which) {
  const auto vt = truth::vector(c.delta, a);
  if (!vt->certified) return Verdict::discard(vt->note);
  const auto& o = e.ops<T>();
  const HiVec r = truth::widen(o.endpoint(o.dp(static_cast<T>(c.delta)), vec<T>(a)));
  const Hi measured = oracle::norm(r);
  const Hi expected = vt->approx_norm;
  // Tolerance: budget::small_angle_vector = (1 + |δ|)·u·(1 + κ), relative to |Δv|.
  const Hi tol = budget::small_angle_vector<T>(abs(Hi(c.delta))) * expected + truth_error();
  if (abs(measured - expected) <= tol) return Verdict::ok();
  return Verdict::fail(std::string("|Delta ") + which + "| = " + s(measured) +
                       ", expected sqrt(|v|^2 + delta^2 (v1^2 + v2^2)) = " + s(expected) +
                       ", |difference| " + s(abs(measured - expected)) + " > tolerance " + s(tol));
}

template <class T>
Verdict check_norm_approx(const Entry& e, const PassCase& c) {
  Verdict v = approx_norm_of<T>(e, c, c.u, "U");
  if (v.kind != Verdict::Kind::holds) return v;
  return approx_norm_of<T>(e, c, c.v, "V");
}

/// |x| = expected within tol, or a failure naming what was measured.
Verdict length_within(const Hi& measured, const Hi& expected, const Hi& tol,
                      const std::string& what) {
  if (abs(measured - expected) <= tol) return Verdict::ok();
  return Verdict::fail(what + " has length " + s(measured) + ", expected " + s(expected) +
                       ", |difference| " + s(abs(measured - expected)) + " > tolerance " + s(tol));
}

template <class T>
Verdict unit_norms_of(const Entry& e, const PassCase& c, const std::array<double, 3>& a,
                      const char* which) {
  const auto vt = truth::vector(c.delta, a);
  if (!vt->certified) return Verdict::discard(vt->note);
  const auto& o = e.ops<T>();
  const auto m = o.dp(static_cast<T>(c.delta));
  const auto x = vec<T>(a);
  const Hi ad = abs(Hi(c.delta));
  // Every variant unitizes its alignment vector (aberration correction, memo 2.1).
  Verdict v = length_within(oracle::norm(truth::widen(o.alignment(m, x))), Hi(1),
                            budget::unitized_norm<T>() + truth_error(),
                            std::string("alignment vector of ") + which);
  if (v.kind != Verdict::Kind::holds) return v;
  const Hi endpoint = oracle::norm(truth::widen(o.endpoint(m, x)));
  // By the end-point treatment and the matrix form alone (a generic design included):
  // unitizing bounds the length whatever the matrix; raw end points keep the input's length
  // only through a rotation.
  if (e.traits.endpoints == variants::EndpointForm::unitized)
    return length_within(endpoint, Hi(1), budget::unitized_norm<T>() + truth_error(),
                         std::string("unitized end point ") + which);
  if (e.traits.endpoints == variants::EndpointForm::raw &&
      e.traits.matrix == variants::MatrixForm::exact)
    // A rotation keeps the input's length |v|, itself 1 only to the input's rounding.
    return length_within(endpoint, vt->norm, budget::exact_vector<T>(ad) * vt->norm + truth_error(),
                         std::string(e.design() == Design::exact_dp ? "exact_dp" : "rotated") +
                             " end point " + which);
  return Verdict::ok();
}

template <class T>
Verdict check_norm_unit(const Entry& e, const PassCase& c) {
  Verdict v = unit_norms_of<T>(e, c, c.u, "U");
  if (v.kind != Verdict::Kind::holds) return v;
  return unit_norms_of<T>(e, c, c.v, "V");
}

}  // namespace

void add_norm_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-NORM-APPROX",
      "small-angle DP matrix stretches a vector to sqrt(1 + delta^2 (v1^2 + v2^2))",
      "|Delta_approx v| = sqrt(1 + delta^2 (v1^2 + v2^2)) for a unit vector v: the small-angle "
      "matrix is not orthogonal and lengthens the x-y part (applied as |v|^2 + ... for the "
      "input's exact length)",
      "memo 2.2 (end points 'greater than unity in length'); section 1.0 (the anomaly)",
      "U and V of generated passes (axes, V3 = 0 plane, poles, 45-degree ring, uniform sphere); "
      "delta = +-0.002, 0 and log-uniform |delta| in [2e-12, 0.002]; roles approx_dp and "
      "cross_product (raw small-angle end points)",
      "|fl(Delta v)| within (1 + |delta|) u (1 + 32u) relative of the oracle's value (u = unit "
      "roundoff of the scalar): per x-y component one product delta*y and one sum round, the z "
      "row and the products with 1 and 0 are exact; lengths are measured in 80 digits",
      kEveryScalar, [](const Entry& e) { return raw_small_angle_design(e); },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(vector_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_norm_approx<decltype(t)>(e, c);
      })});
  out.push_back(PropertyDef{
      "P-NORM-UNIT", "exact_dp end points and every unitized vector keep length 1",
      "alignment vectors are unitized (not corrupted in length) for every variant; exact_dp's "
      "rotation keeps |v|; unitized_endpoints' end points have length 1",
      "memo 2.1 ('unitized in the aberration correction equations'); section 3.0 (fixes)",
      "U and V of generated passes as for P-NORM-APPROX; every variant, by its traits (any "
      "design with unitized end points gets the unit check, an exact matrix with raw end "
      "points the |v| check, every other the alignment check)",
      "unitized: |len - 1| <= (2.5u + sq)(1 + 32u): the 3-term dot (3u, halved by the root), "
      "the root (sq = u for IEEE types, 1024 ulp assumed for Mp) and one division per "
      "component; exact_dp end point: |len - |v|| <= (lib + (2 + |delta|)u)(1 + 32u)|v|, lib "
      "= 4 ulp assumed for the libm cos/sin of delta (1024 ulp for Mp)",
      kEveryScalar, [](const Entry&) { return true; },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(vector_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_norm_unit<decltype(t)>(e, c);
      })});
}

}  // namespace dpcheck::properties::detail
