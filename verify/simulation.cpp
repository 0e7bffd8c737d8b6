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

using analysis::analysis_seed;
using analysis::kTruthDigits;
using analysis::MpVec;
using analysis::PairSampler;
using analysis::to_double;
using analysis::true_angle;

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
