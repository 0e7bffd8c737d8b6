#pragma once
// The run record's metric keys (results.json "metrics": what --baseline compares), built in
// one place for the steps that write them and for the findings, the sensitivity table and the
// merge checks that read them (issue 21): a key spelled two ways is a metric that silently
// goes missing.
#include <array>
#include <string>
#include <string_view>

namespace dpcheck::reports::metric_key {

namespace detail {
inline std::string joined(std::string_view head, std::string_view a, std::string_view b,
                          std::string_view c = "", std::string_view d = "") {
  std::string k(head);
  for (std::string_view part : {a, b, c, d})
    if (!part.empty()) (k += '.') += part;
  return k;
}
}  // namespace detail

/// The heads of the keys that are proofs and counts rather than measurements (the baseline
/// compares them exactly, or nearly: verify/baseline.cpp).
inline constexpr std::string_view kMemo = "memo", kOracle = "oracle", kProperty = "property",
                                  kMutants = "mutants", kBenign = "benign";
/// Whether key is one of head's: "head.…".
inline bool has_head(std::string_view key, std::string_view head) {
  return key.size() > head.size() && key.substr(0, head.size()) == head && key[head.size()] == '.';
}

/// A memo quantity at the memo's own point, as the oracle proves it: "memo.Q" (also its key in
/// record.memo_values and its name in the requirements catalogue's metric checks).
inline std::string memo(std::string_view quantity) { return detail::joined(kMemo, quantity, ""); }
/// The oracle's certification: "oracle.min_certified_digits", "oracle.cross_checks_failed".
inline std::string oracle(std::string_view field) { return detail::joined(kOracle, field, ""); }
/// Whether a property run failed (1) or not (0): "property.ID.V.S.failed".
inline std::string property_failed(std::string_view id, std::string_view variant,
                                   std::string_view scalar) {
  return detail::joined(kProperty, id, variant, scalar, "failed");
}
/// The mutant self-check's counts over every arithmetic, or in one: "mutants[.A].F" for the
/// mutants, "benign[.A].F" for the benign candidates.
inline std::string mutants(std::string_view field, std::string_view arithmetic = "") {
  return detail::joined(kMutants, arithmetic, field);
}
inline std::string benign(std::string_view field, std::string_view arithmetic = "") {
  return detail::joined(kBenign, arithmetic, field);
}

/// λ measured from a variant's decisions: "lambda.V.S"; in the AP-101's formats with the short
/// add's reading, "lambda.V.S.P"; with the idealized run-time routines, "lambda.V.S.P.idealized".
inline std::string lambda(std::string_view variant, std::string_view scalar,
                          std::string_view add_policy = "", bool idealized = false) {
  return detail::joined("lambda", variant, scalar, add_policy, idealized ? "idealized" : "");
}
/// The same λ relative to λ_ideal, less 1: "lambda_excess.V.S[.P[.idealized]]".
inline std::string lambda_excess(std::string_view variant, std::string_view scalar,
                                 std::string_view add_policy = "", bool idealized = false) {
  return detail::joined("lambda_excess", variant, scalar, add_policy, idealized ? "idealized" : "");
}

/// The variant comparison's row of variant in scalar: "accuracy.V.S.F" for each field F.
inline constexpr std::array<const char*, 5> kAccuracyFields{
    "max_err_ulps", "rms_err_ulps", "max_err_arcsec", "max_norm_deviation", "cosines_above_one"};
inline std::string accuracy(std::string_view variant, std::string_view scalar,
                            std::string_view field) {
  return detail::joined("accuracy", variant, scalar, field);
}

/// The debris Monte Carlo's curve of variant in arithmetic: "system.debris.V.A.F".
inline std::string debris(std::string_view variant, std::string_view arithmetic,
                          std::string_view field) {
  return detail::joined("system.debris", variant, arithmetic, field);
}
/// λ versus outer roll of variant seen by tracker: "system.lambda.V.T.F".
inline std::string attitude_lambda(std::string_view variant, std::string_view tracker,
                                   std::string_view field) {
  return detail::joined("system.lambda", variant, tracker, field);
}

/// What Figures 1-3, Figure 2's simulation and the eq. (3) construction measure.
inline constexpr const char* kFigure1V3Zero = "figure1.max_rel_dev_v3_zero";
inline constexpr const char* kFigure1Sphere = "figure1.max_rel_dev_sphere";
inline constexpr const char* kFigure2 = "figure2.max_rel_dev";
inline constexpr const char* kFigure3Eq5 = "figure3.max_rel_dev_eq5";
inline constexpr const char* kFigure3Ideal = "figure3.max_rel_dev_ideal";
inline constexpr const char* kFigure3Cross = "figure3.max_rel_dev_cross";
inline constexpr const char* kSimulationMean = "simulation.mean_error_rad";
inline constexpr const char* kSimulationMax = "simulation.max_error_rad";
inline constexpr const char* kSimulationAboveOne = "simulation.fraction_cos_above_1";
inline constexpr const char* kEq3Plane = "eq3_construction.plane_rad";
inline constexpr const char* kEq3Straddle = "eq3_construction.straddle_rad";
inline constexpr const char* kEq3StraddleExcess = "eq3_construction.straddle_excess_rel";
/// Every key the figures' unit gives, in that order.
inline constexpr std::array<const char*, 12> kFigureKeys{
    kFigure1V3Zero,      kFigure1Sphere, kFigure2,        kFigure3Eq5,
    kFigure3Ideal,       kFigure3Cross,  kSimulationMean, kSimulationMax,
    kSimulationAboveOne, kEq3Plane,      kEq3Straddle,    kEq3StraddleExcess};

}  // namespace dpcheck::reports::metric_key
