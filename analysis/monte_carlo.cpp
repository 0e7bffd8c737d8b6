#include "analysis/monte_carlo.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <set>
#include <stdexcept>

#include "analysis/random_stream.hpp"
#include "analysis/wilson.hpp"
#include "geometry/chain.hpp"
#include "geometry/trackers.hpp"
#include "oracle/backends.hpp"
#include "oracle/exact.hpp"
#include "oracle/real_vec.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::analysis {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180;
constexpr double kArcsec = kRadPerDeg / 3600;
constexpr int kLastSample = 20;  // 21 samples, 0-based

// Sub-streams of a trial: its geometry, then one per sample's noise.
constexpr std::uint64_t kGeometryStream = 0;
constexpr std::uint64_t kNoiseStream = 1;

using V3 = std::array<double, 3>;

struct TrialGeometry {
  int bin = 0;
  std::array<double, 4> gimbals{};
  std::array<V3, kLastSample + 1> samples{};  ///< only the indices some variant uses are set
};

TrialGeometry draw(const McConfig& c, const std::vector<int>& used, std::int64_t trial) {
  TrialGeometry g;
  TrialStream s(c.seed, static_cast<std::uint64_t>(trial), kGeometryStream);
  g.bin = static_cast<int>(trial % c.rate_bins);
  const double lmin = std::log(c.rate_min_deg_s), lmax = std::log(c.rate_max_deg_s);
  const double rate = std::exp(lmin + (lmax - lmin) * (g.bin + s.uniform()) / c.rate_bins);
  const geometry::Tracker tracker =
      (s.next() & 1) ? geometry::Tracker::minus_z : geometry::Tracker::minus_y;
  g.gimbals = {kPi * (2 * s.uniform() - 1), kPi * (2 * s.uniform() - 1),
               c.inner_roll_max_deg * kRadPerDeg * (2 * s.uniform() - 1),
               kPi * (2 * s.uniform() - 1)};
  // The track: length rate × interval in the tangent plane, a random direction, its middle
  // uniform over the part of the field that keeps the whole track inside.
  const double length = rate * kRadPerDeg * c.interval_s, psi = 2 * kPi * s.uniform();
  const double dh = std::cos(psi) * length, dv = std::sin(psi) * length;
  auto middle = [&](double extent) {
    const double room = geometry::kHalfFieldRad - std::abs(extent) / 2;
    const double u = s.uniform();
    return room > 0 ? room * (2 * u - 1) : 0.0;
  };
  const double mh = middle(dh), mv = middle(dv);
  const double sigma = c.sigma_arcsec * kArcsec;
  for (int k : used) {
    TrialStream noise(c.seed, static_cast<std::uint64_t>(trial), kNoiseStream + k);
    const double tau = static_cast<double>(k) / kLastSample - 0.5;
    const double h = mh + tau * dh + sigma * noise.normal();
    const double v = mv + tau * dv + sigma * noise.normal();
    g.samples[k] = geometry::measurement(tracker, h, v);
  }
  return g;
}

/// One arithmetic: the variants' DP matrices and thresholds rounded once, then per trial
/// the chain and every variant's decision.
struct Arithmetic {
  virtual ~Arithmetic() = default;
  virtual void run(const TrialGeometry& g, int arith, McCounts& out, bool ideal) const = 0;
};

template <class T>
struct ArithmeticIn final : Arithmetic {
  const McConfig& config;
  T delta;
  variants::Thresholds<T> th;
  std::vector<variants::Mat3<T>> dps;

  explicit ArithmeticIn(const McConfig& c)
      : config(c),
        delta(static_cast<T>(c.delta_rad)),
        th(variants::make_thresholds<T>(c.tol12_decimal)) {
    for (const auto* e : c.variants) dps.push_back(e->ops<T>().dp(delta));
  }

  static variants::Vec3<T> in_t(const V3& a) {
    return {static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2])};
  }

  void run(const TrialGeometry& g, int arith, McCounts& out, bool ideal) const override {
    const auto r = geometry::resolvers(geometry::gimbals_in<T>(g.gimbals));
    const variants::Mat3<T> inner = geometry::inner_gimbals(r);
    const variants::Mat3<T> outer = geometry::rot_x(r.outer_roll);
    for (std::size_t k = 0; k < config.variants.size(); ++k) {
      const variants::Entry& e = *config.variants[k];
      const auto& o = e.ops<T>();
      // The same association as geometry::tnb_cl: inner · (dp · outer).
      const variants::Mat3<T> skewed = dps[k] * outer;
      const variants::Mat3<T> chain = inner * skewed;
      const auto u = o.endpoint(chain, in_t(g.samples[e.first_sample]));
      const auto v = o.endpoint(chain, in_t(g.samples[e.last_sample]));
      if (o.accepts(u, v, th)) {
        const std::size_t at = out.at(arith, static_cast<int>(k), g.bin);
        ++out.accepted[at];
        if (!ideal) ++out.excess[at];
      }
    }
  }
};

std::unique_ptr<Arithmetic> arithmetic_for(properties::Scalar s, const McConfig& c) {
  return properties::dispatch(s, [&](auto t) -> std::unique_ptr<Arithmetic> {
    return std::make_unique<ArithmeticIn<decltype(t)>>(c);
  });
}

using Fine = oracle::MpfrRung<0>;  // 40 digits

/// The ideal test's limit acos(TOL12), from the exact decimal, at 40 digits.
Fine ideal_limit(const std::string& tol12) {
  const Fine t = oracle::Exact::parse_decimal(tol12)->to<Fine>();
  return 2 * asin(sqrt((1 - t) / 2));  // acos without the cancellation near 1
}

}  // namespace

McCounts& McCounts::operator+=(const McCounts& o) {
  if (o.bins != bins || o.variants != variants || o.arithmetics != arithmetics)
    throw std::invalid_argument("McCounts: merging counts of different shapes");
  auto add = [](std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
  };
  add(trials, o.trials);
  add(ideal, o.ideal);
  add(accepted, o.accepted);
  add(excess, o.excess);
  add(near_limit, o.near_limit);
  return *this;
}

McCounts run_trials(const McConfig& c, std::int64_t begin, std::int64_t end) {
  if (c.rate_bins < 1 || begin < 0 || end < begin)
    throw std::invalid_argument("run_trials: bad range or bins");
  McCounts out;
  out.bins = c.rate_bins;
  out.variants = static_cast<int>(c.variants.size());
  out.arithmetics = static_cast<int>(c.arithmetics.size());
  const auto cells = static_cast<std::size_t>(out.bins) * out.variants * out.arithmetics;
  out.trials.assign(out.bins, 0);
  out.ideal.assign(out.bins, 0);
  out.near_limit.assign(out.bins, 0);
  out.accepted.assign(cells, 0);
  out.excess.assign(cells, 0);
  if (begin == end) return out;

  std::set<int> used_set;
  for (const auto* e : c.variants) used_set.insert({e->first_sample, e->last_sample});
  used_set.insert({0, kLastSample});  // the ideal test's end points, samples 1 and 21
  const std::vector<int> used(used_set.begin(), used_set.end());
  std::vector<std::unique_ptr<Arithmetic>> arith;
  for (properties::Scalar s : c.arithmetics) arith.push_back(arithmetic_for(s, c));
  const Fine limit = ideal_limit(c.tol12_decimal);
  const double limit_d = limit.convert_to<double>();

  for (std::int64_t i = begin; i < end; ++i) {
    const TrialGeometry g = draw(c, used, i);
    // The ideal test on the true angle between the noisy samples 1 and 21 (oracle's
    // atan2(|u×v|, u·v)). In double its relative error near the limit is below
    // 6√3 u / θ ≈ 5e-13 (the cross product of near-parallel unit vectors errs by a few u
    // absolute); within 1e-9 of the limit the angle is recomputed at 40 digits from the
    // same doubles, so the decision is the exact one.
    const oracle::RVec3<double> a{g.samples[0][0], g.samples[0][1], g.samples[0][2]};
    const oracle::RVec3<double> b{g.samples[kLastSample][0], g.samples[kLastSample][1],
                                  g.samples[kLastSample][2]};
    const double theta = oracle::angle_between(a, b);
    bool ideal = theta < limit_d;
    if (std::abs(theta - limit_d) <= 1e-9 * limit_d) {
      const oracle::RVec3<Fine> fa{Fine(a.x), Fine(a.y), Fine(a.z)};
      const oracle::RVec3<Fine> fb{Fine(b.x), Fine(b.y), Fine(b.z)};
      ideal = oracle::angle_between(fa, fb) < limit;
      ++out.near_limit[g.bin];
    }
    ++out.trials[g.bin];
    if (ideal) ++out.ideal[g.bin];
    for (std::size_t k = 0; k < arith.size(); ++k)
      arith[k]->run(g, static_cast<int>(k), out, ideal);
  }
  return out;
}

double bin_low_deg_s(const McConfig& c, int bin) {
  const double lmin = std::log(c.rate_min_deg_s), lmax = std::log(c.rate_max_deg_s);
  return std::exp(lmin + (lmax - lmin) * bin / c.rate_bins);
}

double bin_centre_deg_s(const McConfig& c, int bin) {
  return std::sqrt(bin_low_deg_s(c, bin) * bin_low_deg_s(c, bin + 1));
}

namespace {

AcceptanceCurve curve_of(const McConfig& c, const McCounts& n, const std::int64_t* accepted,
                         const std::int64_t* excess) {
  AcceptanceCurve cv;
  std::int64_t total = 0, acc = 0, exc = 0;
  for (int b = 0; b < n.bins; ++b) {
    const Proportion p = wilson(accepted[b], n.trials[b]);
    cv.points.push_back({bin_centre_deg_s(c, b), n.trials[b], accepted[b], p.p, p.lo, p.hi});
    total += n.trials[b];
    acc += accepted[b];
    exc += excess ? excess[b] : 0;
  }
  for (std::size_t b = 1; b < cv.points.size(); ++b) {
    const auto &l = cv.points[b - 1], &h = cv.points[b];
    if (l.p >= 0.5 && h.p < 0.5) {
      const double f = (l.p - 0.5) / (l.p - h.p);
      cv.rate50_deg_s =
          std::exp(std::log(l.rate_deg_s) + f * (std::log(h.rate_deg_s) - std::log(l.rate_deg_s)));
      break;
    }
  }
  // Equal trials per bin of equal log width, rates log-uniform inside each: the pooled
  // fraction is the acceptance of the log-uniform debris distribution.
  const Proportion d = wilson(acc, total), e = wilson(exc, total);
  cv.debris_fraction = d.p;
  cv.debris_lo = d.lo;
  cv.debris_hi = d.hi;
  cv.excess_fraction = e.p;
  cv.excess_lo = e.lo;
  cv.excess_hi = e.hi;
  return cv;
}

}  // namespace

McSummary summarise(const McConfig& c, const McCounts& n) {
  McSummary s;
  for (int b = 0; b < n.bins; ++b) {
    s.trials += n.trials[b];
    s.near_limit += n.near_limit[b];
  }
  AcceptanceCurve ideal = curve_of(c, n, n.ideal.data(), nullptr);
  ideal.variant = "ideal";
  ideal.arithmetic = "oracle";
  ideal.ratio_to_ideal = 1;
  s.curves.push_back(ideal);
  for (int a = 0; a < n.arithmetics; ++a)
    for (int v = 0; v < n.variants; ++v) {
      AcceptanceCurve cv =
          curve_of(c, n, n.accepted.data() + n.at(a, v, 0), n.excess.data() + n.at(a, v, 0));
      cv.variant = std::string(c.variants[v]->name);
      cv.arithmetic = std::string(properties::name(c.arithmetics[a]));
      cv.ratio_to_ideal = ideal.rate50_deg_s > 0 ? cv.rate50_deg_s / ideal.rate50_deg_s : 0;
      s.curves.push_back(std::move(cv));
    }
  return s;
}

}  // namespace dpcheck::analysis
