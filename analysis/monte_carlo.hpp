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

#include "properties/scalar.hpp"
#include "variants/variant.hpp"

namespace dpcheck::analysis {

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
  std::vector<properties::Scalar> arithmetics{properties::Scalar::f64, properties::Scalar::h32};
};

/// Mergeable integer counts: per rate bin the trials and the ideal test's accepts, and per
/// (arithmetic, variant, bin) the variant's accepts and its accepts the ideal test rejected.
struct McCounts {
  int bins = 0, variants = 0, arithmetics = 0;
  std::vector<std::int64_t> trials;      ///< [bin]
  std::vector<std::int64_t> ideal;       ///< [bin]
  std::vector<std::int64_t> accepted;    ///< [(arith * variants + variant) * bins + bin]
  std::vector<std::int64_t> excess;      ///< same index: accepted where the ideal rejected
  std::vector<std::int64_t> near_limit;  ///< [bin]: ideal decided at 30+ digits (filter)

  std::size_t at(int arith, int variant, int bin) const {
    return (static_cast<std::size_t>(arith) * variants + variant) * bins + bin;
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

struct AcceptanceCurve {
  std::string variant;     ///< "ideal" for the oracle's test
  std::string arithmetic;  ///< "double", "hfp32", ... ("oracle" for the ideal)
  std::vector<AcceptancePoint> points;
  /// The rate where P(accept) crosses 50 %, interpolated in log rate between the bins
  /// around the first crossing; 0 when the curve never crosses.
  double rate50_deg_s = 0;
  double ratio_to_ideal = 0;  ///< rate50 / the ideal test's rate50
  /// The fraction of debris accepted for the log-uniform rate distribution, with its
  /// 95 % Wilson interval, and the part of it the ideal test rejects (excess).
  double debris_fraction = 0, debris_lo = 0, debris_hi = 0;
  double excess_fraction = 0, excess_lo = 0, excess_hi = 0;
};

struct McSummary {
  std::int64_t trials = 0;
  std::int64_t near_limit = 0;
  std::vector<AcceptanceCurve> curves;  ///< the ideal first, then arithmetic by variant
};

McSummary summarise(const McConfig& config, const McCounts& counts);

/// The bin's rate bounds, deg/s.
double bin_low_deg_s(const McConfig& c, int bin);
double bin_centre_deg_s(const McConfig& c, int bin);

}  // namespace dpcheck::analysis
