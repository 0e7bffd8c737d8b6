#pragma once
// The variant comparison: every registered variant in every scalar type, run on one set of
// sampled end-point pairs and judged against the oracle's angle between the same inputs. A
// measurement: its inputs are plain values (verify/accuracy.hpp takes them from the
// configuration and the oracle), its result the rows the run record holds.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/step_progress.hpp"
#include "oracle/oracle.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"

namespace dpcheck::analysis {

/// The comparison's true angles are log-uniform over 10^kComparisonLowDecade to
/// 10^(kComparisonLowDecade + kComparisonDecades) rad.
inline constexpr int kComparisonLowDecade = -6;
inline constexpr int kComparisonDecades = 5;

/// What reports::AccuracyStats has no field for, per (variant, scalar), same order.
struct AccuracyDetail {
  std::string variant;
  std::string scalar;
  /// A computed LOS value may exceed 1 by this much through rounding alone (16 u_T; the
  /// derivation is in accuracy.cpp); beyond it the excess is the variant's arithmetic.
  double rounding_bound = 0;
  int above_one_beyond_rounding = 0;
  double max_excess_over_one = 0;  ///< max(computed LOS value − 1, 0)
  double worst_true_angle_rad = 0;
  /// The worst sample's true angle certified independently by oracle::pair (from the
  /// inputs' exact decimal expansions), and whether the 80-digit truth used for every
  /// sample agrees with it to all its certified digits.
  int worst_truth_certified_digits = 0;
  bool worst_truth_confirmed = false;
  bool lambda_ok = false;  ///< measure_lambda held its bracket (else lambda_deg_s is 0)
  bool lambda_monotone = true;
  std::string lambda_note;
};

struct VariantComparison {
  std::vector<reports::AccuracyStats> stats;
  std::vector<AccuracyDetail> detail;
  std::string sampling;  ///< the sample definition in words, for the report
};

/// What the comparison takes: δ, the interval and the reference TOL12 case (its decimal,
/// name and the oracle's tolerance form, for re-certifying the worst inputs), the run seed
/// and the number of pairs.
struct ComparisonInputs {
  std::string delta_rad;   ///< exact decimal
  std::string interval_s;  ///< exact decimal
  std::string tol12;       ///< the reference case's TOL12, exact decimal
  std::string tol_case_name;
  oracle::Tolerance tolerance;
  std::uint64_t seed = 0;
  int cases = 0;
};

/// Runs c.cases pairs through every variant of reg in float, double, long-double and
/// mp50 at δ = c.delta_rad with the reference TOL12 (the first case):
///  - pairs: U uniform on the sphere, V at an angle log-uniform on [1e-6, 1e-1] rad from U
///    in a uniform direction (PairSampler, seed analysis_seed(c.seed, "variant-comparison")),
///    drawn in mp50 and rounded once into each scalar type; the truth is the oracle's angle
///    between exactly those rounded inputs (80 digits), so each type is judged on what it got;
///  - error: |variant's inferred angle − true angle| (the angle run_pair reports: acos or
///    asin of its clamped LOS value), in ulps of the scalar at the true angle and in arcsec,
///    max and RMS;
///  - worst input (largest arcsec error): "delta=… tol12=… u=…,…,… v=…,…,…" with the values
///    the variant used as exact hex floats; for float and double it is
///    properties::to_fields text (parse_fields reads it back), long double and mp50 carry
///    their longer mantissas in the same form;
///  - norm deviation: max ||U'| − 1| and ||V'| − 1| of the end points the LOS test saw;
///  - λ: properties::measure_lambda<T> at δ = delta_rad, reference TOL12;
///  - cosines_above_one: samples whose computed LOS value (the cosine, or for a
///    cross-product test its sine) exceeds 1.
VariantComparison compare_variants(const ComparisonInputs& c, const variants::Registry& reg,
                                   const StepProgress& progress = {});

}  // namespace dpcheck::analysis
