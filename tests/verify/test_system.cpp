// The flight-geometry step's shard boundary: Monte Carlo counts of any split, summed and
// summarised by record_monte_carlo, give the unsharded run's system record byte for byte,
// and the counts survive a results.json round trip (what `dpcheck merge` reads back).
#include <gtest/gtest.h>

#include "reports/json_writer.hpp"
#include "verify/run_verify.hpp"
#include "verify/system.hpp"

namespace {

namespace dv = dpcheck::verify;

using SystemStep = dv::Step<dpcheck::reports::SystemAnalysis>;

std::string system_json(const SystemStep& s) {
  dpcheck::reports::RunRecord only;
  only.system = s.section;
  only.figures = s.figures;
  only.metrics = s.metrics;
  return dpcheck::reports::to_results_json(only);
}

TEST(SystemStep, ShardedCountsGiveTheUnshardedRecord) {
  dv::Config config = dv::default_config();
  config.system.trials = 4000;
  const auto reg = dv::run_registry(config.candidate);
  const auto mc = dv::monte_carlo_config(config, reg);
  SystemStep whole, merged;
  const auto c =
      dv::record_monte_carlo(config, reg, dpcheck::analysis::run_trials(mc, 0, 4000), whole);
  EXPECT_TRUE(c.passed);
  for (int n : {3, 7}) {
    auto sum = dpcheck::analysis::run_trials(mc, 0, 0);
    for (int i = 0; i < n; ++i)
      sum += dpcheck::analysis::run_trials(mc, 4000LL * i / n, 4000LL * (i + 1) / n);
    dv::record_monte_carlo(config, reg, sum, merged);
    EXPECT_EQ(system_json(merged), system_json(whole)) << n;
  }
  // Through results.json and back: the counts a merge would sum.
  const auto back = dpcheck::reports::from_results_json(system_json(whole));
  EXPECT_EQ(dv::system_counts_of(back), dpcheck::analysis::run_trials(mc, 0, 4000));
}

}  // namespace
