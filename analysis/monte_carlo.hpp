#pragma once
// The debris-acceptance Monte Carlo (issue 10, item 5): an object crossing a star tracker's
// field at angular rate r for the interval between the first and last samples, with
// per-sample noise σ, at a random attitude, tracker, position and direction, run through
// every variant's LOS test behind TNB_CL in each configured arithmetic; the ideal test
// decides on the oracle's true angle between the same noisy samples.
//
// Built for sharding and threads: trial i draws only from TrialStream(seed, i, ·), its rate
// bin is i mod bins, and run_trials(config, begin, end) returns integer counts. Counts of
// any partition of [0, N) summed with += equal run_trials(config, 0, N) exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "flight/hfp.hpp"
#include "properties/scalar.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

/// One arithmetic the trials run in: the LOS test's scalar, the scalar TNB_CL is formed in
/// (when it differs, the chain is stored in the LOS test's scalar by truncation: only a
/// DOUBLE chain for a SCALAR test, hfp64 to hfp32), and the emulator's policy (flight::Policy:
/// the short add/subtract's reading, the constants' entry, the run-time routines' models),
/// so that any alternative of the assumption register's A-ADD, A-CONST, RT-SQRT, RT-UNIT and
/// RT-CROSS runs as data (the sensitivity table, issue 19 item 4).
struct McArithmetic {
  std::string label;  ///< "double", "hfp32", or an arithmetic plan's id ("SCALAR")
  properties::Scalar los = properties::Scalar::f64;
  properties::Scalar chain = properties::Scalar::f64;
  flight::AddPolicy add = flight::AddPolicy::guard_digit;
  flight::ConstantPolicy constants = flight::ConstantPolicy::truncate;
  flight::SqrtModel sqrt = flight::SqrtModel::as_coded;
  flight::UnitModel unit = flight::UnitModel::as_coded;
  flight::CrossModel cross = flight::CrossModel::as_coded;

  /// The policy the arithmetic's trials run under (whatever the calling thread's).
  flight::Policy policy() const { return {add, constants, sqrt, unit, cross}; }

  McArithmetic() = default;
  /// The chain and the test in s, the default add policy, labelled with s's name.
  McArithmetic(properties::Scalar s)  // NOLINT(google-explicit-constructor): a scalar is one
      : label(properties::name(s)), los(s), chain(s) {}
  McArithmetic(std::string l, properties::Scalar test, properties::Scalar tnb_cl,
               flight::AddPolicy a)
      : label(std::move(l)), los(test), chain(tnb_cl), add(a) {}
};

/// Everything a trial depends on. Decimals arrive as validated doubles (the configuration
/// keeps the exact text; TOL12 is given as its decimal so each arithmetic rounds it itself).
struct McConfig {
  std::uint64_t seed = 19791001;
  std::int64_t trials = 0;
  double sigma_arcsec = 20;      ///< per-sample noise per field axis (assumption)
  double rate_min_deg_s = 0.01;  ///< debris rates: log-uniform on [min, max] (assumption)
  double rate_max_deg_s = 1;
  int rate_bins = 40;             ///< bins of equal log width; trial i is in bin i mod bins
  double inner_roll_max_deg = 1;  ///< inner roll uniform in ±this (held near null)
  double delta_rad = 0.002;
  std::string tol12_decimal;  ///< the reference TOL12, exact decimal
  double interval_s = 3.2;
  std::vector<const variants::Entry*> variants;
  std::vector<McArithmetic> arithmetics{properties::Scalar::f64, properties::Scalar::h32};
  /// The tolerance band around the limit, relative: a decision that differs from the ideal
  /// test's on a trial whose true angle lies more than band_rel * limit from the limit is
  /// counted as far (far_excess, far_missed). 0: every differing decision is far.
  double band_rel = 0;
  /// Trials run together, each step for all of them at once (in hfp32 the chains' products
  /// and the LOS tests in lanes across trials). The counts are the same for every batch: a
  /// batch of 1 runs the scalar routines throughout, which is what the lanes are held to
  /// (tests/analysis/test_monte_carlo.cpp).
  int batch = 256;
};

/// Rate cells per bin: the 50 % rate is read on cells finer than the bins, about 1280 of
/// them whatever the bin count (0.0036 in log rate over the default 0.01-1 deg/s), so that
/// the within-bin average of a steep acceptance curve (3 to 5 bins across its transition at
/// the default 80 bins) does not move it. A trial's cell is where its own log-uniform rate
/// fell inside its bin: the draw is the same for every cell count.
constexpr int cells_per_bin(int bins) { return bins > 0 ? (1280 + bins - 1) / bins : 1; }

/// Mergeable integer counts. Per rate cell (bin · cells_per_bin(bins) + cell) the trials and the
/// ideal test's accepts, and per (arithmetic, variant, cell) the variant's accepts; per
/// (arithmetic, variant, bin) its accepts the ideal test rejected (excess) and its rejects
/// the ideal test accepted (missed).
struct McCounts {
  int bins = 0, variants = 0, arithmetics = 0;
  std::vector<std::int64_t> trials;      ///< [cell]
  std::vector<std::int64_t> ideal;       ///< [cell]
  std::vector<std::int64_t> accepted;    ///< [cell_at(arith, variant, cell)]
  std::vector<std::int64_t> excess;      ///< [at(arith, variant, bin)]: accepted, ideal rejected
  std::vector<std::int64_t> missed;      ///< same index: rejected, ideal accepted
  std::vector<std::int64_t> far_excess;  ///< same index: excess outside the band (band_rel)
  std::vector<std::int64_t> far_missed;  ///< same index: missed outside the band
  /// same index: trials on which the variant's LOS test took a program interrupt (exponent
  /// overflow, divide by zero) and so decided nothing; counted among its rejects as well
  std::vector<std::int64_t> interrupted;
  std::vector<std::int64_t> near_limit;  ///< [bin]: ideal decided at 30+ digits (filter)

  int cells() const { return bins * cells_per_bin(bins); }
  std::size_t at(int arith, int variant, int bin) const {
    return (static_cast<std::size_t>(arith) * variants + variant) * bins + bin;
  }
  std::size_t cell_at(int arith, int variant, int cell) const {
    return (static_cast<std::size_t>(arith) * variants + variant) * cells() + cell;
  }
  /// Adds other's counts (same shape, else std::invalid_argument).
  McCounts& operator+=(const McCounts& other);
  bool operator==(const McCounts&) const = default;
};

/// The trials [begin, end) of config: a pure function of its arguments.
McCounts run_trials(const McConfig& config, std::int64_t begin, std::int64_t end);

/// One point of an acceptance curve with its 95 % Wilson interval.
struct AcceptancePoint {
  double rate_deg_s = 0;  ///< the bin's geometric centre
  std::int64_t trials = 0, accepted = 0;
  double p = 0, lo = 0, hi = 0;
};

/// A fraction of all debris with its 95 % interval, and how the interval was formed.
struct Fraction {
  std::int64_t count = 0;  ///< trials counted (over every bin)
  double p = 0, lo = 0, hi = 0;
  /// true: the stratified design's normal interval (bins are strata of equal weight);
  /// false: the pooled Wilson interval, which is wider (used when fewer than 10 trials are
  /// counted, or fewer than 10 are not, where the normal approximation fails).
  bool stratified = false;
};

/// The 50 % rate of an acceptance curve, read on the rate cells: a quadratic in log rate
/// fitted to the cells' proportions (weights: their trials) over the window where the
/// curve falls from about 0.8 to 0.2, and solved for 0.5; se from the fit's sandwich
/// covariance with binomial cell variances (delta method). rate 0: the curve never
/// crosses 50 %.
struct Rate50 {
  double rate_deg_s = 0, se_deg_s = 0;
  int cells_used = 0;  ///< cells in the fitting window
};

struct AcceptanceCurve {
  std::string variant;     ///< "ideal" for the oracle's test
  std::string arithmetic;  ///< "double", "hfp32", ... ("oracle" for the ideal)
  std::vector<AcceptancePoint> points;
  Rate50 rate50;
  /// rate50 / the ideal test's rate50, and its standard error, taking the two as
  /// independent; they share their trials and are positively correlated, so this
  /// overstates the error of the ratio.
  double ratio_to_ideal = 0, ratio_se = 0;
  /// The fraction of debris accepted for the log-uniform rate distribution, the part of
  /// it the ideal test rejects (excess), and the debris the ideal test accepts and this
  /// test rejects (missed).
  Fraction debris, excess, missed;
  /// excess and missed counted only on trials outside the tolerance band (McConfig::band_rel).
  Fraction far_excess, far_missed;
  /// Trials on which this test and the ideal test decide differently (excess + missed).
  std::int64_t differing = 0;
  /// Trials on which the test took a program interrupt (counted as rejects): 0 for any
  /// test whose arithmetic cannot trap on unit vectors.
  std::int64_t interrupted = 0;
};

struct McSummary {
  std::int64_t trials = 0;
  std::int64_t near_limit = 0;
  std::vector<AcceptanceCurve> curves;  ///< the ideal first, then arithmetic by variant
};

McSummary summarise(const McConfig& config, const McCounts& counts);

/// The bin's rate bounds, deg/s.
double bin_low_deg_s(const McConfig& c, int bin);
/// The 50 % rate from per-cell trials and accepts (cells_per_bin cells per bin of c).
Rate50 rate50_of(const McConfig& c, const std::int64_t* trials, const std::int64_t* accepted);
/// The debris fraction of per-bin counts k[b] of n[b] under the stratified design.
Fraction stratified_fraction(const std::vector<std::int64_t>& k,
                             const std::vector<std::int64_t>& n);
double bin_centre_deg_s(const McConfig& c, int bin);

}  // namespace dpcheck::analysis
