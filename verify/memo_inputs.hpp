#pragma once
// What every verify analysis takes from the configuration and the oracle: TOL12 per
// configured case, the memo's eqs. (1)-(5) at a δ, and the δ grids of the figures. Apart
// from Figure 2's simulation (verify/simulation.hpp), which used to hold them.
#include <string>
#include <vector>

#include "oracle/oracle.hpp"
#include "verify/config.hpp"

namespace dpcheck::verify {

/// Digits requested from the oracle by the analyses: 45 so that TOL12 handed to an mp50
/// variant, and the references its results are compared with, carry more digits than it.
inline constexpr int kOracleDigits = 45;

/// The oracle's tolerance for a configured case (TOL12 or λ_ideal, exactly as written).
oracle::Tolerance tolerance_of(const TolCaseConfig& tc);

/// TOL12 as an exact decimal for the variants: the configured text, or for a case given as
/// λ_ideal the oracle's certified cos(λ_ideal · interval) to kOracleDigits digits.
std::string tol12_decimal(const TolCaseConfig& tc, const std::string& interval_s);

/// The oracle's eqs. (1)-(5) at δ (decimal text) for one case, kOracleDigits digits.
oracle::MemoAnswer memo_at(const std::string& delta_decimal, const TolCaseConfig& tc,
                           const std::string& interval_s);

/// n decimals from 0 to delta_max inclusive, evenly spaced (Figure 3's linear axis). Each
/// text, rounded to 15 significant digits, is the exact δ handed to oracle and variants.
std::vector<std::string> linear_delta_grid(const std::string& delta_max, int n);

/// Decades the log-scaled figures span below delta_max.
inline constexpr int kLogDecades = 3;
/// n decimals from delta_max·10^-kLogDecades to delta_max, evenly spaced in log δ
/// (Figures 1 and 2), 15 significant digits each.
std::vector<std::string> log_delta_grid(const std::string& delta_max, int n);

}  // namespace dpcheck::verify
