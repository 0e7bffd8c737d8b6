#include "verify/simulation.hpp"

#include <boost/math/constants/constants.hpp>
#include <stdexcept>

#include "reports/number_format.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"
#include "verify/require_certified.hpp"

namespace dpcheck::verify {

using analysis::analysis_seed;
using analysis::kTruthDigits;

Mp simulation_rho_ref(const Config& c) {
  if (c.tol_cases.empty()) throw std::invalid_argument("configuration has no TOL12 case");
  const oracle::MemoAnswer a = memo_at("0", c.tol_cases.front(), c.interval_s);
  return Mp(certified(a.lambda_ideal_deg_s, "lambda_ideal").decimal) * Mp(c.interval_s) *
         boost::math::constants::pi<Mp>() / 180;
}

std::vector<StarPair> simulation_pairs(const Config& c, const Mp& rho_ref) {
  return analysis::simulation_pairs(c.seed, c.simulation_pairs, rho_ref);
}

std::vector<SimulationPoint> simulate_los_error(const Config& c,
                                                const std::vector<std::string>& deltas,
                                                const AnalysisProgress& progress) {
  const variants::Entry* e = variants::registry().first_of(kAsBuiltDesign);
  if (e == nullptr) throw std::runtime_error("no variant of design approx_dp registered");
  const auto th =
      variants::make_thresholds<double>(tol12_decimal(c.tol_cases.front(), c.interval_s));
  analysis::SimulationProgress step;
  if (progress)
    step = [&](int done, int total) { progress("figure 2: simulated mean", done, total); };
  return analysis::simulate_los_error(*e, th, simulation_pairs(c, simulation_rho_ref(c)), deltas,
                                      step);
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
