#include "verify/simulation.hpp"

#include <boost/math/constants/constants.hpp>
#include <stdexcept>

#include "oracle/require_certified.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::verify {

Mp simulation_rho_ref(const Config& c) {
  if (c.tol_cases.empty()) throw std::invalid_argument("configuration has no TOL12 case");
  const oracle::MemoAnswer a = memo_at("0", c.tol_cases.front(), c.interval_s);
  return Mp(oracle::certified(a.lambda_ideal_deg_s, "lambda_ideal").decimal) * Mp(c.interval_s) *
         boost::math::constants::pi<Mp>() / 180;
}

std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref) {
  return analysis::simulation_pairs(c.seed, c.simulation_pairs, rho_ref);
}

const variants::Entry& as_built() {
  const variants::Entry* e = variants::registry().first_of(kAsBuiltDesign);
  if (e == nullptr)
    throw std::runtime_error("no variant of design " +
                             std::string(variants::to_string(kAsBuiltDesign)) + " registered");
  return *e;
}

std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress) {
  const auto th =
      variants::make_thresholds<double>(tol12_decimal(c.tol_cases.front(), c.interval_s));
  analysis::SimulationProgress step;
  if (progress)
    step = [&](int done, int total) { progress("figure 2: simulated mean", done, total); };
  return analysis::simulate_los_error(as_built(), th, simulation_pairs(c, simulation_rho_ref(c)),
                                      deltas, step);
}

narrative::SimulationSetup simulation_setup(const Config& c) {
  return {std::string(as_built().name), c.simulation_pairs, c.tol_cases.front().name, c.seed};
}

}  // namespace dpcheck::verify
