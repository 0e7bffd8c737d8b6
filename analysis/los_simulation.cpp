#include "analysis/los_simulation.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/pair_sampler.hpp"
#include "variants/decimal.hpp"

namespace dpcheck::analysis {

std::vector<StarPair> simulation_pairs(std::uint64_t run_seed, int n, const Mp& rho_ref) {
  PairSampler s(analysis_seed(run_seed, "figure-2-simulation"));
  std::vector<StarPair> pairs;
  pairs.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const MpVec u = s.unit_vector();
    const MpVec w = s.perpendicular(u);
    const Mp rho = Mp(s.uniform01()) * rho_ref;
    const auto ud = to_double(u), vd = to_double(PairSampler::turned(u, w, rho));
    pairs.push_back({ud, vd, static_cast<double>(true_angle(ud, vd))});
  }
  return pairs;
}

std::vector<SimulationPoint> simulate_los_error(const variants::Entry& e,
                                                const variants::Thresholds<double>& th,
                                                const std::vector<StarPair>& pairs,
                                                const std::vector<std::string>& deltas,
                                                const SimulationProgress& progress) {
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
      const auto r = variants::run_pair<double>(e, d, u, v, th);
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
    if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(deltas.size()));
  }
  return out;
}

}  // namespace dpcheck::analysis
