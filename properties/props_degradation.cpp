// LOS-rate sensitivity λ measured from each variant's own accept decision
// (properties/sensitivity.hpp: bisection on the memo's worst-case in-plane geometry
// U = (1, 0, 0), V = (cos θ, sin θ, 0)), against the limit its exact arithmetic implies:
//   approx_dp            (1 + δ²) cos θ* = TOL12: eq. (5)
//   exact_dp, unitized   cos θ* = TOL12: eq. (4), no degradation
//   cross_product        (1 + δ²) sin θ* = sin(acos TOL12): λ_ideal·(1 − ~δ²), slightly stricter
// The degradation is θ*/acos(TOL12) − 1, TOL12 as the variant holds it.
#include <bit>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

#include "properties/generators.hpp"
#include "properties/pass_inputs.hpp"
#include "properties/props_common.hpp"
#include "properties/sensitivity.hpp"

namespace dpcheck::properties::detail {

namespace {

using variants::Entry;
using variants::Mp;

/// λ_ideal grid, deg/s: 17 log-spaced values over [0.005, 0.5] and STS-1's 0.041.
double grid_lambda(std::uint64_t k) {
  return 0.005 * std::pow(100.0, static_cast<double>(k) / 16.0);
}

/// δ = ±0.002 and TOL12 from the grid (or STS-1 only); U and V are unused (the measurement
/// has its own geometry) and set to the x axis.
rc::Gen<PassCase> degradation_case(bool sts1_only) {
  return rc::gen::exec([sts1_only] {
    PassCase c;
    c.delta = *gen::uniform_index(2) == 0 ? gen::kDeltaMax : -gen::kDeltaMax;
    const bool sts1 = sts1_only || *gen::uniform_index(3) == 0;
    c.tol12 =
        gen::tol12_from_lambda(sts1 ? gen::kSts1LambdaDegS : grid_lambda(*gen::uniform_index(17)));
    c.u = {1, 0, 0};
    c.v = {1, 0, 0};
    c.region =
        std::string(sts1 ? "lambda-sts1" : "lambda-grid") + (c.delta > 0 ? "/delta+" : "/delta-");
    return c;
  });
}

/// θ* (rad) of variant e in T, memoized: the grid has 36 (δ, TOL12) points, so a run of
/// 1000 cases measures each at most once per variant and scalar. A variant that rejects
/// even θ = 0 (in float, TOL12 may round to 1 − 2^-24, which a rotated U·U need not
/// exceed) has θ* = 0; one that accepts even π/2 has θ* = π/2.
template <class T>
Hi theta_star(const Entry& e, const PassCase& c) {
  static std::mutex mutex;
  static std::map<std::string, Hi> memo;
  const std::string key = std::string(e.name) + "|" + std::string(variants::to_string(e.design())) +
                          "|" + std::to_string(std::bit_cast<std::uint64_t>(c.delta)) + "|" +
                          std::to_string(std::bit_cast<std::uint64_t>(c.tol12));
  {
    std::lock_guard lock(mutex);
    if (auto it = memo.find(key); it != memo.end()) return it->second;
  }
  ScanOptions scan;
  scan.fine_steps = 0;  // the window below is judged on θ*; monotonicity is tests/memo's
  const auto m = measure_lambda<T>(e, exact_decimal(c.delta), exact_decimal(c.tol12), "3.2", scan);
  Hi r;
  if (m.ok) {
    r = truth::widen(m.theta_star);
  } else {
    const T delta = static_cast<T>(c.delta);
    const auto th = thresholds_for<T>(c.tol12);
    r = accepts_at<T>(e, delta, th, Mp(0)) ? truth::widen(boost::math::constants::half_pi<Mp>())
                                           : Hi(0);
  }
  std::lock_guard lock(mutex);
  memo.emplace(key, r);
  return r;
}

struct Window {
  Hi lo, hi;
  std::string limit;  ///< the exact-arithmetic boundary's name
};

/// Where θ* may lie for variant e in T: the exact-arithmetic boundary widened by the
/// rounding of the decision there. In this geometry U = (1, 0, 0) is exact and
/// V = (fl cos θ, fl sin θ, 0) is unit and at angle θ to within u each, which adds 2u to
/// the cosine budgets (relative to the sine for the cross product). The bisection stops
/// within θ·u/1024 and θ* is its midpoint: θ*·u more either way.
template <class T>
Window boundary_window(const Entry& e, const truth::PairTruth& pt) {
  const Hi ad = abs(pt.delta), k2 = 1 + pt.d2, u = budget::u<T>();
  const Hi t = pt.t;
  auto cos_window = [&](const Hi& stretch, const Hi& err, std::string limit) {
    return Window{acos(clamp1((t + err) / stretch)), acos(clamp1((t - err) / stretch)),
                  std::move(limit)};
  };
  const Design r = e.design();
  Window w;
  if (e.kind() == variants::LosKind::sine) {
    const Hi s = pt.sin_tol;
    const Hi err = budget::cross_abs<T>(ad) * k2 + budget::cross_rel<T>(ad) * 2 * s +
                   2 * u * k2 * s +
                   (u + budget::sq<variants::Mp>() + 3 * budget::u<variants::Mp>()) * s;
    // A user-added sine test is allowed anything from the cross product's limit to λ_ideal.
    const Hi top = r == Design::cross_product ? (s + err) / k2 : s + err;
    w = Window{asin(clamp1((s - err) / k2)), asin(clamp1(top)),
               r == Design::cross_product ? "asin(sin(acos TOL12)/(1 + delta^2))"
                                          : "between that and acos(TOL12)"};
  } else if (r == Design::approx_dp) {
    w = cos_window(k2, (2 * u + budget::small_angle_dot<T>(ad)) * k2,
                   "eq. (5) acos(TOL12/(1 + delta^2))");
  } else if (r == Design::exact_dp) {
    w = cos_window(Hi(1), 2 * u + budget::exact_dot<T>(ad), "eq. (4) acos(TOL12)");
  } else if (r == Design::unitized_endpoints) {
    // In the plane the small-angle form is k times a rotation: unitizing restores it exactly.
    w = cos_window(Hi(1), 2 * u + budget::unitized_dot<T>(ad), "eq. (4) acos(TOL12)");
  } else {
    const Hi a = budget::exact_dot<T>(ad), b = budget::unitized_dot<T>(ad);
    w = cos_window(Hi(1), 2 * u + (a > b ? a : b), "eq. (4) acos(TOL12)");
  }
  const Hi slack = w.hi * u * 2 + truth_error();
  w.lo -= slack;
  w.hi += slack;
  return w;
}

template <class T>
Verdict check_degradation(const Entry& e, const PassCase& c, bool memo_claim) {
  const auto pt = truth::pair(c);
  if (!pt->certified) return Verdict::discard(pt->note);
  const Hi theta = theta_star<T>(e, c);
  const Window w = boundary_window<T>(e, *pt);
  const Hi degradation = theta / pt->theta_tol - 1;
  const std::string what = "theta* = " + s(theta) + " rad, degradation " + s(degradation * 100) +
                           "% (acos TOL12 = " + s(pt->theta_tol) + ")";
  if (theta < w.lo || theta > w.hi)
    return Verdict::fail(what + " outside [" + s(w.lo) + ", " + s(w.hi) + "] around " + w.limit);
  if (memo_claim) {
    // The memo's number: 59% greater than the ideal limit, taken within 0.5 points.
    if (abs(degradation - Hi("0.59")) > Hi("0.005"))
      return Verdict::fail(what + ": not 59% within 0.5 points");
  }
  return Verdict::ok();
}

const char* kDegradationTolerance =
    "theta* must lie in [lo, hi] around the role's exact-arithmetic boundary: cosine tests "
    "|stretch cos theta* - TOL12| <= e with e = 2u (V's rounding) + the role's dot budget "
    "(approx: (2(1 + |delta|) + 3)u (1 + delta^2); exact: 2(lib + (2 + |delta|)u) + 3u; "
    "unitized: 2(2.5u + sq) + 2(2 + |delta|)u + 3u); sine test |(1 + delta^2) sin theta* - "
    "sin_tol| <= cross budget + (u + Mp's) sin_tol; plus 2u theta* for the bisection. "
    "Near cos = 1 the inner product test amplifies e by 1/theta^2, so the window is ~+-10% in "
    "float, ~1e-10 relative in double";

}  // namespace

void add_degradation_properties(std::vector<PropertyDef>& out) {
  out.push_back(PropertyDef{
      "P-DEGRADATION",
      "lambda measured from the variant's decisions sits at its exact-arithmetic limit",
      "the DP approximation limits the LOS rate sensitivity to eq. (5) (approx_dp: degradation "
      "eq. (5)/eq. (4) - 1, 59% at STS-1); with the exact matrix or unitized end points the "
      "dashed curve: lambda_ideal, no degradation; the cross product is not degraded "
      "(lambda_ideal (1 - ~delta^2), i.e. ~0)",
      "memo 2.2, eqs. (4), (5), Figure 3",
      "delta = +-0.002; TOL12 from lambda_ideal on a grid of 17 log-spaced values in [0.005, "
      "0.5] deg/s and STS-1's 0.041 deg/s (36 distinct cases, each measured once and memoized); "
      "lambda by bisection on the variant's own decision (measure_lambda), every role",
      kDegradationTolerance, kEveryScalar, [](const Entry&) { return true; },
      [](const Entry&) { return Expectation::holds; }, [] { return degradation_case(false); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_degradation<decltype(t)>(e, c, false);
      })});
  out.push_back(PropertyDef{
      "P-DEGRADATION-59",
      "approx_dp at STS-1: degradation measured from its behaviour is 59% within 0.5 points",
      "'This limit is 59% greater than the ideal limit' (lambda = 0.065 vs 0.041 deg/s at "
      "delta = 0.002)",
      "memo 2.2, final paragraph; eq. (5)",
      "the memo's point: TOL12 = cos(0.041 deg/s x 3.2 s), delta = +-0.002 (two cases; the "
      "1000 draws are memoized). Float is left out: there P-DEGRADATION's derived window is "
      "several points wide (the computed cosine's rounding, ~7u = 4e-7, against 1 - cos = 7e-6; "
      "tests/memo measures 61.2%), so 0.5 points cannot be resolved",
      "|degradation - 0.59| <= 0.005 (the claim's own precision) and theta* inside "
      "P-DEGRADATION's window",
      {Scalar::f64, Scalar::f80, Scalar::mp},
      [](const Entry& e) { return e.design() == Design::approx_dp; },
      [](const Entry&) { return Expectation::holds; },
      [] { return degradation_case(true); },
      by_scalar([](auto t, const Entry& e, const PassCase& c) {
        return check_degradation<decltype(t)>(e, c, true);
      })});
}

}  // namespace dpcheck::properties::detail
