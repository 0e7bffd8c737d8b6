#pragma once
// The verify configuration: what to check and under which assumptions. Decimal numbers
// are kept as the text the user wrote (validated) so they reach the oracle exactly.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dpcheck::verify {

struct TolCaseConfig {
  std::string name;
  std::optional<std::string> lambda_ideal_deg_s;  ///< exactly one of these two
  std::optional<std::string> tol12;
  bool assumption = false;  ///< true: not in the memo; the report labels it
  std::string note;         ///< the source, or the assumption spelled out
  std::string test =
      "inner_product";  ///< which Figure 3 curve family: inner_product | cross_product
};

/// The flight-geometry analyses (issue 10): the debris Monte Carlo and λ versus outer roll.
/// Every value here is an assumption of the run (labelled in the report), not the memo's.
struct SystemConfig {
  long long trials = 40000;                    ///< Monte Carlo trials per variant and arithmetic
  std::string noise_arcsec = "20";             ///< per-sample noise σ per field axis, >= 0
  std::string debris_rate_min_deg_s = "0.01";  ///< log-uniform debris rates, > 0
  std::string debris_rate_max_deg_s = "1";
  int rate_bins = 80;                    ///< acceptance-curve bins of equal log width
  std::string inner_roll_max_deg = "1";  ///< inner roll uniform in ±this (held near null)
  int outer_roll_steps = 72;             ///< λ-versus-outer-roll grid: 360°/steps
};

struct Config {
  std::string case_name = "STS-1 star tracker LOS rate test, roll/pitch DP matrix";
  /// The change request the run is evidence for: its id ("CR-79-0043"), title and the
  /// proposed change in one sentence. All empty: no change request named (the first screen
  /// says so and how to name one).
  std::string change_request;
  std::string change_title;
  std::string change_description;
  /// The change the evidence supports: the cross-product test (the memo's fix 3) meets every
  /// requirement in every plan; the exact matrix (the memo's recommendation) rejects real star
  /// passes through TNB_CL in SCALAR and MIXED, the unitized end points decide otherwise than
  /// the ideal test far from the limit there (issue 20; the report's plan table).
  std::string candidate = "cross_product";
  std::string interval_s = "3.2";
  std::string delta_rad = "0.002";      ///< δ at which requirements are evaluated
  std::string delta_max_rad = "0.002";  ///< figures sweep δ over [0, delta_max]
  int delta_points = 21;
  std::vector<TolCaseConfig> tol_cases;  ///< the first is the reference (STS-1)
  int cases = 1000;
  std::uint64_t seed = 19791001;
  int simulation_pairs = 2000;  ///< Figure 2's simulated mean: pairs per δ
  std::string baseline_rel_tolerance = "1e-9";
  SystemConfig system;
  /// The arithmetic plans (verify/plan.hpp) every production variant is judged in.
  std::vector<std::string> plans{"SCALAR", "DOUBLE", "MIXED"};
  /// The candidate's plan; empty: the candidate's own default (variants::Entry::plan).
  std::string plan;
  /// The flight-arithmetic sensitivity tolerance in steps of the short format's cosine at
  /// the reference TOL12 (one step, 16^-6 in cos rho, moves lambda by about 1.14 %):
  /// |lambda / lambda_ideal - 1| <= steps * step in every plan (requirements.json, R-LOS-SENS).
  int lambda_tolerance_steps = 5;
};

/// The built-in configuration (memo values; the two extra TOL12 cases are assumptions).
Config default_config();

/// A configuration error: file, line, key and what is accepted, as one line.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads and validates a configuration file; throws ConfigError.
Config load_config(const std::filesystem::path& path);
/// The same for text already read (file is used in messages).
Config parse_config(std::string_view text, const std::string& file);

/// The effective configuration as canonical JSON (fixed key order, decimals as strings).
std::string canonical_json(const Config& c);

}  // namespace dpcheck::verify
