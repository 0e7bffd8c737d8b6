#include "analysis/memo_searches.hpp"

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "oracle/memo_equations.hpp"
#include "oracle/real_vec.hpp"
#include "properties/scalar_units.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::analysis {

namespace {

using R = TruthReal;

oracle::RVec3<R> to_truth_vec(const variants::Vec3<Mp>& v) {
  return {to_truth(v[0]), to_truth(v[1]), to_truth(v[2])};
}

/// One variant's alignment error with its DP matrix and the exact δ set up once.
class AlignmentProbe {
 public:
  AlignmentProbe(const variants::Entry& e, const std::string& delta_decimal)
      : ops_(e.ops<Mp>()),
        dp_(ops_.dp(variants::from_decimal<Mp>(delta_decimal))),
        delta_(delta_decimal) {}

  R operator()(const variants::Vec3<Mp>& v) const {
    const oracle::RVec3<R> truth = oracle::eq::exact_dp(delta_, to_truth_vec(v));
    return oracle::angle_between(to_truth_vec(ops_.alignment(dp_, v)), truth);
  }

 private:
  const variants::Ops<Mp>& ops_;
  variants::Mat3<Mp> dp_;
  R delta_;
};

variants::Vec3<Mp> at_elevation(const Mp& phi) { return {cos(phi), Mp(0), sin(phi)}; }

}  // namespace

TruthReal alignment_error(const variants::Entry& e, const std::string& delta_decimal,
                          const variants::Vec3<Mp>& v) {
  return AlignmentProbe(e, delta_decimal)(v);
}

ElevationMax max_alignment_error(const variants::Entry& e, const std::string& delta_decimal) {
  const AlignmentProbe probe(e, delta_decimal);
  const Mp inv_phi = (sqrt(Mp(5)) - 1) / 2;
  const Mp width_stop = ldexp(Mp(1), -80);
  Mp a = 0, b = boost::math::constants::half_pi<Mp>();
  Mp x1 = b - inv_phi * (b - a), x2 = a + inv_phi * (b - a);
  R f1 = probe(at_elevation(x1)), f2 = probe(at_elevation(x2));
  ElevationMax best{f1 >= f2 ? x1 : x2, f1 >= f2 ? f1 : f2};
  while (b - a > width_stop) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + inv_phi * (b - a);
      f2 = probe(at_elevation(x2));
      if (f2 > best.error_rad) best = {x2, f2};
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - inv_phi * (b - a);
      f1 = probe(at_elevation(x1));
      if (f1 > best.error_rad) best = {x1, f1};
    }
  }
  return best;
}

namespace {

/// largest_angle_read_as_zero with the variant run in T: the true end points are built in
/// mp50 and rounded once into T, as measured vectors reach the flight computer.
template <class T>
Mp largest_angle_read_as_zero_in(const variants::Entry& e, const std::string& delta_decimal,
                                 LosGeometry g) {
  if (e.kind() != variants::LosKind::cosine)
    throw std::invalid_argument("largest_angle_read_as_zero: " + std::string(e.name) +
                                " does not compute a cosine");
  const variants::Ops<T>& o = e.ops<T>();
  const Mp delta = variants::from_decimal<Mp>(delta_decimal);
  // Without a stretch only rounding reads an angle as zero: nothing of the DP matrix to see.
  if (delta == 0) return Mp(0);
  const variants::Mat3<T> m = o.dp(variants::from_decimal<T>(delta_decimal));
  auto in_t = [](const variants::Vec3<Mp>& x) {
    return variants::Vec3<T>{variants::from_mp<T>(x[0]), variants::from_mp<T>(x[1]),
                             variants::from_mp<T>(x[2])};
  };
  auto reads_zero = [&](const Mp& rho) {
    variants::Vec3<Mp> u, v;
    if (g == LosGeometry::memo_plane) {
      u = {Mp(1), Mp(0), Mp(0)};
      v = {cos(rho), sin(rho), Mp(0)};
    } else {
      const Mp c = cos(rho / 2), s = sin(rho / 2);
      u = {c, Mp(0), s};
      v = {c, Mp(0), -s};
    }
    return o.los_value(o.endpoint(m, in_t(u)), o.endpoint(m, in_t(v))) >= T(1);
  };
  Mp lo = 0, hi = boost::math::constants::half_pi<Mp>();
  if (!reads_zero(lo)) return Mp(0);  // not even parallel end points read above 1
  // The smallest angle T can tell from 0 at the input: its cosine is the value below 1. If
  // that already reads as non-zero, only exactly parallel end points read as zero (the
  // stretch is smaller than T's resolution), and the bisection would return its own floor.
  if constexpr (!std::is_same_v<T, Mp>) {
    const long double gap = static_cast<long double>(T(1) - properties::step_down(T(1)));
    if (!reads_zero(sqrt(2 * Mp(gap)))) return Mp(0);
  }
  if (reads_zero(hi))
    throw std::runtime_error("largest_angle_read_as_zero: " + std::string(e.name) +
                             " reads a right angle as zero");
  const Mp eps = std::numeric_limits<Mp>::epsilon();
  for (int i = 0; i < 400 && hi - lo > hi * eps; ++i) {
    const Mp mid = (lo + hi) / 2;
    if (mid <= lo || mid >= hi) break;
    (reads_zero(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

Mp largest_angle_read_as_zero(const variants::Entry& e, const std::string& delta_decimal,
                              LosGeometry g) {
  return largest_angle_read_as_zero_in<Mp>(e, delta_decimal, g);
}

Mp largest_angle_read_as_zero_hfp32(const variants::Entry& e, const std::string& delta_decimal,
                                    LosGeometry g) {
  return largest_angle_read_as_zero_in<variants::hfp32>(e, delta_decimal, g);
}

}  // namespace dpcheck::analysis
