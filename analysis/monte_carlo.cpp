#include "analysis/monte_carlo.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>

#include "analysis/random_stream.hpp"
#include "analysis/wilson.hpp"
#include "flight/hfp_lanes.hpp"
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
  int cell = 0;  ///< bin · cells_per_bin + where the rate fell inside the bin
  std::array<double, 4> gimbals{};
  std::array<V3, kLastSample + 1> samples{};  ///< only the indices some variant uses are set
};

TrialGeometry draw(const McConfig& c, const std::vector<int>& used, std::int64_t trial) {
  TrialGeometry g;
  TrialStream s(c.seed, static_cast<std::uint64_t>(trial), kGeometryStream);
  g.bin = static_cast<int>(trial % c.rate_bins);
  const double lmin = std::log(c.rate_min_deg_s), lmax = std::log(c.rate_max_deg_s);
  const double within = s.uniform();
  const int per_bin = cells_per_bin(c.rate_bins);
  g.cell = g.bin * per_bin + std::min(per_bin - 1, static_cast<int>(within * per_bin));
  const double rate = std::exp(lmin + (lmax - lmin) * (g.bin + within) / c.rate_bins);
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

/// One arithmetic: the variants' DP matrices and thresholds rounded once, then per batch of
/// trials the chains and every variant's decisions.
struct Arithmetic {
  virtual ~Arithmetic() = default;
  /// The trials g of one batch, with the ideal test's decision on each and whether its true
  /// angle lies outside the band.
  virtual void run(std::span<const TrialGeometry> g, std::span<const std::uint8_t> ideal,
                   std::span<const std::uint8_t> far, int arith, McCounts& out) const = 0;
};

/// x stored in T: the same type unchanged; a long hex value in the short format truncated
/// (the AP-101's STE of a long register).
template <class T, class C>
T stored_as(const C& x) {
  if constexpr (std::is_same_v<T, C>)
    return x;
  else {
    static_assert(std::is_same_v<T, variants::hfp32> && std::is_same_v<C, variants::hfp64>);
    return flight::to_short(x);  // the leading 6 digits: the truncation
  }
}

template <class T, class C>
variants::Mat3<T> stored_as(const variants::Mat3<C>& m) {
  variants::Mat3<T> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = stored_as<T>(m(i, j));
  return out;
}

/// The chain (and each variant's DP matrix) formed in C, the LOS test in T.
///
/// A batch goes through each step together: the chains of all its trials (in hfp32 the 3x3
/// products in lanes across trials, flight::lanes::matmul_each), then each variant's
/// decisions on all of them (Ops::decide with one chain a trial: in hfp32 the pieces'
/// lanes). Each step is the scalar routine's, bit for bit; a batch of one trial runs the
/// scalar routines throughout (McConfig::batch), which is what a batch is held to.
template <class T, class C = T>
struct ArithmeticIn final : Arithmetic {
  using M = variants::Mat3<C>;
  const McConfig& config;
  flight::Policy policy;
  C delta;
  variants::Thresholds<T> th;
  std::vector<M> dps;
  /// The first variant whose DP matrix comes from the same function (three of the four
  /// production variants use the small-angle matrix): from the same δ its matrix, and so its
  /// chain, is the same bit for bit, and a batch forms those chains once.
  std::vector<std::size_t> first_with_dp;
  std::vector<int> used_samples;
  // A batch's working arrays (an Arithmetic serves one run_trials, on one thread).
  /// The chains by first_with_dp, one a trial, stored in T.
  mutable std::vector<std::vector<variants::Mat3<T>>> chains;
  /// The rotations of each trial's gimbals, the inner gimbals' product, and a chain in C.
  mutable std::vector<M> rz, rx, ry, outer, inner, repeated_dp, chain;
  /// The samples in T, each converted once, by sample index then trial.
  mutable std::array<std::vector<variants::Vec3<T>>, kLastSample + 1> samples_in;
  mutable std::vector<std::uint8_t> decisions, interrupted;

  ArithmeticIn(const McConfig& c, const flight::Policy& p)
      : config(c), policy(p), delta(make_delta(c, policy)), th(make_th(c, policy)) {
    const flight::PolicyScope scope(policy);
    for (const auto* e : c.variants) {
      dps.push_back(e->ops<C>().dp(delta));
      std::size_t first = 0;
      while (c.variants[first]->ops<C>().dp != e->ops<C>().dp) ++first;
      first_with_dp.push_back(first);
      for (int sample : {e->first_sample, e->last_sample})
        if (std::find(used_samples.begin(), used_samples.end(), sample) == used_samples.end())
          used_samples.push_back(sample);
    }
    chains.resize(c.variants.size());
  }

  static C make_delta(const McConfig& c, const flight::Policy& p) {
    const flight::PolicyScope scope(p);
    return static_cast<C>(c.delta_rad);
  }
  static variants::Thresholds<T> make_th(const McConfig& c, const flight::Policy& p) {
    const flight::PolicyScope scope(p);
    return variants::make_thresholds<T>(c.tol12_decimal);
  }

  static variants::Vec3<T> in_t(const V3& a) {
    return {static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2])};
  }

  /// out[i] = a[i] * b[i], the scalar product (in hfp32 in lanes, bit for bit); out may be b.
  static void multiply(const std::vector<M>& a, const std::vector<M>& b, std::vector<M>& out) {
    if constexpr (std::is_same_v<C, variants::hfp32>) {
      flight::lanes::matmul_each(a, b, out);
    } else {
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = a[i] * b[i];
    }
  }

  /// The batch's chains: TNB_CL = Rz(az) · (Rx(ir) · Ry(p)) · (dp · Rx(or)), in the
  /// associations of geometry::inner_gimbals and geometry::tnb_cl, stored in T.
  void form_chains(std::span<const TrialGeometry> g) const {
    const std::size_t n = g.size();
    for (auto* a : {&rz, &rx, &ry, &outer, &inner, &repeated_dp, &chain}) a->resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      const auto r = geometry::resolvers(geometry::gimbals_in<C>(g[t].gimbals));
      rz[t] = geometry::rot_z(r.azimuth);
      rx[t] = geometry::rot_x(r.inner_roll);
      ry[t] = geometry::rot_y(r.pitch);
      outer[t] = geometry::rot_x(r.outer_roll);
    }
    multiply(rx, ry, inner);
    multiply(rz, inner, inner);
    for (std::size_t k = 0; k < config.variants.size(); ++k) {
      if (first_with_dp[k] != k) continue;
      std::fill(repeated_dp.begin(), repeated_dp.end(), dps[k]);
      multiply(repeated_dp, outer, chain);
      multiply(inner, chain, chain);
      chains[k].resize(n);
      for (std::size_t t = 0; t < n; ++t) chains[k][t] = stored_as<T>(chain[t]);
    }
  }

  /// One trial's decision as the flight code reaches it, or none: a program interrupt in the
  /// end points or the test (exponent overflow, divide by zero: flight/hfp.hpp) leaves the
  /// flight code no decision; the pair is not used, which counts as a rejection, and
  /// *interrupted is set. Only a candidate's defect can trap here: the measurement vectors
  /// are unit vectors.
  static bool decide_one(const variants::Ops<T>& o, const variants::Mat3<T>& chain,
                         const variants::Vec3<T>& first, const variants::Vec3<T>& last,
                         const variants::Thresholds<T>& th, bool* interrupted) {
    try {
      return o.accepts(o.endpoint(chain, first), o.endpoint(chain, last), th);
    } catch (const flight::ExponentOverflow&) {
      *interrupted = true;
    } catch (const flight::DivideByZero&) {
      *interrupted = true;
    }
    return false;
  }

  void run(std::span<const TrialGeometry> g, std::span<const std::uint8_t> ideal,
           std::span<const std::uint8_t> far, int arith, McCounts& out) const override {
    const flight::PolicyScope scope(policy);
    const std::size_t n = g.size();
    form_chains(g);
    for (int sample : used_samples) {
      samples_in[sample].resize(n);
      for (std::size_t t = 0; t < n; ++t) samples_in[sample][t] = in_t(g[t].samples[sample]);
    }
    decisions.resize(n);
    for (std::size_t k = 0; k < config.variants.size(); ++k) {
      const variants::Entry& e = *config.variants[k];
      const auto& o = e.ops<T>();
      const auto& ch = chains[first_with_dp[k]];
      const auto& u = samples_in[e.first_sample];
      const auto& v = samples_in[e.last_sample];
      interrupted.assign(n, 0);
      // The batch at once; if it takes an interrupt (a candidate's defect), trial by trial.
      bool trapped = false;
      try {
        o.decide(ch, u, v, th, decisions);
      } catch (const flight::ExponentOverflow&) {
        trapped = true;
      } catch (const flight::DivideByZero&) {
        trapped = true;
      }
      if (trapped)
        for (std::size_t t = 0; t < n; ++t) {
          bool stopped = false;
          decisions[t] = decide_one(o, ch[t], u[t], v[t], th, &stopped) ? 1 : 0;
          interrupted[t] = stopped ? 1 : 0;
        }
      for (std::size_t t = 0; t < n; ++t) {
        const bool accepts = decisions[t] != 0;
        const std::size_t at = out.at(arith, static_cast<int>(k), g[t].bin);
        if (interrupted[t]) ++out.interrupted[at];
        if (accepts) ++out.accepted[out.cell_at(arith, static_cast<int>(k), g[t].cell)];
        if (accepts != (ideal[t] != 0)) {
          ++(accepts ? out.excess : out.missed)[at];
          if (far[t]) ++(accepts ? out.far_excess : out.far_missed)[at];
        }
      }
    }
  }
};

std::unique_ptr<Arithmetic> arithmetic_for(const McArithmetic& a, const McConfig& c) {
  using properties::Scalar;
  if (a.los == Scalar::h32 && a.chain == Scalar::h64)
    return std::make_unique<ArithmeticIn<variants::hfp32, variants::hfp64>>(c, a.policy());
  if (a.los != a.chain)
    throw std::invalid_argument("Monte Carlo arithmetic '" + a.label +
                                "': a chain in another scalar than the test is supported only "
                                "as hfp64 for an hfp32 test");
  return properties::dispatch(a.los, [&](auto t) -> std::unique_ptr<Arithmetic> {
    return std::make_unique<ArithmeticIn<decltype(t)>>(c, a.policy());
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
  add(missed, o.missed);
  add(far_excess, o.far_excess);
  add(far_missed, o.far_missed);
  add(interrupted, o.interrupted);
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
  const auto curves = static_cast<std::size_t>(out.variants) * out.arithmetics;
  out.trials.assign(out.cells(), 0);
  out.ideal.assign(out.cells(), 0);
  out.near_limit.assign(out.bins, 0);
  out.accepted.assign(curves * out.cells(), 0);
  out.excess.assign(curves * out.bins, 0);
  out.missed.assign(curves * out.bins, 0);
  out.far_excess.assign(curves * out.bins, 0);
  out.far_missed.assign(curves * out.bins, 0);
  out.interrupted.assign(curves * out.bins, 0);
  if (begin == end) return out;

  std::set<int> used_set;
  for (const auto* e : c.variants) used_set.insert({e->first_sample, e->last_sample});
  used_set.insert({0, kLastSample});  // the ideal test's end points, samples 1 and 21
  const std::vector<int> used(used_set.begin(), used_set.end());
  std::vector<std::unique_ptr<Arithmetic>> arith;
  for (const McArithmetic& a : c.arithmetics) arith.push_back(arithmetic_for(a, c));
  const Fine limit = ideal_limit(c.tol12_decimal);
  const double limit_d = limit.convert_to<double>();

  const std::int64_t batch = std::max(1, c.batch);
  std::vector<TrialGeometry> g;
  std::vector<std::uint8_t> ideal, far;
  for (std::int64_t b = begin; b < end; b += batch) {
    g.clear();
    ideal.clear();
    far.clear();
    for (std::int64_t i = b; i < std::min(end, b + batch); ++i) {
      g.push_back(draw(c, used, i));
      const TrialGeometry& t = g.back();
      // The ideal test on the true angle between the noisy samples 1 and 21 (oracle's
      // atan2(|u×v|, u·v)). In double its relative error near the limit is below
      // 6√3 u / θ ≈ 5e-13 (the cross product of near-parallel unit vectors errs by a few u
      // absolute); within 1e-9 of the limit the angle is recomputed at 40 digits from the
      // same doubles, so the decision is the exact one.
      const oracle::RVec3<double> a{t.samples[0][0], t.samples[0][1], t.samples[0][2]};
      const oracle::RVec3<double> e{t.samples[kLastSample][0], t.samples[kLastSample][1],
                                    t.samples[kLastSample][2]};
      const double theta = oracle::angle_between(a, e);
      bool accepted = theta < limit_d;
      if (std::abs(theta - limit_d) <= 1e-9 * limit_d) {
        const oracle::RVec3<Fine> fa{Fine(a.x), Fine(a.y), Fine(a.z)};
        const oracle::RVec3<Fine> fe{Fine(e.x), Fine(e.y), Fine(e.z)};
        accepted = oracle::angle_between(fa, fe) < limit;
        ++out.near_limit[t.bin];
      }
      ++out.trials[t.cell];
      if (accepted) ++out.ideal[t.cell];
      ideal.push_back(accepted ? 1 : 0);
      // Outside the band the ideal decision is far from the limit; the double angle's error
      // (5e-13 relative) is far below any band a configuration can set (one step, 1.1e-2).
      far.push_back(std::abs(theta - limit_d) > c.band_rel * limit_d ? 1 : 0);
    }
    for (std::size_t k = 0; k < arith.size(); ++k)
      arith[k]->run(g, ideal, far, static_cast<int>(k), out);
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

/// Weighted least squares of p on (1, t, t²) over cells, t the log rate less x0, weights
/// the cells' trials; the sandwich covariance uses the fitted p's binomial variance.
struct QuadraticFit {
  std::array<double, 3> beta{};
  std::array<std::array<double, 3>, 3> cov{};
  bool ok = false;
};

bool solve3(std::array<std::array<double, 3>, 3> a, std::array<double, 3>& x,
            std::array<std::array<double, 3>, 3>* inverse) {
  // Gauss-Jordan with partial pivoting on [a | I], which also yields the inverse.
  std::array<std::array<double, 3>, 3> inv{};
  for (int i = 0; i < 3; ++i) inv[i][i] = 1;
  std::array<double, 3> b = x;
  for (int c = 0; c < 3; ++c) {
    int piv = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::abs(a[r][c]) > std::abs(a[piv][c])) piv = r;
    if (a[piv][c] == 0) return false;
    std::swap(a[c], a[piv]);
    std::swap(inv[c], inv[piv]);
    std::swap(b[c], b[piv]);
    const double d = a[c][c];
    for (int k = 0; k < 3; ++k) {
      a[c][k] /= d;
      inv[c][k] /= d;
    }
    b[c] /= d;
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int k = 0; k < 3; ++k) {
        a[r][k] -= f * a[c][k];
        inv[r][k] -= f * inv[c][k];
      }
      b[r] -= f * b[c];
    }
  }
  x = b;
  if (inverse) *inverse = inv;
  return true;
}

struct CellData {
  std::vector<double> x;  ///< log rate of the cell's centre
  const std::int64_t* n;
  const std::int64_t* k;
};

QuadraticFit fit_quadratic(const CellData& d, double x0, double half_width) {
  std::array<std::array<double, 3>, 3> xtwx{};
  std::array<double, 3> xtwy{};
  int used = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const double t = d.x[i] - x0;
    if (d.n[i] == 0 || std::abs(t) > half_width) continue;
    const std::array<double, 3> f{1, t, t * t};
    const double w = static_cast<double>(d.n[i]);
    const double p = static_cast<double>(d.k[i]) / w;
    for (int r = 0; r < 3; ++r) {
      xtwy[r] += w * f[r] * p;
      for (int c = 0; c < 3; ++c) xtwx[r][c] += w * f[r] * f[c];
    }
    ++used;
  }
  QuadraticFit q;
  std::array<std::array<double, 3>, 3> inv{};
  q.beta = xtwy;
  if (used < 4 || !solve3(xtwx, q.beta, &inv)) return q;
  // Meat: sum of n p(1 - p) f fᵀ with p the fitted value (clipped into [0, 1]).
  std::array<std::array<double, 3>, 3> meat{};
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const double t = d.x[i] - x0;
    if (d.n[i] == 0 || std::abs(t) > half_width) continue;
    const std::array<double, 3> f{1, t, t * t};
    const double p = std::clamp(q.beta[0] + q.beta[1] * t + q.beta[2] * t * t, 0.0, 1.0);
    const double v = static_cast<double>(d.n[i]) * p * (1 - p);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) meat[r][c] += v * f[r] * f[c];
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s += inv[r][i] * meat[i][j] * inv[j][c];
      q.cov[r][c] = s;
    }
  q.ok = true;
  return q;
}

/// The root of beta0 - 0.5 + beta1 t + beta2 t² nearest 0, by Newton from the linear root;
/// none where the curve stops falling on the way.
std::optional<double> half_root(const QuadraticFit& q) {
  const double g0 = q.beta[0] - 0.5;
  double t = -g0 / q.beta[1];
  for (int it = 0; it < 20; ++it) {
    const double dg = q.beta[1] + 2 * q.beta[2] * t;
    if (dg >= 0) return std::nullopt;
    t -= (g0 + q.beta[1] * t + q.beta[2] * t * t) / dg;
  }
  return t;
}

}  // namespace

Rate50 rate50_of(const McConfig& c, const std::int64_t* n, const std::int64_t* k) {
  const int per_bin = cells_per_bin(c.rate_bins), cells = c.rate_bins * per_bin;
  const double lmin = std::log(c.rate_min_deg_s), lmax = std::log(c.rate_max_deg_s);
  const double cell_width = (lmax - lmin) / cells, bin_width = cell_width * per_bin;
  CellData d{{}, n, k};
  for (int i = 0; i < cells; ++i) d.x.push_back(lmin + (i + 0.5) * cell_width);
  // A first crossing on the bins: the first bin at or above 50 % followed by one below.
  std::vector<double> p;
  for (int b = 0; b < c.rate_bins; ++b) {
    std::int64_t nb = 0, kb = 0;
    for (int j = b * per_bin; j < (b + 1) * per_bin; ++j) {
      nb += n[j];
      kb += k[j];
    }
    p.push_back(nb > 0 ? static_cast<double>(kb) / static_cast<double>(nb) : -1);
  }
  Rate50 r;
  double x0 = 0;
  bool found = false;
  for (int b = 1; b < c.rate_bins && !found; ++b)
    if (p[b - 1] >= 0.5 && p[b] >= 0 && p[b] < 0.5) {
      const double f = (p[b - 1] - 0.5) / (p[b - 1] - p[b]);
      x0 = lmin + (b - 0.5 + f) * bin_width;
      found = true;
    }
  if (!found) return r;
  // The window: where the curve falls from about 0.8 to 0.2, from a first fit over three
  // bins; never narrower than 8 cells nor wider than 8 bins. Two passes recentre it.
  double half = 1.5 * bin_width;
  double t = 0;
  QuadraticFit q;
  for (int pass = 0; pass < 3; ++pass) {
    q = fit_quadratic(d, x0, half);
    if (!q.ok || q.beta[1] >= 0) return r;
    const double slope = q.beta[1];
    const auto root = half_root(q);
    if (!root) return r;
    t = *root;
    if (std::abs(t) > half) return r;
    x0 += t;
    half = std::clamp(0.3 / -slope, 8 * cell_width, 8 * bin_width);
  }
  q = fit_quadratic(d, x0, half);
  if (!q.ok) return r;
  const auto root = half_root(q);
  if (!root) return r;
  t = *root;
  // Delta method: dt/dbeta = -(1, t, t²) / (beta1 + 2 beta2 t).
  const double dg = q.beta[1] + 2 * q.beta[2] * t;
  const std::array<double, 3> jac{-1 / dg, -t / dg, -t * t / dg};
  double var = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) var += jac[i] * q.cov[i][j] * jac[j];
  r.rate_deg_s = std::exp(x0 + t);
  r.se_deg_s = r.rate_deg_s * std::sqrt(std::max(0.0, var));
  for (std::size_t i = 0; i < d.x.size(); ++i)
    if (n[i] > 0 && std::abs(d.x[i] - x0) <= half) ++r.cells_used;
  return r;
}

Fraction stratified_fraction(const std::vector<std::int64_t>& k,
                             const std::vector<std::int64_t>& n) {
  Fraction f;
  std::int64_t total = 0;
  bool every_bin_has_two = !n.empty();
  for (std::size_t b = 0; b < n.size(); ++b) {
    f.count += k[b];
    total += n[b];
    every_bin_has_two = every_bin_has_two && n[b] >= 2;
  }
  if (!every_bin_has_two || f.count < 10 || total - f.count < 10) {
    const Proportion w = wilson(f.count, total);
    f.p = w.p;
    f.lo = w.lo;
    f.hi = w.hi;
    return f;
  }
  // Bins are strata of equal probability (equal log width under the log-uniform rates):
  // the estimate is the mean of the bins' proportions, its variance the mean of their
  // binomial variances over the bin count (unbiased, n_b - 1).
  const double bins = static_cast<double>(n.size());
  double mean = 0, var = 0;
  for (std::size_t b = 0; b < n.size(); ++b) {
    const double nb = static_cast<double>(n[b]), pb = static_cast<double>(k[b]) / nb;
    mean += pb / bins;
    var += pb * (1 - pb) / (nb - 1) / (bins * bins);
  }
  const double half = kZ95 * std::sqrt(var);
  f.p = mean;
  f.lo = std::max(0.0, mean - half);
  f.hi = std::min(1.0, mean + half);
  f.stratified = true;
  return f;
}

namespace {

/// Per-bin counts of one curve: excess, missed, far excess, far missed, interrupted
/// (nullptr: the ideal).
struct BinCounts {
  const std::int64_t *excess = nullptr, *missed = nullptr, *far_excess = nullptr,
                     *far_missed = nullptr, *interrupted = nullptr;
};

AcceptanceCurve curve_of(const McConfig& c, const McCounts& n, const std::int64_t* accepted,
                         const BinCounts& d) {
  AcceptanceCurve cv;
  std::vector<std::int64_t> bin_n, bin_k, bin_e, bin_m, bin_fe, bin_fm;
  for (int b = 0; b < n.bins; ++b) {
    std::int64_t nb = 0, kb = 0;
    const int per_bin = cells_per_bin(n.bins);
    for (int j = b * per_bin; j < (b + 1) * per_bin; ++j) {
      nb += n.trials[j];
      kb += accepted[j];
    }
    const Proportion p = wilson(kb, nb);
    cv.points.push_back({bin_centre_deg_s(c, b), nb, kb, p.p, p.lo, p.hi});
    bin_n.push_back(nb);
    bin_k.push_back(kb);
    bin_e.push_back(d.excess ? d.excess[b] : 0);
    bin_m.push_back(d.missed ? d.missed[b] : 0);
    bin_fe.push_back(d.far_excess ? d.far_excess[b] : 0);
    bin_fm.push_back(d.far_missed ? d.far_missed[b] : 0);
    if (d.interrupted) cv.interrupted += d.interrupted[b];
  }
  cv.rate50 = rate50_of(c, n.trials.data(), accepted);
  cv.debris = stratified_fraction(bin_k, bin_n);
  cv.excess = stratified_fraction(bin_e, bin_n);
  cv.missed = stratified_fraction(bin_m, bin_n);
  cv.far_excess = stratified_fraction(bin_fe, bin_n);
  cv.far_missed = stratified_fraction(bin_fm, bin_n);
  cv.differing = cv.excess.count + cv.missed.count;
  return cv;
}

}  // namespace

McSummary summarise(const McConfig& c, const McCounts& n) {
  McSummary s;
  for (int b = 0; b < n.bins; ++b) s.near_limit += n.near_limit[b];
  for (const std::int64_t t : n.trials) s.trials += t;
  AcceptanceCurve ideal = curve_of(c, n, n.ideal.data(), {});
  ideal.variant = "ideal";
  ideal.arithmetic = "oracle";
  ideal.ratio_to_ideal = 1;
  s.curves.push_back(ideal);
  const double r0 = ideal.rate50.rate_deg_s, s0 = ideal.rate50.se_deg_s;
  for (int a = 0; a < n.arithmetics; ++a)
    for (int v = 0; v < n.variants; ++v) {
      const std::size_t at = n.at(a, v, 0);
      AcceptanceCurve cv =
          curve_of(c, n, n.accepted.data() + n.cell_at(a, v, 0),
                   {n.excess.data() + at, n.missed.data() + at, n.far_excess.data() + at,
                    n.far_missed.data() + at, n.interrupted.data() + at});
      cv.variant = std::string(c.variants[v]->name);
      cv.arithmetic = c.arithmetics[a].label;
      const double r1 = cv.rate50.rate_deg_s, s1 = cv.rate50.se_deg_s;
      if (r0 > 0 && r1 > 0) {
        cv.ratio_to_ideal = r1 / r0;
        cv.ratio_se = cv.ratio_to_ideal * std::sqrt((s1 / r1) * (s1 / r1) + (s0 / r0) * (s0 / r0));
      }
      s.curves.push_back(std::move(cv));
    }
  return s;
}

}  // namespace dpcheck::analysis
