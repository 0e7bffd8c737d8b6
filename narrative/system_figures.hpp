#pragma once
// Figures 4 and 5 as the reader sees them (issue 10): λ versus outer roll for both trackers,
// and the debris Monte Carlo's acceptance curves, drawn and captioned from what
// analysis/lambda_attitude.hpp and analysis/monte_carlo.hpp measured.
#include <string>
#include <string_view>
#include <vector>

#include "analysis/lambda_attitude.hpp"
#include "analysis/monte_carlo.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::narrative {

/// Figure 4 (id figure-4); reference_case names the TOL12 case the curves use.
reports::Figure lambda_figure(const std::vector<analysis::LambdaAttitude>& curves,
                              const std::string& reference_case);

/// What Figure 5's caption states of the scene, as configured (decimal text as typed).
struct AcceptanceSetup {
  int rate_bins = 0;
  std::string rate_min_deg_s, rate_max_deg_s, inner_roll_max_deg, noise_arcsec;
  std::string plan;               ///< the candidate's plan, drawn beside double
  double lambda_ideal_deg_s = 0;  ///< the reference case's, marked on the rate axis
  std::string reference_case;
};

/// Figure 5 (id figure-5): the summary's curves in double and the candidate's plan.
reports::Figure acceptance_figure(const analysis::McSummary& s, const AcceptanceSetup& setup);

}  // namespace dpcheck::narrative
