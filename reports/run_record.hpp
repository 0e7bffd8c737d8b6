#pragma once
// The run record: everything one `dpcheck verify` run measured, decided and came from.
// Every report (Markdown, HTML, JSON, JUnit, SVG figures) is a pure function of it, so
// the formats cannot disagree, and results.json is this record serialised.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dpcheck::reports {

/// Where the numbers came from: enough to rebuild the binary and rerun the same inputs.
struct Provenance {
  std::string tool_version;    ///< dpcheck project version
  std::string git_commit;      ///< commit the binary was built from ("unknown" outside git)
  bool git_dirty = false;      ///< the work tree had uncommitted changes at build time
  std::string compiler;        ///< e.g. "GNU 12.2.0"
  std::string compiler_flags;  ///< CMAKE_CXX_FLAGS + build-type flags
  std::string build_type;      ///< Release, RelWithDebInfo, ...
  std::map<std::string, std::string>
      libraries;                 ///< name → version (Eigen, Boost, MPFR, GMP, rapidcheck, ...)
  std::uint64_t seed = 0;        ///< run seed; each property derives its own from it
  int cases = 0;                 ///< cases per property, variant and scalar
  std::string config_source;     ///< "built-in default" or the config file path as given
  std::string config_canonical;  ///< the effective configuration, canonical JSON
  std::string config_sha256;     ///< SHA-256 of config_canonical
  std::string date_utc;          ///< ISO 8601; from SOURCE_DATE_EPOCH when set
  std::string command_line;      ///< the verify invocation, for replay
};

/// A number with the digits it can be trusted to (oracle results) or as measured.
struct Quantity {
  double value = 0.0;
  std::string decimal;       ///< full text ("" when only value is meaningful)
  int certified_digits = 0;  ///< 0 for measured (non-oracle) values
  std::string unit;          ///< "rad", "arcsec", "deg/s", "1" ...
  std::string label;         ///< what it is, for the memo table: "eq. (5) λ at δ = 0.002, STS-1"
  std::string memo_figure;   ///< the memo's printed figure with unit ("0.065 deg/s"), "" if none
};

/// One TOL12 case of the configuration (memo Figure 3 has three).
struct TolCase {
  std::string name;                ///< e.g. "STS-1"
  std::string tol12_decimal;       ///< exact TOL12 used
  std::string lambda_ideal_deg_s;  ///< as configured, if given that way
  bool assumption = false;         ///< not from the memo text: labelled as an assumption
  std::string note;                ///< where it comes from, or the assumption stated
};

/// A requirement's evaluation for one variant: a row of the traceability matrix and a
/// JUnit testcase.
struct RequirementResult {
  std::string requirement_id;  ///< e.g. "R-LOS-SENS-1"
  std::string statement;
  std::string source;     ///< memo section, equation or figure
  std::string method;     ///< analysis | oracle | property test | simulation
  std::string variant;    ///< the variant it was evaluated for
  std::string check;      ///< the check id (property id, memo-reproduction step, ...)
  std::string expected;   ///< acceptance criterion with units and tolerance, as text
  std::string measured;   ///< measured value with units, as text
  std::string margin;     ///< how far inside (+) or outside (−) the criterion
  std::string tolerance;  ///< the tolerance and its derivation, short
  /// not_evaluated also stands for "not shown": every property run behind the row in one of
  /// its gated scalars was not resolvable there (detail: "not shown in <scalar>: ..."), so
  /// the row is not met; a gate it belongs to does not pass.
  enum class Verdict { pass, fail, finding, not_evaluated } verdict = Verdict::not_evaluated;
  std::string detail;   ///< failure message / counterexample / replay command
  bool gating = false;  ///< this row decides a gate (candidate or self-check)
};

/// A gate: one yes/no a pipeline stops on.
struct Gate {
  std::string id;  ///< "self-check: memo reproduced", "candidate: exact_dp", "baseline"
  bool passed = false;
  std::string detail;  ///< why, with the requirement ids that failed
};

/// Accuracy of one variant in one scalar type against the oracle.
struct AccuracyStats {
  std::string variant;
  std::string scalar;
  int samples = 0;
  double max_err_ulps = 0;  ///< max |angle − true angle| in ulps of the scalar at the value
  double rms_err_ulps = 0;
  double max_err_arcsec = 0;
  double rms_err_arcsec = 0;
  std::string worst_input;        ///< round-trip hex-float case text of the worst input
  double max_norm_deviation = 0;  ///< max ||endpoint| − 1| (relative)
  double lambda_deg_s = 0;        ///< λ measured from the variant's decisions (STS-1 case)
  int cosines_above_one = 0;      ///< computed cosines > 1 among the samples
  /// Pairs on which the flight arithmetic took a program interrupt (exponent overflow,
  /// divide by zero): drawn, not judged, not among the samples (issue 18, item 5).
  int interrupted = 0;
};

/// One property run (mirror of properties::Outcome, flattened for reports).
struct PropertyRun {
  std::string property_id;
  std::string title;
  std::string variant;
  std::string scalar;
  std::string expectation;  ///< holds | anomaly-expected | finding
  std::string status;       ///< passed | failed | gave-up | error | not-resolvable
  bool as_expected = false;
  std::uint64_t seed = 0;
  int cases_run = 0;
  int discards = 0;
  std::map<std::string, int> distribution;
  std::string counterexample;  ///< hex-float case text, "" if none
  std::string message;
  std::string replay;    ///< command that replays the counterexample
  std::string domain{};  ///< the operating domain judged on (requirements.json "domain")
  bool gating = true;    ///< the domain gates in this scalar (else: information)
  int outside = 0;       ///< judged cases outside the domain (information, never a failure)
  int outside_failed = 0;
  std::string outside_example{};  ///< the first failing one: "<case> | <message>"
  /// status not-resolvable: "not resolvable in <scalar>: <why>" (else ""): nothing was shown.
  std::string unresolved{};
};

/// A mutant of the self-check and the properties that caught it.
struct MutantRun {
  std::string mutant;
  std::string role;
  std::string summary;
  std::vector<std::string> caught_by;  ///< property ids; empty = not caught (a failed self-check)
  /// A benign candidate (a correct rewrite, the "must not be caught" list): being caught is
  /// a false positive of the harness.
  bool benign = false;
  /// The arithmetics (scalar names) it is judged in: where a mutant is meant to be harmful,
  /// a benign candidate meant to be correct; and why not in the others.
  std::vector<std::string> judged_in;
  std::string not_judged_why;
  /// The arithmetics of judged_in some property caught it in.
  std::vector<std::string> caught_in;
};

/// The self-check's rates in one arithmetic, over the entries judged in it.
struct MutantRate {
  std::string arithmetic;  ///< a scalar name: float, double, long-double, mp50, hfp32, hfp64
  int mutants = 0;         ///< mutants judged in it
  int mutants_caught = 0;
  int benign = 0;  ///< benign candidates judged in it
  int benign_caught = 0;
  double catch_rate = 0;           ///< mutants_caught / mutants (NaN when none)
  double false_positive_rate = 0;  ///< benign_caught / benign (NaN when none)
};

/// A figure as data; the SVG writer draws it. Points are (x, y) in the axis units.
struct Series {
  std::string label;
  /// The line: 0 solid, 1 dashed, 2 dotted, 3 dash-dot (the memo draws its fixes dashed).
  int dash = 0;
  std::vector<std::pair<double, double>> points;
  /// Colour and marker shape (indices into svg_writer's palette); -1: from the series'
  /// position (a marker of -1 follows the colour). Two curves of one figure that would look
  /// alike are told apart by the writer (svg_writer.hpp).
  int hue = -1;
  int marker = -1;
};
/// A vertical line at x across the plot, labelled (λ_ideal where rates are plotted).
struct XMarker {
  double x = 0;
  std::string label;
};
struct Figure {
  std::string id;       ///< "figure-1" → figures/figure-1.svg
  std::string title;    ///< numbered as in the report: "Figure 4. ..."
  std::string x_label;  ///< with units, as the memo's axes
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  std::vector<Series> series;
  std::string caption;  ///< what is plotted and how it was obtained (simulation definition)
  /// {lo, hi}: the axis's ends, where the data alone would not give the right ones (a whole
  /// turn, a probability); empty: from the data. Points outside are the builder's to drop.
  std::vector<double> x_range{};
  std::vector<double> y_range{};
  double x_step = 0;  ///< tick spacing on a linear x axis with x_range; 0: a 1-2-5 step
  std::vector<XMarker> x_markers{};
};

/// A conclusion generated from measured values (never canned text).
struct Finding {
  Finding() = default;
  /// The findings' writers give the first four; rests_on is set where a finding rests on
  /// assumptions.
  Finding(std::string id_, std::string title_, std::string text_, bool memo_agrees_,
          std::vector<std::string> rests_on_ = {})
      : id(std::move(id_)),
        title(std::move(title_)),
        text(std::move(text_)),
        memo_agrees(memo_agrees_),
        rests_on(std::move(rests_on_)) {}
  std::string id;  ///< "F-1", ...
  std::string title;
  std::string text;                   ///< the sentence(s), with the measured numbers in them
  bool memo_agrees = true;            ///< false when dpcheck contradicts the memo
  std::vector<std::string> rests_on;  ///< ids in the assumption register
};

/// One modelling assumption (verify/assumptions.hpp): what is assumed, on what source, and
/// what else could be true.
struct Assumption {
  std::string id;  ///< "A-SQRT", ...
  std::string what;
  std::string source;
  std::string alternatives;
};

/// λ measured from one variant's accept decisions in one flight-arithmetic scalar (hfp32,
/// hfp64) under one add/subtract policy, at the memo's point (δ = 0.002, STS-1).
struct FlightLambda {
  std::string variant;
  std::string scalar;      ///< hfp32 | hfp64
  std::string add_policy;  ///< guard-digit | wide
  double lambda_deg_s = 0;
  double excess = 0;                                ///< λ/λ_ideal − 1
  double window_lo_deg_s = 0, window_hi_deg_s = 0;  ///< derived window (0, 0: none derived)
  bool inside_window = false;
  bool monotone = true;  ///< no non-monotone decision seen around the boundary
  std::string note;
  std::vector<std::string> rests_on;  ///< ids in the assumption register
  /// λ with the idealized run-time forms (exact root truncated, UNIT as V / sqrt(V·V), the
  /// short cross product in hfp32), the sensitivity to the routines as coded (SQRT, VV10S3,
  /// VV9S3, VX6S3 in hfp32; DSQRT, VV10D3, VV9D3, VX6D3 in hfp64); 0: not measured.
  double idealized_lambda_deg_s = 0;
};

/// The AP-101 arithmetic section: what the emulator models, λ in it, and its events.
struct FlightArithmetic {
  std::vector<std::string> semantics;  ///< one rule per line, with its source
  std::vector<FlightLambda> lambdas;
  std::string tol12_word;           ///< TOL12 (STS-1) as stored: X'40FFFFD4' and its exact value
  double cosine_step_fraction = 0;  ///< one step of 16^-6 in cos ρ near TOL12, as a fraction of λ
  std::uint64_t underflows = 0;     ///< counted over the λ measurements above
  std::uint64_t significance = 0;   ///< zero fractions from add/subtract (true zero stored)
};

/// A metric compared with a baseline run.
struct BaselineComparison {
  std::string metric;
  double baseline = 0;
  double current = 0;
  double tolerance = 0;  ///< allowed |current − baseline|, absolute, in the metric's unit
  bool regressed = false;
};

/// λ versus outer roll for one variant and tracker (issue 10), from its decisions through
/// TNB_CL in double; the curve itself is a figure.
struct SystemLambda {
  std::string variant;
  std::string tracker;  ///< "-Y" | "-Z"
  double at0_deg_s = 0, at90_deg_s = 0;
  double worst_deg_s = 0, worst_outer_roll_deg = 0, mean_deg_s = 0;
  double derived_worst_deg_s = 0, derived_mean_deg_s = 0;
  double max_rel_dev = 0;  ///< against the derived curve (approx_dp, exact_dp)
  bool checked = false;
  bool within_window = true;
};

/// P(accept | rate) of one variant in one arithmetic (or the ideal test), with 95 % Wilson
/// intervals per rate bin, its 50 % rate and the accepted debris fraction.
struct SystemAcceptance {
  std::string variant;     ///< "ideal" for the oracle's test on the same noisy samples
  std::string arithmetic;  ///< double | hfp32 | ... | oracle
  std::vector<double> rate_deg_s, p, lo, hi;
  double rate50_deg_s = 0;     ///< 0: the curve never crosses 50 %
  double rate50_se_deg_s = 0;  ///< its standard error (fit on the rate cells)
  double ratio_to_ideal = 0, ratio_se = 0;
  /// Fractions of all debris with 95 % intervals: stratified over the rate bins where
  /// `*_stratified`, else the pooled Wilson interval (fewer than 10 counted or not counted).
  double debris_fraction = 0, debris_lo = 0, debris_hi = 0;
  double excess_fraction = 0, excess_lo = 0, excess_hi = 0;  ///< accepted, ideal rejected
  double missed_fraction = 0, missed_lo = 0, missed_hi = 0;  ///< rejected, ideal accepted
  bool debris_stratified = false, excess_stratified = false, missed_stratified = false;
  std::uint64_t excess_trials = 0, missed_trials = 0;  ///< the counts behind the two fractions
  std::vector<std::string> rests_on;                   ///< ids in the assumption register
  /// excess and missed on trials outside the tolerance band around the limit (the plans'
  /// lambda tolerance): decisions a correct test within that tolerance never makes.
  double far_excess_fraction = 0, far_excess_hi = 0, far_missed_fraction = 0, far_missed_hi = 0;
  std::uint64_t far_excess_trials = 0, far_missed_trials = 0;
  /// trials on which the test took a program interrupt (exponent overflow, divide by zero)
  /// and decided nothing: counted among the rejects, and a failure of R-LOS-CHAIN
  std::uint64_t interrupted_trials = 0;
};

/// One variant judged in one arithmetic plan (issue 20): lambda at the memo's point in the
/// plan's LOS arithmetic (R-LOS-SENS), the debris Monte Carlo through TNB_CL in the plan
/// (R-LOS-CHAIN), the verdict, and what TOL12 would bring lambda to lambda_ideal there.
struct PlanVerdict {
  std::string variant;
  std::string plan;
  bool production = false;  ///< a production variant (false: the run's test candidate)
  bool gating = false;      ///< the candidate in its plan: the candidate gate judges this row
  bool reported = false;    ///< the plan the variant's requirement rows report (its own)
  bool passed = false;
  std::vector<std::string> failing;  ///< requirement ids not met in this plan
  std::string why;                   ///< the failing measurements and their tolerances
  bool lambda_measured = false;
  double lambda_deg_s = 0, lambda_excess = 0;  ///< excess: lambda / lambda_ideal - 1
  bool chain_measured = false;
  double ratio = 0, ratio_se = 0;  ///< 50 % rate through TNB_CL / the ideal test's
  double far_excess = 0, far_excess_hi = 0, far_missed = 0, far_missed_hi = 0;
  std::uint64_t far_excess_trials = 0, far_missed_trials = 0;
  std::uint64_t interrupted_trials = 0;  ///< Monte Carlo trials the test took an interrupt on
  double margin = 0;  ///< the smallest of the requirement margins, relative (negative: failed)
  bool tol12_found = false;
  std::string tol12_word, tol12_decimal, tol12_note;
  double tol12_lambda_deg_s = 0, tol12_excess = 0;
  double tol12_steps = 0;  ///< the word less the reference TOL12's, in last-digit units
};

/// The arithmetic plans a run judged in, the tolerance, and every variant × plan verdict.
struct PlanSection {
  std::vector<std::string> plans;  ///< "SCALAR: LOS test and TNB_CL in SCALAR ..."
  std::string candidate_plan;
  int tolerance_steps = 0;
  double step = 0;       ///< one step of the short format's cosine at TOL12, relative in lambda
  double tolerance = 0;  ///< tolerance_steps * step
  std::string derivation;
  std::vector<PlanVerdict> verdicts;
};

/// The Monte Carlo's raw counts (analysis::McCounts as stored): what shards carry, so a
/// merge sums them and summarises once. trials and ideal per rate cell (bin ·
/// analysis::cells_per_bin(bins) + cell), accepted per (arith · variants + variant) · cells +
/// cell, excess and missed (and their parts outside the tolerance band, far_excess and
/// far_missed) and the interrupted trials per (arith · variants + variant) · bins + bin,
/// near_limit per bin.
struct SystemCounts {
  int bins = 0, variants = 0, arithmetics = 0;
  std::vector<std::uint64_t> trials, ideal, accepted, excess, missed, near_limit;
  std::vector<std::uint64_t> far_excess, far_missed;  ///< as excess and missed, outside the band
  std::vector<std::uint64_t> interrupted;  ///< the test took a program interrupt (a reject)
};

/// The flight-geometry analyses: the chain, the trackers, λ per attitude, the debris Monte
/// Carlo. `assumptions` states every convention and distribution the numbers rest on.
struct SystemAnalysis {
  bool ran = false;
  std::vector<std::string> assumptions;
  std::vector<SystemLambda> lambdas;
  std::uint64_t trials = 0;      ///< Monte Carlo trials (each through every variant and arithmetic)
  std::uint64_t near_limit = 0;  ///< trials the ideal test decided at 40 digits (filter)
  std::uint64_t seed = 0;
  double sigma_arcsec = 0, rate_min_deg_s = 0, rate_max_deg_s = 0;
  int rate_bins = 0;
  std::vector<SystemAcceptance> acceptance;  ///< the ideal first
  SystemCounts counts;                       ///< the counts acceptance was summarised from
};

/// One alternative of the assumption register that the sensitivity table computes (issue 19,
/// item 4): a column of the table.
struct SensitivityAlternative {
  std::string assumption;  ///< the register id: "A-ADD", "RT-SQRT/RT-UNIT/RT-CROSS", ...
  std::string label;       ///< what the alternative is: "wide add", "σ halved (10 arcsec)"
  std::string baseline;    ///< the baseline it replaces, as a condition: "the add keeps a guard
                           ///< digit (A-ADD)": what a finding "holds only if"
};

/// One headline number under the baseline or one alternative.
struct SensitivityCell {
  bool applicable = false;  ///< false: the number does not rest on the assumption (note says why)
  bool measured = false;    ///< false: not measurable (λ NaN, no 50 % crossing)
  double value = 0;         ///< λ/λ_ideal − 1, or the 50 % rate's ratio to the ideal test's
  double se = 0;            ///< the ratio's standard error (0 for λ)
  std::uint64_t far_accepted = 0, far_rejected = 0;  ///< far decisions (quantity "far")
  bool holds = false;    ///< the number within its tolerance (its conclusion)
  bool changes = false;  ///< an alternative whose conclusion differs from the baseline's
  std::string note;
};

/// A headline flight number: its baseline and one cell per alternative, in the section's
/// column order.
struct SensitivityRow {
  std::string quantity;    ///< "lambda_excess" | "ratio" | "far"
  std::string variant;     ///< a production variant
  std::string arithmetic;  ///< hfp32 | hfp64 (λ at the memo's point) | SCALAR (the chain)
  std::vector<std::string> rests_on;  ///< ids in the assumption register
  SensitivityCell baseline;
  std::vector<SensitivityCell> alternatives;
};

/// Every headline flight number under the baseline and each alternative of the assumptions
/// it rests on, with whether its conclusion changes (verify/sensitivity.hpp).
struct SensitivitySection {
  bool ran = false;
  std::string baseline;  ///< the baseline in words
  int tolerance_steps = 0;
  double tolerance = 0;      ///< relative, the plans' lambda tolerance
  double ratio_sigmas = 0;   ///< the ratio's verdict reads this many standard errors
  std::uint64_t trials = 0;  ///< Monte Carlo trials per alternative
  std::vector<SensitivityAlternative> alternatives;
  std::vector<SensitivityRow> rows;
};

/// A part of a record computed apart from the run that assembles it (verify's analysis
/// units, which run in the workers and travel in shards): the figures, the variant
/// comparison's rows, and the metrics they give.
struct RecordPart {
  std::vector<Figure> figures;
  std::vector<AccuracyStats> accuracy;
  std::map<std::string, double> metrics;
};

struct RunRecord {
  std::string schema = "dpcheck-run/1";
  std::string case_name;           ///< from the configuration
  std::string change_request;      ///< change-request number, e.g. "CR-79-0043"; "": none named
  std::string change_title;        ///< its title
  std::string change_description;  ///< the proposed change in one sentence
  std::string candidate;           ///< the variant gated
  Provenance provenance;
  std::vector<TolCase> tol_cases;
  std::map<std::string, Quantity>
      memo_values;  ///< oracle: eq1, eq3, lambda_ideal, lambda_approx, degradation ...
  std::vector<Gate> gates;
  bool passed = false;  ///< every gate passed
  std::vector<RequirementResult> requirements;
  std::vector<std::string> requirements_without_check;
  std::vector<std::string> checks_without_requirement;
  std::vector<AccuracyStats> accuracy;
  FlightArithmetic flight;
  SystemAnalysis system;           ///< issue 10: the four-gimbal chain, trackers, debris acceptance
  PlanSection plans;               ///< issue 20: every variant judged in each arithmetic plan
  SensitivitySection sensitivity;  ///< issue 19: headline numbers under the alternatives
  std::vector<PropertyRun> properties;
  std::vector<MutantRun> mutants;
  std::vector<MutantRate> mutant_rates;  ///< one per arithmetic, in kAllScalars order
  std::vector<Figure> figures;
  std::vector<Finding> findings;
  std::vector<Assumption> assumption_register;  ///< every modelling assumption (verify/assumptions)
  std::vector<BaselineComparison> baseline;     ///< empty without --baseline
  std::map<std::string, double> metrics;  ///< flat metric id → value, what --baseline compares
};

}  // namespace dpcheck::reports
