// The debris Monte Carlo's contract with shards and threads: counts are a pure function of
// (config, trial range), and any partition of [0, N) sums to the unsharded counts exactly.
// Plus what the counts must show: the ideal test and the fixes agree, approx_dp accepts
// more (the memo's anomaly), and bad shapes are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/monte_carlo.hpp"
#include "analysis/random_stream.hpp"
#include "analysis/wilson.hpp"
#include "flight/hfp.hpp"
#include "flight/hfp_lanes.hpp"
#include "variants/all.hpp"
#include "variants/registry.hpp"

namespace {

namespace an = dpcheck::analysis;

/// Only the named variant, in double: the cheap configuration of the statistical tests.
void only(an::McConfig& c, std::string_view variant) {
  std::erase_if(c.variants, [&](const auto* e) { return e->name != variant; });
  c.arithmetics = {dpcheck::properties::Scalar::f64};
}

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

// Variants whose DP matrices come from the same function share one chain a trial: each
// variant's counts, in every arithmetic, are those it gets when it runs alone.
TEST(MonteCarlo, EachVariantCountsAsItDoesAlone) {
  an::McConfig c = config(600);
  using dpcheck::properties::Scalar;
  c.arithmetics = {
      Scalar::f64, Scalar::h32,
      an::McArithmetic("MIXED", Scalar::h32, Scalar::h64, dpcheck::flight::AddPolicy::guard_digit),
      an::McArithmetic("SCALAR-WIDE", Scalar::h32, Scalar::h32, dpcheck::flight::AddPolicy::wide)};
  const an::McCounts all = an::run_trials(c, 0, c.trials);
  for (int v = 0; v < all.variants; ++v) {
    an::McConfig one = c;
    one.variants = {c.variants[static_cast<std::size_t>(v)]};
    const an::McCounts alone = an::run_trials(one, 0, one.trials);
    for (int a = 0; a < all.arithmetics; ++a) {
      for (int j = 0; j < all.cells(); ++j)
        ASSERT_EQ(all.accepted[all.cell_at(a, v, j)], alone.accepted[alone.cell_at(a, 0, j)])
            << c.variants[static_cast<std::size_t>(v)]->name << " arithmetic " << a;
      for (int b = 0; b < all.bins; ++b) {
        ASSERT_EQ(all.excess[all.at(a, v, b)], alone.excess[alone.at(a, 0, b)]);
        ASSERT_EQ(all.missed[all.at(a, v, b)], alone.missed[alone.at(a, 0, b)]);
      }
    }
  }
}

namespace trap {

namespace vb = dpcheck::variants::blocks;
using dpcheck::variants::Mat3;
using dpcheck::variants::Thresholds;
using dpcheck::variants::Vec3;

/// Scales by 10^80 in two steps: an exponent overflow (a program interrupt) in hfp32 and
/// hfp64 on every pair, harmless in double.
template <class T>
T huge(const T& x) {
  const T big(1e40);
  return x * big * big;
}
/// The small-angle design's raw end points (so it shares them with approx_dp and
/// cross_product), then a test that traps.
struct TrapsInTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const Vec3<T>& u, const Vec3<T>& v, const Thresholds<T>& th) {
    return huge(u.dot(v)) > huge(th.tol12);
  }
};
/// End points of its own that trap on some trials only: the rotated vector scaled by 10^80
/// and back when its first component is positive (a stale interrupt would show).
struct TrapsInEndpoints {
  template <class T>
  static Vec3<T> endpoint(const Mat3<T>& dp, const Vec3<T>& v) {
    Vec3<T> r = dp * v;
    if (r(0) > T(0))
      for (int i = 0; i < 3; ++i) r(i) = huge(r(i)) / T(1e40) / T(1e40);
    return r;
  }
};
struct TrapTest : vb::Assembled<vb::SmallAngleMatrix, vb::RawEndpoints, TrapsInTest> {
  static constexpr std::string_view name = "test_mc_trap_in_test";
  using impersonates = dpcheck::variants::ApproxDp;
  static constexpr std::string_view summary = "approx_dp with a test that overflows in hfp";
};
struct TrapEndpoints : vb::Assembled<vb::SmallAngleMatrix, TrapsInEndpoints, vb::InnerProductTest> {
  static constexpr std::string_view name = "test_mc_trap_in_endpoints";
  using impersonates = dpcheck::variants::ApproxDp;
  static constexpr std::string_view summary = "approx_dp with end points that overflow in hfp";
};

}  // namespace trap

// A variant that traps in its test (approx_dp's end points) and one that traps in end points
// of its own must leave every other variant's counts, their `interrupted` among them, as each
// has them alone, and have their own likewise: a batch that takes an interrupt is redone
// trial by trial for that variant alone.
TEST(MonteCarlo, SharedEndPointsKeepEachVariantsCountsAndInterrupts) {
  static const dpcheck::variants::Entry in_test = dpcheck::variants::make_entry<trap::TrapTest>();
  static const dpcheck::variants::Entry in_endpoints =
      dpcheck::variants::make_entry<trap::TrapEndpoints>();
  an::McConfig c = config(400);
  c.variants.insert(c.variants.begin() + 1, &in_endpoints);
  c.variants.insert(c.variants.begin() + 1, &in_test);
  using dpcheck::properties::Scalar;
  c.arithmetics = {Scalar::f64, Scalar::h32};
  const an::McCounts all = an::run_trials(c, 0, c.trials);
  for (int v = 0; v < all.variants; ++v) {
    const auto* e = c.variants[static_cast<std::size_t>(v)];
    an::McConfig one = c;
    one.variants = {e};
    const an::McCounts alone = an::run_trials(one, 0, one.trials);
    std::int64_t interrupted_h32 = 0;
    for (int a = 0; a < all.arithmetics; ++a) {
      for (int j = 0; j < all.cells(); ++j)
        ASSERT_EQ(all.accepted[all.cell_at(a, v, j)], alone.accepted[alone.cell_at(a, 0, j)])
            << e->name << " arithmetic " << a;
      for (int b = 0; b < all.bins; ++b) {
        ASSERT_EQ(all.excess[all.at(a, v, b)], alone.excess[alone.at(a, 0, b)]) << e->name;
        ASSERT_EQ(all.missed[all.at(a, v, b)], alone.missed[alone.at(a, 0, b)]) << e->name;
        ASSERT_EQ(all.interrupted[all.at(a, v, b)], alone.interrupted[alone.at(a, 0, b)])
            << e->name << " arithmetic " << a;
        if (a == 1) interrupted_h32 += all.interrupted[all.at(a, v, b)];
      }
    }
    // In hfp32 the test that traps does so on every trial, the end points on some; the
    // production variants never trap.
    if (e == &in_test) {
      EXPECT_EQ(interrupted_h32, c.trials);
    } else if (e == &in_endpoints) {
      EXPECT_GT(interrupted_h32, 0);
      EXPECT_LT(interrupted_h32, c.trials);
    } else {
      EXPECT_EQ(interrupted_h32, 0) << e->name;
    }
  }
}

// The trials go in batches, each step for all of a batch at once (in hfp32 the chains'
// products and the LOS tests in lanes across trials). Every count is what one trial at a time
// gives (batch 1: the scalar routines throughout), for whole batches and a ragged last one,
// in every kind of arithmetic (the chain in the test's scalar or in hfp64, both add policies)
// and with variants that trap; and the hfp32 batches did go through the lanes.
TEST(MonteCarlo, BatchesCountAsOneTrialAtATime) {
  static const dpcheck::variants::Entry in_test = dpcheck::variants::make_entry<trap::TrapTest>();
  static const dpcheck::variants::Entry in_endpoints =
      dpcheck::variants::make_entry<trap::TrapEndpoints>();
  an::McConfig c = config(700);
  c.variants.push_back(&in_test);
  c.variants.push_back(&in_endpoints);
  using dpcheck::properties::Scalar;
  c.arithmetics = {
      Scalar::f64, Scalar::h32,
      an::McArithmetic("MIXED", Scalar::h32, Scalar::h64, dpcheck::flight::AddPolicy::guard_digit),
      an::McArithmetic("SCALAR-WIDE", Scalar::h32, Scalar::h32, dpcheck::flight::AddPolicy::wide)};
  an::McConfig one = c;
  one.batch = 1;
  const an::McCounts want = an::run_trials(one, 3, c.trials);
  std::int64_t interrupted = 0;
  for (std::int64_t n : want.interrupted) interrupted += n;
  EXPECT_GT(interrupted, 0) << "the trapping variants trap";
  for (int batch : {256, 37}) {
    an::McConfig b = c;
    b.batch = batch;
    const auto before = dpcheck::flight::lanes::counts();
    EXPECT_EQ(an::run_trials(b, 3, c.trials), want) << "batches of " << batch;
    const auto after = dpcheck::flight::lanes::counts();
    if (dpcheck::flight::lanes::avx2_available()) {
      EXPECT_GT(after.lane_blocks - before.lane_blocks, 1000u) << "batches of " << batch;
    }
  }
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
      EXPECT_GT(cv.debris.p, ideal.debris.p);
      EXPECT_GT(cv.excess.p, 0);
      EXPECT_GT(cv.ratio_to_ideal, 1.05);
    } else {
      // The fixes decide as the ideal test on all but a handful of trials (their design
      // margins are ~δ² relative; the noise puts few trials that close to the limit).
      EXPECT_LE(cv.excess.p, 1e-3) << cv.variant;
      EXPECT_LE(cv.missed.p, 1e-3) << cv.variant;
      EXPECT_NEAR(cv.debris.p, ideal.debris.p, 2e-3) << cv.variant;
    }
  }
}

// Every trial is counted once per curve: a variant's accepts less its excess plus its
// missed equals the ideal test's accepts (the two tests differ only on excess and missed).
TEST(MonteCarlo, ExcessAndMissedReconcileWithTheIdealTest) {
  const an::McConfig c = config(4000);
  const an::McCounts n = an::run_trials(c, 0, c.trials);
  std::int64_t ideal = 0;
  for (auto k : n.ideal) ideal += k;
  for (int a = 0; a < n.arithmetics; ++a)
    for (int v = 0; v < n.variants; ++v) {
      std::int64_t acc = 0, exc = 0, mis = 0;
      for (int j = 0; j < n.cells(); ++j) acc += n.accepted[n.cell_at(a, v, j)];
      for (int b = 0; b < n.bins; ++b) {
        exc += n.excess[n.at(a, v, b)];
        mis += n.missed[n.at(a, v, b)];
      }
      EXPECT_EQ(acc - exc + mis, ideal) << a << " " << v;
    }
}

// The exact matrix through the chain in the short format rejects real star passes (issue 19,
// item 5): in hfp32 its missed count is far above double's, where it matches the ideal test.
TEST(MonteCarlo, ExactMatrixInHfp32RejectsStarPassesTheIdealTestAccepts) {
  const an::McConfig c = config(20000);
  const an::McSummary s = an::summarise(c, an::run_trials(c, 0, c.trials));
  const an::AcceptanceCurve *f64 = nullptr, *h32 = nullptr;
  for (const auto& cv : s.curves)
    if (cv.variant == "exact_dp") (cv.arithmetic == "double" ? f64 : h32) = &cv;
  ASSERT_TRUE(f64 && h32);
  EXPECT_LE(f64->missed.count, 5);
  EXPECT_GT(h32->missed.count, 50 * (f64->missed.count + 1));
  EXPECT_LT(h32->ratio_to_ideal, 0.9);
}

// The 50 % rate does not move with the bin count (issue 19, item 6). The same 10^6 trials in
// 20, 80 and 160 bins (the rates drawn anew for each: a trial's rate depends on its bin) must
// give 50 % rates that agree within 4 combined standard errors, for the ideal test and for
// approx_dp. The reading it replaced (linear interpolation between bin-centre proportions)
// must fail the same check: at 20 bins it read the ideal test's rate ~1 % low, ~14 standard
// errors.
double interpolated_rate50(const an::McConfig& c, const an::AcceptanceCurve& cv) {
  (void)c;
  for (std::size_t b = 1; b < cv.points.size(); ++b) {
    const auto &l = cv.points[b - 1], &h = cv.points[b];
    if (l.p >= 0.5 && h.p < 0.5) {
      const double f = (l.p - 0.5) / (l.p - h.p);
      return std::exp(std::log(l.rate_deg_s) +
                      f * (std::log(h.rate_deg_s) - std::log(l.rate_deg_s)));
    }
  }
  return 0;
}

TEST(MonteCarlo, FiftyPercentRateDoesNotDependOnTheBinning) {
  std::vector<an::McSummary> runs;
  std::vector<an::McConfig> configs;
  for (int bins : {20, 80, 160}) {
    an::McConfig c = config(1000000);
    c.rate_bins = bins;
    only(c, "approx_dp");
    configs.push_back(c);
    runs.push_back(an::summarise(c, an::run_trials(c, 0, c.trials)));
  }
  int interpolation_disagreements = 0;
  for (std::size_t curve = 0; curve < 2; ++curve)
    for (std::size_t i = 0; i < runs.size(); ++i)
      for (std::size_t j = i + 1; j < runs.size(); ++j) {
        const auto &a = runs[i].curves.at(curve), &b = runs[j].curves.at(curve);
        ASSERT_GT(a.rate50.rate_deg_s, 0);
        ASSERT_GT(a.rate50.se_deg_s, 0);
        const double se = std::hypot(a.rate50.se_deg_s, b.rate50.se_deg_s);
        EXPECT_LT(std::abs(a.rate50.rate_deg_s - b.rate50.rate_deg_s), 4 * se)
            << a.variant << " bins " << configs[i].rate_bins << " vs " << configs[j].rate_bins
            << ": " << a.rate50.rate_deg_s << " vs " << b.rate50.rate_deg_s << " (se " << se << ")";
        const double ia = interpolated_rate50(configs[i], a),
                     ib = interpolated_rate50(configs[j], b);
        if (std::abs(ia - ib) >= 4 * se) ++interpolation_disagreements;
      }
  EXPECT_GT(interpolation_disagreements, 0)
      << "the binned interpolation would pass too: the check cannot tell the estimators apart";
  // Its standard error is that of a 50 % rate at 10^6 trials: about 1e-3 relative (0.8e-3
  // measured for the ideal test, 1.5e-3 for approx_dp, whose transition is wider).
  EXPECT_LT(runs[1].curves[0].rate50.se_deg_s / runs[1].curves[0].rate50.rate_deg_s, 2e-3);
}

// The stratified interval covers the debris fraction as often as it claims. 200 independent
// runs of 2000 trials: the truth is taken as the mean over all 4e5 trials (its own error is
// 1/sqrt(200) of one run's). Coverage of a 95 % interval over 200 runs has sd 1.5 %: 0.90 is
// more than 3 sd below 0.95, so an interval as narrow as half the right one (coverage ~0.67)
// fails, and so would one too wide to be useful (coverage 1.0 with width >= Wilson's).
TEST(MonteCarlo, StratifiedIntervalsCoverAndAreNarrowerThanWilson) {
  constexpr int kRuns = 200;
  std::vector<an::AcceptanceCurve> ideal;
  double truth = 0;
  for (int r = 0; r < kRuns; ++r) {
    an::McConfig c = config(2000);
    c.seed = 1000 + static_cast<std::uint64_t>(r);
    only(c, "approx_dp");
    ideal.push_back(an::summarise(c, an::run_trials(c, 0, c.trials)).curves.front());
    truth += ideal.back().debris.p / kRuns;
  }
  int covered = 0;
  double ratio = 0;
  for (const auto& cv : ideal) {
    ASSERT_TRUE(cv.debris.stratified);
    covered += cv.debris.lo <= truth && truth <= cv.debris.hi;
    const an::Proportion w = an::wilson(cv.debris.count, 2000);
    ratio += (w.hi - w.lo) / (cv.debris.hi - cv.debris.lo) / kRuns;
  }
  EXPECT_GE(covered, 0.90 * kRuns) << covered << " of " << kRuns;
  EXPECT_LE(covered, kRuns);
  EXPECT_GT(ratio, 2) << "the stratified interval is not much narrower than the pooled Wilson";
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
