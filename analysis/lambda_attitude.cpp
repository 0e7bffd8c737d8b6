#include "analysis/lambda_attitude.hpp"

#include <cmath>
#include <numbers>

#include "geometry/chain.hpp"
#include "oracle/backends.hpp"
#include "oracle/chain.hpp"
#include "oracle/exact.hpp"
#include "properties/budgets.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::analysis {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
using Hi = oracle::MpfrRung<1>;

Hi tol12_of(const AttitudeConfig& c) {
  return oracle::Exact::parse_decimal(c.tol12_decimal)->to<Hi>();
}

/// g = w1² + w2² for the boresight's image w = Rx(φ) b (oracle chain, 80 digits).
Hi stretch_weight(geometry::Tracker t, double outer_roll) {
  const auto f = geometry::frame(t);
  const oracle::ChainAngles<Hi> g{Hi(0), Hi(outer_roll), Hi(0), Hi(0), Hi(0)};
  const oracle::RVec3<Hi> w = oracle::after_outer_roll(
      g, oracle::RVec3<Hi>{Hi(f.boresight[0]), Hi(f.boresight[1]), Hi(f.boresight[2])});
  return w.x * w.x + w.y * w.y;
}

}  // namespace

double accepted_limit_rad(const variants::Entry& e, geometry::Tracker t, double outer_roll,
                          const AttitudeConfig& c) {
  const auto th = variants::make_thresholds<double>(c.tol12_decimal);
  const geometry::Gimbals<double> g{outer_roll, c.other_gimbals_rad[0], c.other_gimbals_rad[1],
                                    c.other_gimbals_rad[2]};
  const auto chain = geometry::tnb_cl(e, c.delta_rad, g);
  auto accepts = [&](double rho) {
    const auto a = geometry::measurement(t, -rho / 2, 0), b = geometry::measurement(t, rho / 2, 0);
    const auto& o = e.ops<double>();
    return o.accepts(o.endpoint(chain, variants::Vec3<double>(a[0], a[1], a[2])),
                     o.endpoint(chain, variants::Vec3<double>(b[0], b[1], b[2])), th);
  };
  double lo = 0, hi = 0.1;  // 0 is accepted by every test; 0.1 rad lies far past any limit
  if (!accepts(lo) || accepts(hi)) return std::nan("");
  for (int i = 0; i < 80 && hi - lo > 0; ++i) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    (accepts(mid) ? lo : hi) = mid;
  }
  return lo;
}

std::vector<LambdaAttitude> lambda_vs_outer_roll(const AttitudeConfig& c,
                                                 const std::vector<const variants::Entry*>& vs) {
  const Hi t = tol12_of(c), d(c.delta_rad);
  const Hi ideal_rad = 2 * asin(sqrt((1 - t) / 2));
  const double to_rate = 1 / (c.interval_s * kDeg);
  // The window: the cosine through the chain errs by at most e = chain_dot(|δ|)(1 + δ²)
  // plus the inputs' lengths (unit to 2.3e-16, from measurement()); a cosine error e moves
  // the limiting angle θ by e/sin θ, i.e. e/θ² relative; bisection adds 2^-80 of 0.1 rad.
  const double e =
      static_cast<double>(properties::budget::chain_dot<double>(Hi(std::abs(c.delta_rad)))) *
          (1 + c.delta_rad * c.delta_rad) +
      2.3e-16;
  std::vector<LambdaAttitude> out;
  for (const auto* v : vs)
    for (geometry::Tracker tr : geometry::kTrackers) {
      LambdaAttitude la;
      la.variant = std::string(v->name);
      la.tracker = std::string(geometry::name(tr));
      la.checked =
          v->design() == variants::Design::approx_dp || v->design() == variants::Design::exact_dp;
      double sum = 0, dsum = 0;
      for (int k = 0; k <= c.outer_roll_steps; ++k) {
        const double deg = 360.0 * k / c.outer_roll_steps;
        const double phi = deg * kDeg;
        const double rho = accepted_limit_rad(*v, tr, phi, c);
        const Hi derived = v->design() == variants::Design::approx_dp
                               ? oracle::symmetric_pair_limit_rad(t, d, stretch_weight(tr, phi))
                               : ideal_rad;
        const double dr = derived.convert_to<double>();
        LambdaPoint p{deg, rho * to_rate, dr * to_rate, e / (dr * dr) + 0x1.0p-80 * 0.1 / dr};
        if (std::isnan(rho)) ++la.not_measurable;
        if (la.checked && !std::isnan(rho)) {  // a NaN point counts in not_measurable
          const double dev = std::abs(rho / dr - 1);
          la.max_rel_dev = std::max(la.max_rel_dev, dev);
          la.within_window = la.within_window && dev <= p.window_rel;
        }
        if (p.lambda_deg_s > la.worst_deg_s || k == 0) {
          la.worst_deg_s = p.lambda_deg_s;
          la.worst_outer_roll_deg = deg;
        }
        la.derived_worst_deg_s = std::max(la.derived_worst_deg_s, p.derived_deg_s);
        if (k < c.outer_roll_steps) {
          sum += p.lambda_deg_s;
          dsum += p.derived_deg_s;
        }
        if (k == 0) la.at0_deg_s = p.lambda_deg_s;
        if (k * 4 == c.outer_roll_steps) la.at90_deg_s = p.lambda_deg_s;
        la.points.push_back(p);
      }
      la.mean_deg_s = sum / c.outer_roll_steps;
      if (la.not_measurable > 0)
        la.worst_deg_s = la.worst_outer_roll_deg = la.mean_deg_s = std::nan("");
      la.derived_mean_deg_s = dsum / c.outer_roll_steps;
      out.push_back(std::move(la));
    }
  return out;
}

}  // namespace dpcheck::analysis
