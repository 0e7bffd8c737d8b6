// The debris Monte Carlo's contract with shards and threads: counts are a pure function of
// (config, trial range), and any partition of [0, N) sums to the unsharded counts exactly.
// Plus what the counts must show: the ideal test and the fixes agree, approx_dp accepts
// more (the memo's anomaly), and bad shapes are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "analysis/monte_carlo.hpp"
#include "analysis/random_stream.hpp"
#include "analysis/wilson.hpp"
#include "variants/registry.hpp"

namespace {

namespace an = dpcheck::analysis;

an::McConfig config(std::int64_t trials) {
  an::McConfig c;
  c.trials = trials;
  c.tol12_decimal = "0.999997378244306";
  c.rate_bins = 20;
  for (const auto& e : dpcheck::variants::registry().entries()) c.variants.push_back(&e);
  return c;
}

TEST(MonteCarlo, PartitionsSumToTheWhole) {
  const an::McConfig c = config(3000);
  const an::McCounts whole = an::run_trials(c, 0, c.trials);
  for (int n : {1, 3, 7}) {
    an::McCounts sum = an::run_trials(c, 0, 0);
    // Uneven pieces, summed in reverse order: neither the split nor the order matters.
    std::vector<std::pair<std::int64_t, std::int64_t>> pieces;
    for (int i = 0; i < n; ++i) pieces.push_back({c.trials * i / n, c.trials * (i + 1) / n});
    for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
      sum += an::run_trials(c, it->first, it->second);
    EXPECT_EQ(sum, whole) << n << " shards";
  }
  EXPECT_EQ(an::run_trials(c, 0, c.trials), whole);  // a rerun: byte-identical counts
}

TEST(MonteCarlo, ADifferentSeedGivesDifferentTrials) {
  an::McConfig c = config(2000);
  const an::McCounts a = an::run_trials(c, 0, c.trials);
  c.seed += 1;
  EXPECT_NE(an::run_trials(c, 0, c.trials), a);
}

TEST(MonteCarlo, FixesMatchTheIdealTestAndApproxDpAcceptsMore) {
  const an::McConfig c = config(20000);
  const an::McSummary s = an::summarise(c, an::run_trials(c, 0, c.trials));
  ASSERT_EQ(s.curves.front().variant, "ideal");
  const auto& ideal = s.curves.front();
  for (const auto& cv : s.curves) {
    if (cv.arithmetic != "double") continue;
    if (cv.variant == "approx_dp") {
      EXPECT_GT(cv.debris_fraction, ideal.debris_fraction);
      EXPECT_GT(cv.excess_fraction, 0);
      EXPECT_GT(cv.ratio_to_ideal, 1.05);
    } else {
      // The fixes decide as the ideal test on all but a handful of trials (their design
      // margins are ~δ² relative; the noise puts few trials that close to the limit).
      EXPECT_LE(cv.excess_fraction, 1e-3) << cv.variant;
      EXPECT_NEAR(cv.debris_fraction, ideal.debris_fraction, 2e-3) << cv.variant;
    }
  }
}

TEST(MonteCarlo, RefusesBadShapes) {
  an::McConfig c = config(10);
  an::McCounts a = an::run_trials(c, 0, 10);
  c.rate_bins = 7;
  EXPECT_THROW(a += an::run_trials(c, 0, 10), std::invalid_argument);
  EXPECT_THROW(an::run_trials(c, 5, 4), std::invalid_argument);
}

TEST(RandomStream, DependsOnlyOnItsKey) {
  an::TrialStream a(1, 42, 3), b(1, 42, 3), c(1, 43, 3), d(2, 42, 3);
  const auto x = a.next();
  EXPECT_EQ(x, b.next());
  EXPECT_NE(x, c.next());
  EXPECT_NE(x, d.next());
  double sum = 0, sum2 = 0;
  an::TrialStream n(7, 0, 0);
  for (int i = 0; i < 100000; ++i) {
    const double z = n.normal();
    sum += z;
    sum2 += z * z;
  }
  // Mean within 5 standard errors (5/sqrt(1e5) = 0.016); variance within 5 of its s.e. (0.022).
  EXPECT_NEAR(sum / 1e5, 0, 0.016);
  EXPECT_NEAR(sum2 / 1e5, 1, 0.022);
}

TEST(Wilson, KnownValues) {
  // 0 of 10: [0, 0.2775]; 5 of 10: [0.2366, 0.7634] (Wilson 1927; standard tables).
  EXPECT_NEAR(an::wilson(0, 10).hi, 0.2775, 1e-4);
  EXPECT_EQ(an::wilson(0, 10).lo, 0);
  EXPECT_NEAR(an::wilson(5, 10).lo, 0.2366, 1e-4);
  EXPECT_NEAR(an::wilson(5, 10).hi, 0.7634, 1e-4);
}

}  // namespace
