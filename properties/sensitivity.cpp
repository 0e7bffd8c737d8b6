#include "properties/sensitivity.hpp"

#include <boost/math/constants/constants.hpp>
#include <limits>

#include "flight/hfp.hpp"
#include "properties/scalar_units.hpp"
#include "variants/decimal.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::properties {

namespace {

/// The variant's decision with its DP matrix built once: exact_dp's matrix costs two
/// transcendental calls, which would otherwise dominate the Mp measurement.
template <class T>
class Decider {
 public:
  Decider(const variants::Entry& e, const T& delta, const variants::Thresholds<T>& th)
      : ops_(e.ops<T>()), dp_(ops_.dp(delta)), th_(th) {}

  bool operator()(const Mp& theta) const {
    using std::cos;
    using std::sin;
    const variants::Vec3<T> u(T(1), T(0), T(0));
    // One rounding from the exact geometry into T; Boost's conversion from cpp_bin_float
    // to a built-in floating type rounds to nearest once.
    const variants::Vec3<T> v(variants::from_mp<T>(cos(theta)), variants::from_mp<T>(sin(theta)),
                              T(0));
    return ops_.accepts(ops_.endpoint(dp_, u), ops_.endpoint(dp_, v), th_);
  }

 private:
  const variants::Ops<T>& ops_;
  variants::Mat3<T> dp_;
  variants::Thresholds<T> th_;
};

template <class T>
void scan_side(const Decider<T>& accepts, LambdaMeasurement& m, const Mp& theta, bool below) {
  ++m.scan_points;
  const bool a = accepts(theta);
  if (below && !a) {
    ++m.scan_violations;
    if (theta < m.lowest_reject) m.lowest_reject = theta;
  } else if (!below && a) {
    ++m.scan_violations;
    if (theta > m.highest_accept) m.highest_accept = theta;
  }
}

}  // namespace

Mp rad_over_interval_to_deg_s(const Mp& theta_rad, const Mp& interval_s) {
  return theta_rad * Mp(180) / (boost::math::constants::pi<Mp>() * interval_s);
}

template <class T>
bool accepts_at(const variants::Entry& e, const T& delta, const variants::Thresholds<T>& th,
                const Mp& theta) {
  return Decider<T>(e, delta, th)(theta);
}

namespace {

LambdaMeasurement interrupted(const char* what) {
  LambdaMeasurement m;
  m.note = std::string("the AP-101 takes a program interrupt: ") + what;
  return m;
}

template <class T>
LambdaMeasurement measure_unguarded(const variants::Entry& e, const std::string& delta_decimal,
                                    const std::string& tol12_decimal,
                                    const std::string& interval_decimal, const ScanOptions& scan) {
  const Decider<T> accepts(e, variants::from_decimal<T>(delta_decimal),
                           variants::make_thresholds<T>(tol12_decimal));
  LambdaMeasurement m;
  m.interval_s = Mp(interval_decimal);
  m.theta_lo = Mp(0);
  // Up to π/2 both tests are monotone in exact arithmetic (cos falls, sin rises, U·V > 0),
  // so the bracket holds one boundary unless rounding adds more near it.
  m.theta_hi = boost::math::constants::half_pi<Mp>();
  if (!accepts(m.theta_lo) || accepts(m.theta_hi)) {
    m.note = "bracket does not hold: expected accept at 0 rad and reject at pi/2 rad";
    return m;
  }
  // The finest relative spacing of T: bisection and the fine scan resolve every input step.
  const Mp u = finest_relative_step<T>();
  constexpr int max_iterations = 400;  // Mp needs about 180 from π/2 down to its own ulp
  while (m.iterations < max_iterations && m.theta_hi - m.theta_lo > m.theta_hi * u / 1024) {
    const Mp mid = (m.theta_lo + m.theta_hi) / 2;
    if (mid <= m.theta_lo || mid >= m.theta_hi) break;  // adjacent in Mp
    (accepts(mid) ? m.theta_lo : m.theta_hi) = mid;
    ++m.iterations;
  }
  // The invariant holds by construction; re-deciding both ends catches a decision that is
  // not a function of θ alone (e.g. excess precision leaking in from registers).
  if (!accepts(m.theta_lo) || accepts(m.theta_hi)) {
    m.note = "accept decision not reproducible at the bracket ends";
    return m;
  }
  m.theta_star = (m.theta_lo + m.theta_hi) / 2;
  m.lambda_deg_s = rad_over_interval_to_deg_s(m.theta_star, m.interval_s);
  m.lambda_deg_s_value = static_cast<double>(m.lambda_deg_s);

  m.lowest_reject = m.theta_hi;
  m.highest_accept = m.theta_lo;
  const Mp fine = m.theta_star * u;
  for (int k = 1; k <= scan.fine_steps; ++k) {
    scan_side(accepts, m, m.theta_lo - fine * k, true);
    scan_side(accepts, m, m.theta_hi + fine * k, false);
  }
  if (scan.coarse_points > 0 && scan.coarse_rel_halfwidth > 0) {
    const Mp w = m.theta_star * Mp(scan.coarse_rel_halfwidth);
    for (int k = 1; k <= scan.coarse_points; ++k) {
      const Mp off = w * k / scan.coarse_points;
      if (m.theta_lo - off > 0) scan_side(accepts, m, m.theta_lo - off, true);
      scan_side(accepts, m, m.theta_hi + off, false);
    }
  }
  m.ok = true;
  return m;
}

}  // namespace

template <class T>
LambdaMeasurement measure_lambda(const variants::Entry& e, const std::string& delta_decimal,
                                 const std::string& tol12_decimal,
                                 const std::string& interval_decimal, const ScanOptions& scan) {
  // In the AP-101's arithmetic an exponent overflow or a divide by zero is a program
  // interrupt (flight/hfp.hpp): the variant's test has no result there, so its λ cannot be
  // measured. That is the variant's defect, reported as such, never the harness's error.
  try {
    return measure_unguarded<T>(e, delta_decimal, tol12_decimal, interval_decimal, scan);
  } catch (const flight::ExponentOverflow& x) {
    return interrupted(x.what());
  } catch (const flight::DivideByZero& x) {
    return interrupted(x.what());
  }
}

#define DPCHECK_INSTANTIATE(T)                                                                  \
  template bool accepts_at<T>(const variants::Entry&, const T&, const variants::Thresholds<T>&, \
                              const Mp&);                                                       \
  template LambdaMeasurement measure_lambda<T>(const variants::Entry&, const std::string&,      \
                                               const std::string&, const std::string&,          \
                                               const ScanOptions&);
DPCHECK_INSTANTIATE(float)
DPCHECK_INSTANTIATE(double)
DPCHECK_INSTANTIATE(long double)
DPCHECK_INSTANTIATE(Mp)
DPCHECK_INSTANTIATE(variants::hfp32)
DPCHECK_INSTANTIATE(variants::hfp64)
#undef DPCHECK_INSTANTIATE

}  // namespace dpcheck::properties
