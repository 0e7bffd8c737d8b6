#include "verify/simulation.hpp"

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "oracle/real_vec.hpp"
#include "properties/seed_hash.hpp"
#include "reports/number_format.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"
#include "verify/require_certified.hpp"

namespace dpcheck::verify {

namespace {

oracle::Exact exact(const std::string& text, const char* what) {
  const auto x = oracle::Exact::parse_decimal(text);
  if (!x) throw std::invalid_argument(std::string(what) + ": '" + text + "' is not a decimal");
  return *x;
}

/// Decimal text of x to 15 significant digits, trailing zeros of the mantissa dropped.
std::string decimal_text(const Mp& x) {
  if (x == 0) return "0";
  std::string s = x.str(14, std::ios_base::scientific);  // 14 after the point
  const auto e = s.find('e');
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + s.substr(e);
}

double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

oracle::Tolerance tolerance_of(const TolCaseConfig& tc) {
  oracle::Tolerance t;
  if (tc.tol12) t.tol12 = exact(*tc.tol12, "tol12");
  if (tc.lambda_ideal_deg_s) t.lambda_ideal_deg_s = exact(*tc.lambda_ideal_deg_s, "lambda_ideal");
  return t;
}

oracle::MemoAnswer memo_at(const std::string& delta_decimal, const TolCaseConfig& tc,
                           const std::string& interval_s) {
  return oracle::memo(oracle::MemoQuery{exact(delta_decimal, "delta"), tolerance_of(tc),
                                        exact(interval_s, "interval"), kOracleDigits});
}

std::string tol12_decimal(const TolCaseConfig& tc, const std::string& interval_s) {
  if (tc.tol12) return *tc.tol12;
  return certified(memo_at("0", tc, interval_s).tol12, "TOL12").decimal;
}

std::vector<std::string> linear_delta_grid(const std::string& delta_max, int n) {
  if (n < 2) throw std::invalid_argument("a delta grid needs at least 2 points");
  const Mp hi(delta_max);
  std::vector<std::string> g;
  for (int k = 0; k < n - 1; ++k) g.push_back(decimal_text(hi * k / (n - 1)));
  g.push_back(delta_max);  // the configured text itself: the last point is exact
  return g;
}

std::vector<std::string> log_delta_grid(const std::string& delta_max, int n) {
  if (n < 2) throw std::invalid_argument("a delta grid needs at least 2 points");
  const Mp hi(delta_max);
  std::vector<std::string> g;
  for (int k = 0; k < n - 1; ++k) {
    const Mp decades = Mp(kLogDecades) * (n - 1 - k) / (n - 1);
    g.push_back(decimal_text(hi * pow(Mp(10), -decades)));
  }
  g.push_back(delta_max);
  return g;
}

double PairSampler::uniform01() { return static_cast<double>(gen_() >> 11) * 0x1p-53; }

MpVec PairSampler::unit_vector() {
  for (;;) {
    const std::array<double, 3> p{2 * uniform01() - 1, 2 * uniform01() - 1, 2 * uniform01() - 1};
    const double r2 = dot3(p, p);  // exact enough to decide: it only selects, never scales
    // Inside the ball the direction is uniform; the inner cut keeps it away from the
    // origin and, being spherical, keeps it uniform.
    if (r2 > 1 || r2 < 1.0 / 16) continue;
    const MpVec m{Mp(p[0]), Mp(p[1]), Mp(p[2])};
    const Mp n = sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    return {m[0] / n, m[1] / n, m[2] / n};
  }
}

MpVec PairSampler::perpendicular(const MpVec& u) {
  for (;;) {
    // The projection of a uniform direction onto u's normal plane is uniform in angle
    // around u by symmetry; rejecting short projections is symmetric too.
    const MpVec w = unit_vector();
    const Mp d = w[0] * u[0] + w[1] * u[1] + w[2] * u[2];
    const MpVec p{w[0] - d * u[0], w[1] - d * u[1], w[2] - d * u[2]};
    const Mp n2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    if (n2 < Mp(1) / 16) continue;
    const Mp n = sqrt(n2);
    return {p[0] / n, p[1] / n, p[2] / n};
  }
}

MpVec PairSampler::turned(const MpVec& u, const MpVec& w, const Mp& rho) {
  const Mp c = cos(rho), s = sin(rho);
  return {c * u[0] + s * w[0], c * u[1] + s * w[1], c * u[2] + s * w[2]};
}

std::array<double, 3> to_double(const MpVec& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}

std::uint64_t analysis_seed(std::uint64_t run_seed, std::string_view analysis) {
  return properties::mix_seed(run_seed, {analysis});
}

TruthReal to_truth(const Mp& x) {
  // Mp's mantissa (std::numeric_limits<Mp>::digits bits) in 64-bit chunks: scaling by
  // powers of two and removing an integer part are exact in binary floating point.
  static_assert(std::numeric_limits<Mp>::digits <= 4 * 64);
  if (x == 0) return TruthReal(0);
  int e = 0;
  Mp m = frexp(abs(x), &e);  // [1/2, 1)
  TruthReal r = 0;
  for (int i = 1; i <= 4 && m != 0; ++i) {
    m = ldexp(m, 64);
    const Mp chunk = trunc(m);
    m -= chunk;
    r += ldexp(TruthReal(chunk.convert_to<unsigned long long>()), -64 * i);
  }
  r = ldexp(r, e);
  return x < 0 ? TruthReal(-r) : r;
}

TruthReal true_angle(const oracle::RVec3<TruthReal>& u, const oracle::RVec3<TruthReal>& v) {
  return oracle::angle_between(u, v);
}

TruthReal true_angle(const std::array<double, 3>& u, const std::array<double, 3>& v) {
  return true_angle(oracle::RVec3<TruthReal>{TruthReal(u[0]), TruthReal(u[1]), TruthReal(u[2])},
                    oracle::RVec3<TruthReal>{TruthReal(v[0]), TruthReal(v[1]), TruthReal(v[2])});
}

Mp simulation_rho_ref(const Config& c) {
  if (c.tol_cases.empty()) throw std::invalid_argument("configuration has no TOL12 case");
  const oracle::MemoAnswer a = memo_at("0", c.tol_cases.front(), c.interval_s);
  return Mp(certified(a.lambda_ideal_deg_s, "lambda_ideal").decimal) * Mp(c.interval_s) *
         boost::math::constants::pi<Mp>() / 180;
}

std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref) {
  PairSampler s(analysis_seed(c.seed, "figure-2-simulation"));
  std::vector<StarPair> pairs;
  pairs.reserve(static_cast<std::size_t>(c.simulation_pairs));
  for (int i = 0; i < c.simulation_pairs; ++i) {
    const MpVec u = s.unit_vector();
    const MpVec w = s.perpendicular(u);
    const Mp rho = Mp(s.uniform01()) * rho_ref;
    const auto ud = to_double(u), vd = to_double(PairSampler::turned(u, w, rho));
    pairs.push_back({ud, vd, static_cast<double>(true_angle(ud, vd))});
  }
  return pairs;
}

std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress) {
  const variants::Entry* e = variants::registry().find(kAsBuiltVariant);
  if (e == nullptr) throw std::runtime_error("variant not registered: approx_dp");
  const auto pairs = simulation_pairs(c, simulation_rho_ref(c));
  const auto th =
      variants::make_thresholds<double>(tol12_decimal(c.tol_cases.front(), c.interval_s));
  std::vector<SimulationPoint> out;
  for (std::size_t k = 0; k < deltas.size(); ++k) {
    SimulationPoint p;
    p.delta_decimal = deltas[k];
    const double d = variants::from_decimal<double>(deltas[k]);
    p.delta_rad = d;
    p.pairs = static_cast<int>(pairs.size());
    double sum = 0, sum_unclamped = 0;
    for (const StarPair& sp : pairs) {
      const variants::Vec3<double> u(sp.u[0], sp.u[1], sp.u[2]), v(sp.v[0], sp.v[1], sp.v[2]);
      const auto r = variants::run_pair<double>(*e, d, u, v, th);
      // run_pair reads a cosine above 1 as angle 0: the memo's eq. (3) construction.
      const double err = std::abs(r.angle - sp.true_angle_rad);
      sum += err;
      p.max_error_rad = std::max(p.max_error_rad, err);
      if (r.los_value > 1)
        ++p.cosines_above_one;
      else
        sum_unclamped += err;
    }
    if (p.pairs > 0) {
      p.mean_error_rad = sum / p.pairs;
      p.fraction_above_one = static_cast<double>(p.cosines_above_one) / p.pairs;
    }
    if (p.pairs > p.cosines_above_one)
      p.mean_error_unclamped_rad = sum_unclamped / (p.pairs - p.cosines_above_one);
    out.push_back(p);
    if (progress)
      progress("figure 2: simulated mean", static_cast<int>(k) + 1,
               static_cast<int>(deltas.size()));
  }
  return out;
}

std::string simulation_definition(const Config& c, const Mp& rho_ref) {
  using reports::format_number;
  const TolCaseConfig& ref = c.tol_cases.front();
  return "Simulated ε_mean: the mean of |ρ − ρ̄| over " + std::to_string(c.simulation_pairs) +
         " star pairs per δ, each run through approx_dp (the flight software as built) in double. "
         "A pair's first end point U is uniform on the unit sphere (navigation-base frame, before "
         "the DP matrix), its direction of motion is uniform around U, and its true LOS angle ρ̄ "
         "is uniform on [0, ρ_ref] (all drawn in mp50) with ρ_ref = acos(TOL12) = λ_ideal · "
         "interval = " +
         format_number(static_cast<double>(rho_ref), 6) + " rad for the reference case " +
         ref.name +
         " (the largest angle its ideal test accepts); the last end point is V = cos ρ̄·U + "
         "sin ρ̄·W; U and V are rounded once to double, component by component, and ρ̄ is then "
         "the angle between the stored vectors (oracle, " +
         std::to_string(kTruthDigits) +
         " digits). The same pairs are used at every δ. ρ = acos(U'·V') is the angle implied "
         "by the variant's computed cosine; a computed cosine above 1 (the memo's anomaly) is "
         "read as ρ = 0, the construction of eq. (3), so that pair's error is ρ̄. Pairs drawn "
         "from a generator seeded with " +
         std::to_string(analysis_seed(c.seed, "figure-2-simulation")) + " (derived from run seed " +
         std::to_string(c.seed) + ").";
}

}  // namespace dpcheck::verify
