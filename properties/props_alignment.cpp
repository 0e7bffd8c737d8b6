// Alignment (memo 2.1, 3.0): the unitized alignment vector of a small-angle variant against
// that of exact_dp, both computed by the variants in the same scalar type. The memo's
// claim (the difference is eq. (1) at most) falls with F-1; the sphere maximum holds.
#include "properties/generators.hpp"
#include "properties/props_common.hpp"
#include "variants/registry.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

/// The production variant of the exact_dp design: the reference every small-angle variant
/// is compared with.
const Entry* exact_reference() { return variants::registry().first_of(Design::exact_dp); }

template <class T>
Verdict alignment_of(const Entry& e, const Entry& ref, const PassCase& c,
                     const std::array<double, 3>& a, const char* which, bool memo_bound) {
  const auto dt = truth::delta(c.delta);
  if (!dt->certified) return Verdict::discard(dt->note);
  const T delta = static_cast<T>(c.delta);
  const auto x = vec<T>(a);
  const auto& o = e.ops<T>();
  const auto& r = ref.ops<T>();
  const HiVec mine = truth::widen(o.alignment(o.dp(delta), x));
  const HiVec theirs = truth::widen(r.alignment(r.dp(delta), x));
  const Hi angle = oracle::angle_between(mine, theirs);
  const Hi ad = abs(Hi(c.delta));
  const Hi tol =
      budget::small_angle_direction<T>(ad) + budget::exact_direction<T>(ad) + truth_error();
  const Hi bound = memo_bound ? dt->eq1 : dt->sphere_max;
  if (angle <= bound + tol) return Verdict::ok();
  return Verdict::fail(std::string("alignment vectors of ") + which + " differ by " + s(angle) +
                       " rad > " + (memo_bound ? "eq. (1) " : "the sphere maximum ") + s(bound) +
                       " + tolerance " + s(tol) + " (V3 = " + s(Hi(a[2])) + ")");
}

template <class T>
Verdict check_alignment(const Entry& e, const PassCase& c, bool memo_bound) {
  const Entry* ref = exact_reference();
  if (ref == nullptr) return Verdict::discard("no production exact_dp registered as reference");
  Verdict v = alignment_of<T>(e, *ref, c, c.u, "U", memo_bound);
  if (v.kind != Verdict::Kind::holds) return v;
  return alignment_of<T>(e, *ref, c, c.v, "V", memo_bound);
}

gen::Weights alignment_weights() {
  gen::Weights w;
  w.separation = {1, 2, 1, 0, 0, 1, 4};
  w.orientation = {3, 1, 1, 6};
  w.vector_region = {1, 3, 1, 5, 2, 3};
  w.delta = {6, 1, 3};
  return w;
}

const char* kAlignmentTolerance =
    "the two computed unit vectors are each within their direction rounding of the exact "
    "arithmetic ones: small-angle (2 + |delta|)u plus exact form lib + (3 + |delta|)u, times "
    "(1 + 32u) (see P-DIR-*); in float at delta = 0.002 that is ~8e-7 rad, below the ~1e-6 "
    "rad of F-1, so the finding shows in every scalar";

}  // namespace

void add_alignment_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-ALIGN-EQ1", "unitized approx and exact alignment vectors differ by at most eq. (1)",
      "the DP matrix approximation does not corrupt the directional information: the unitized "
      "vectors from the small-angle and the exact matrix differ by at most eq. (1) (finding "
      "F-1: out of the V3 = 0 plane they differ by up to ~delta^2/4)",
      "memo 2.1, eq. (1); 3.0 ('does not corrupt the directional information')",
      "single vectors (U and V of generated passes), weighted to the 45-degree ring and the "
      "plane; delta mostly +-0.002; the variant against the production exact_dp in the same "
      "scalar; roles with the small-angle matrix",
      kAlignmentTolerance, kEveryScalar, [](const Entry& e) { return small_angle_design(e); },
      [](const Entry&) { return Expectation::finding; },
      [] { return gen::pass_case(alignment_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_alignment<decltype(t)>(e, c, true);
      })});
  // In hfp32 the allowance is wider than the effect sought (see unresolved_why).
  out.back().unresolved_in = {Scalar::h32};
  out.back().unresolved_why =
      "hfp32: the direction allowance (a few u = 1.0e-6 rad) exceeds the true maximum "
      "delta^2/4 = 1e-6 rad of finding F-1, so the finding cannot be resolved there";
  out.push_back(PropertyDef{
      "P-ALIGN-SPHERE",
      "unitized approx and exact alignment vectors differ by at most the sphere maximum",
      "corrected form (F-1): the difference is at most direction_error_sphere_max(delta) ~ "
      "delta^2/4 (1.0e-6 rad at delta = 0.002), still far below the 68 arcsec (3.3e-4 rad) "
      "STS-1 alignment accuracy, so the memo's conclusion stands",
      "memo 2.1, 3.0; oracle/memo_equations.hpp direction_error_sphere_max", "as P-ALIGN-EQ1",
      kAlignmentTolerance, kEveryScalar, [](const Entry& e) { return small_angle_design(e); },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::pass_case(alignment_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_alignment<decltype(t)>(e, c, false);
      })});
}

}  // namespace dpcheck::properties::detail
