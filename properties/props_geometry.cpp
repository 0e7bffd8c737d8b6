// The memo's claims re-checked in the flight geometry (issue 10): end points measured by a
// star tracker in the navigation base reach the LOS test through TNB_CL, the four gimbal
// rotations with the variant's own DP matrix between outer roll and pitch
// (geometry/chain.hpp). The truth comes from the oracle's independent chain
// (oracle/chain.hpp) at Hi = 80 digits (MPFR, each operation and sin/cos correctly
// rounded; a few hundred roundings stay below 1e-75, far under truth_error()).
//
// Only the outer roll acts before Δ, so with w = Rx(outer roll)·x the small-angle form gives
//   |Δw|² = |x|² + δ²(w1² + w2²),   ΔwU·ΔwV = U·V + δ²(wU1 wV1 + wU2 wV2)   (memo eq. (2)
// in the Δ frame), and every later gimbal is a rotation that keeps lengths and dot products.
#include <boost/math/constants/constants.hpp>

#include "geometry/chain.hpp"
#include "oracle/chain.hpp"
#include "properties/generators.hpp"
#include "properties/pass_inputs.hpp"
#include "properties/props_common.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;

gen::FlightWeights stretch_weights() {
  gen::FlightWeights w;
  w.pass.separation = {1, 4, 2, 1, 0, 0, 0};
  w.pass.delta = {5, 1, 4};
  return w;
}

gen::FlightWeights flight_decision_weights() {
  gen::FlightWeights w;
  // Wide and near-parallel pairs keep float and hfp32 judgeable: there the chain's rounding
  // margin (below) swallows every pair straddling the limit.
  w.pass.separation = {1, 4, 6, 6, 1, 1, 3};
  w.pass.delta = {6, 1, 3};
  w.gimbals = {1, 5, 2, 2, 5, 1};
  return w;
}

oracle::DpForm form_of(variants::MatrixForm m) {
  return m == variants::MatrixForm::exact ? oracle::DpForm::exact : oracle::DpForm::small_angle;
}

oracle::ChainAngles<Hi> angles(const PassCase& c, variants::MatrixForm m) {
  const auto& g = *c.gimbals;
  return {Hi(c.delta), Hi(g[0]), Hi(g[1]), Hi(g[2]), Hi(g[3]), form_of(m)};
}

/// The pass as variant e sees it through the chain in T.
template <class T>
struct ChainInputs {
  VariantInputs<T> in;
  variants::Mat3<T> chain;
  variants::Vec3<T> first, last;  ///< the end points after the chain and e's treatment
};

template <class T>
ChainInputs<T> through_chain(const Entry& e, const PassCase& c) {
  ChainInputs<T> r{inputs_for<T>(e, c), {}, {}, {}};
  r.chain = geometry::tnb_cl(e, r.in.delta, geometry::gimbals_in<T>(*c.gimbals));
  r.first = geometry::endpoint_through_chain(e, r.chain, r.in.first);
  r.last = geometry::endpoint_through_chain(e, r.chain, r.in.last);
  return r;
}

/// The variant's LOS value for the exact end points (truth), by its end-point treatment and
/// its test: through the oracle's chain.
Hi true_los_value(const variants::Traits& t, const oracle::ChainAngles<Hi>& g, const HiVec& a,
                  const HiVec& b) {
  HiVec x = oracle::to_cluster(g, a), y = oracle::to_cluster(g, b);
  if (t.endpoints == variants::EndpointForm::unitized) {
    x = oracle::scaled(x, Hi(1) / oracle::norm(x));
    y = oracle::scaled(y, Hi(1) / oracle::norm(y));
  }
  if (t.test == variants::LosKind::sine) return oracle::norm(oracle::cross(x, y));
  return oracle::dot(x, y);
}

template <class T>
Verdict check_stretch(const Entry& e, const PassCase& c) {
  const auto ci = through_chain<T>(e, c);
  const auto g = angles(c, e.traits.matrix);
  const Hi ad = abs(Hi(c.delta));
  const std::pair<const variants::Vec3<T>*, const variants::Vec3<T>*> ends[2] = {
      {&ci.in.first, &ci.first}, {&ci.in.last, &ci.last}};
  for (int k = 0; k < 2; ++k) {
    const HiVec x = truth::widen(*ends[k].first);
    const Hi measured = oracle::norm(truth::widen(*ends[k].second));
    Hi expected, tol;
    if (e.traits.endpoints == variants::EndpointForm::unitized) {
      expected = Hi(1);
      tol = budget::unitized_norm<T>();
    } else if (e.traits.matrix == variants::MatrixForm::exact) {
      expected = oracle::norm(x);
      tol = budget::chain_vector<T>(ad) * expected;
    } else {
      // |Δw| with w = Rx(outer roll)·x: the stretch acts on w's first two components.
      const HiVec w = oracle::after_outer_roll(g, x);
      expected = sqrt(oracle::dot(x, x) + Hi(c.delta) * Hi(c.delta) * (w.x * w.x + w.y * w.y));
      tol = budget::chain_vector<T>(ad) * expected;
    }
    tol += truth_error();
    if (abs(measured - expected) > tol)
      return Verdict::fail(std::string(k == 0 ? "first" : "last") +
                           " end point through TNB_CL has length " + s(measured) + ", expected " +
                           s(expected) + ", |difference| " + s(abs(measured - expected)) +
                           " > tolerance " + s(tol));
  }
  return Verdict::ok();
}

/// The rounding allowance of a memo design's LOS value through the chain, in its own units.
template <class T>
Hi los_allowance(Design d, const Hi& ad, const Hi& n1, const Hi& n2, const Hi& value) {
  const Hi k2 = 1 + ad * ad;
  if (d == Design::unitized_endpoints) return budget::chain_unitized_dot<T>(ad);
  if (d == Design::cross_product)
    return budget::chain_cross_abs<T>(ad) * k2 * n1 * n2 +
           budget::cross_rel<T>(ad) * (abs(value) + budget::chain_cross_abs<T>(ad) * k2 * n1 * n2);
  return budget::chain_dot<T>(ad) * k2 * n1 * n2;
}

template <class T>
Verdict check_los_value(const Entry& e, const PassCase& c) {
  const auto ci = through_chain<T>(e, c);
  const auto g = angles(c, e.traits.matrix);
  const HiVec a = truth::widen(ci.in.first), b = truth::widen(ci.in.last);
  const Hi measured = truth::widen(e.ops<T>().los_value(ci.first, ci.last));
  const Hi expected = true_los_value(e.traits, g, a, b);
  Hi memo_form = expected;
  if (raw_small_angle_design(e) && e.kind() == variants::LosKind::cosine) {
    // Memo eq. (2) in the Δ frame; the oracle's chain must give the same number.
    const HiVec wa = oracle::after_outer_roll(g, a), wb = oracle::after_outer_roll(g, b);
    memo_form = oracle::dot(a, b) + Hi(c.delta) * Hi(c.delta) * (wa.x * wb.x + wa.y * wb.y);
    if (abs(memo_form - expected) > truth_error())
      return Verdict::fail("the oracle's chain gives U.V = " + s(expected) +
                           ", memo eq. (2) in the Delta frame " + s(memo_form));
  }
  const Hi tol =
      los_allowance<T>(e.design(), abs(Hi(c.delta)), oracle::norm(a), oracle::norm(b), expected) +
      truth_error();
  if (abs(measured - expected) <= tol) return Verdict::ok();
  return Verdict::fail("LOS value through TNB_CL " + s(measured) + ", oracle's chain " +
                       s(expected) + ", |difference| " + s(abs(measured - expected)) +
                       " > tolerance " + s(tol));
}

template <class T>
Verdict check_decision(const Entry& e, const PassCase& c) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const auto ci = through_chain<T>(e, c);
  const bool accepted = e.ops<T>().accepts(ci.first, ci.last, ci.in.th);
  const bool ideal = pt->theta < pt->theta_tol;
  const Hi ad = abs(pt->delta), nn = pt->nu * pt->nv, lengths = abs(nn - 1);
  Hi distance, allowance;
  if (e.kind() == variants::LosKind::cosine) {
    distance = abs(pt->cos_theta - pt->t);
    // As P-DECIDE-ORACLE, with the chain's rounding: approx_dp and exact_dp A = 0 (approx_dp
    // is held to rounding only, so its δ² stretch shows); unitized A = d·min(1, ρ̄ + d).
    const Hi d = pt->d2 / 2 * (1 + pt->d2 / 2) * pt->theta;
    const Hi design = e.design() == Design::unitized_endpoints || !memo_design(e)
                          ? d * (pt->theta + d < 1 ? pt->theta + d : Hi(1))
                          : Hi(0);
    const Hi rounding = e.design() == Design::unitized_endpoints
                            ? budget::chain_unitized_dot<T>(ad)
                            : lengths + budget::chain_dot<T>(ad) * nn * (1 + pt->d2);
    allowance = design + rounding + truth_error();
  } else if (pt->theta >= boost::math::constants::half_pi<Hi>()) {
    distance = Hi(1);
    allowance = Hi(0);
  } else {
    distance = abs(pt->sin_theta - pt->sin_tol);
    const Hi k2 = 1 + pt->d2;
    const Hi design = (pt->d2 + lengths * k2) * pt->sin_theta;
    const Hi top = k2 * nn * pt->sin_theta;
    const Hi computed = budget::chain_cross_abs<T>(ad) * k2 * nn +
                        budget::cross_rel<T>(ad) * (top + budget::chain_cross_abs<T>(ad) * k2 * nn);
    const Hi limit =
        (budget::u<T>() + budget::sq<variants::Mp>() + 3 * budget::u<variants::Mp>()) * pt->sin_tol;
    allowance = design + computed + limit + truth_error();
  }
  if (distance <= allowance) return Verdict::discard("within the decision margin");
  if (accepted == ideal) return Verdict::ok();
  return Verdict::fail(std::string("through TNB_CL the variant ") +
                       (accepted ? "accepts" : "rejects") + " a pass the ideal test " +
                       (ideal ? "accepts" : "rejects") + ": true angle " + s(pt->theta) +
                       " rad, limit acos(TOL12) " + s(pt->theta_tol) + " rad (distance " +
                       s(distance) + " > margin " + s(allowance) + ")");
}

bool has_gimbals(const PassCase& c) { return c.gimbals.has_value(); }

/// Derives where def cannot resolve its effect (PropertyDef::unresolved_in): the scalars in
/// which the chain's allowance `allowance(T{})`, taken at the largest |delta| generated
/// (gen::kDeltaMax) in the units of the effect, is at least the largest effect the property
/// is built to detect, so no case can show it; unresolved_why gives both with their values.
template <class Allowance>
void unresolved_where(PropertyDef& def, const std::string& allowance_name,
                      const std::string& effect_name, const Hi& effect, Allowance allowance) {
  std::string values;
  for (Scalar sc : def.scalars) {
    const Hi a = dispatch(sc, [&](auto t) { return allowance(t); });
    if (a < effect) continue;
    def.unresolved_in.push_back(sc);
    values += (values.empty() ? "" : ", ") + truth::str(a, 2) + " in " + std::string(name(sc));
  }
  if (!values.empty())
    def.unresolved_why = "the chain's rounding allowance " + allowance_name + " (" + values +
                         ") is at least " + effect_name + " = " + truth::str(effect, 2);
}

/// The largest |delta| generated, and the two delta^2 effects at it.
Hi delta_max() { return Hi(gen::kDeltaMax); }
/// The end point's relative stretch sqrt(1 + delta^2 (w1^2 + w2^2)) - 1, at most this.
Hi stretch_effect() { return sqrt(1 + delta_max() * delta_max()) - 1; }
/// The cosine's stretch delta^2 (wU1 wV1 + wU2 wV2) (memo eq. (2)), at most delta^2 |U||V|.
Hi cosine_effect() { return delta_max() * delta_max(); }
template <class T>
Hi chain_cosine_allowance() {
  return budget::chain_dot<T>(delta_max()) * (1 + delta_max() * delta_max());
}

}  // namespace

void add_geometry_properties(std::vector<PropertyDef>& out) {
  const std::string where =
      "flight geometry: gimbal angles (all null; uniform with the inner roll near null, 0 or "
      "+-1e-9..1e-2 rad; pitch or inner roll within 1e-9..1e-1 rad of gimbal lock at +-90 deg; "
      "outer roll at multiples of 90 deg; angles wrapped by up to +-1000 turns), the -Y or -Z "
      "tracker, U anywhere in its 10 x 10 deg field, V at the separation classes of the pass "
      "generator in a random direction; delta and TOL12 as for the pass cases";
  out.push_back(PropertyDef{
      "P-GEO-STRETCH", "the end-point stretch through TNB_CL depends on the outer roll alone",
      "through the whole chain the small-angle DP matrix stretches an end point x to "
      "sqrt(|x|^2 + delta^2 (w1^2 + w2^2)), w = Rx(outer roll) x (pitch, inner roll and "
      "azimuth are rotations); exact_dp keeps |x|; unitized end points have length 1",
      "memo 2.2 ('greater than unity in length'), 1.0 (the four-gimbal IMU model); issue 10",
      where + "; the four roles of the memo",
      "|len - expected| <= chain_vector = (3(20 lib + 23u)(1 + |delta|)^2 + 5.2u(1 + |delta|))"
      "(1 + 32u)^2 relative (entrywise error of the four products of rotations formed from T's "
      "sin and cos, then M v; properties/budgets.hpp); unitized: (2.5u + sq)(1 + 32u)",
      kEveryScalar, [](const Entry& e) { return memo_design(e); },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::flight_case(stretch_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        if (!has_gimbals(c)) return Verdict::discard("not a flight-geometry case");
        return check_stretch<decltype(t)>(e, c);
      })});
  out.back().through_chain = true;
  unresolved_where(out.back(), "chain_vector at |delta| = 0.002",
                   "the largest stretch the property checks, sqrt(1 + delta^2) - 1 relative",
                   stretch_effect(),
                   [](auto t) { return budget::chain_vector<decltype(t)>(delta_max()); });
  out.push_back(PropertyDef{
      "P-GEO-LOS-VALUE", "the LOS value through TNB_CL is memo eq. (2) in the DP matrix's frame",
      "U.V through the chain with the small-angle matrix is U.V + delta^2 (wU1 wV1 + wU2 wV2), "
      "w = Rx(outer roll) of each end point (memo eq. (2) with the components in the frame "
      "after the outer roll); the other roles' cosine or sine equals the oracle's chain",
      "memo 2.2 eq. (2); issue 10 (the nine elements, trackers)",
      where + "; the four roles of the memo",
      "cosine, raw: (2 chain_vector + 3u)(1 + 32u)(1 + delta^2)|U||V|; unitized: (2(2.5u + sq) "
      "+ 2(chain_vector + u) + 3u)(1 + 32u); sine: (2 chain_vector + 1.4143u)(1 + 32u)(1 + "
      "delta^2)|U||V| plus (2.5u + sq)(1 + 32u) of the value (the cross budget with the chain's "
      "vector error)",
      kEveryScalar, [](const Entry& e) { return memo_design(e); },
      [](const Entry&) { return Expectation::holds; },
      [] { return gen::flight_case(stretch_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        if (!has_gimbals(c)) return Verdict::discard("not a flight-geometry case");
        return check_los_value<decltype(t)>(e, c);
      })});
  out.back().through_chain = true;
  unresolved_where(out.back(), "chain_dot (1 + delta^2) at |delta| = 0.002, of |U||V|",
                   "the largest stretch of memo eq. (2), delta^2 |U||V|", cosine_effect(),
                   [](auto t) { return chain_cosine_allowance<decltype(t)>(); });
  out.push_back(PropertyDef{
      "P-GEO-DECIDE-ORACLE",
      "through TNB_CL every fixed variant decides as the ideal test, away from the limit",
      "with the trackers' measurement vectors rotated through the four-gimbal chain, the exact "
      "matrix, unitized end points and the cross product accept exactly the passes the ideal "
      "test accepts; approx_dp does not (expected: it accepts debris where the boresight lies "
      "near the DP matrix's plane after the outer roll)",
      "memo 2.2 ('the probability of accepting debris data as star data is increased'), 3.0; "
      "issue 10",
      where + "; weighted to pairs straddling acos(TOL12) and eq. (5)'s angle; every role",
      "as P-DECIDE-ORACLE with the chain's rounding: cosine tests judged iff |cos rho_bar - "
      "TOL12| > A + ||U||V| - 1| + chain_dot (1 + delta^2)|U||V| (unitized: A + its chain "
      "budget), A = 0 (approx_dp, exact_dp) or d min(1, rho_bar + d) (unitized); sine tests "
      "with the chain's cross budget",
      kEveryScalar, [](const Entry&) { return true; },
      [](const Entry& e) {
        return e.design() == Design::approx_dp ? Expectation::anomaly_expected : Expectation::holds;
      },
      [] { return gen::flight_case(flight_decision_weights()); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        if (!has_gimbals(c)) return Verdict::discard("not a flight-geometry case");
        return check_decision<decltype(t)>(e, c);
      })});
  // Where the chain's allowance swamps the stretch that makes approx_dp decide differently.
  out.back().through_chain = true;
  unresolved_where(out.back(), "in the cosine, chain_dot (1 + delta^2) at |delta| = 0.002",
                   "the cosine stretch delta^2 that makes approx_dp decide differently",
                   cosine_effect(), [](auto t) { return chain_cosine_allowance<decltype(t)>(); });
}

}  // namespace dpcheck::properties::detail
