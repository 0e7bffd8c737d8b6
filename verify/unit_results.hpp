#pragma once
// The units' keys and results as data: what a step reads from a run's units, with no way to
// plan or compute them (verify/run_units.hpp does that, and calls the steps). Each unit has a
// stable key and a text result that depends on the run's configuration, seed and the unit
// alone.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "analysis/monte_carlo.hpp"
#include "verify/config.hpp"

namespace dpcheck::verify {

/// Unit key → its encoded result.
using UnitResults = std::map<std::string, std::string>;

/// The analyses that are not checks but feed them, as units: Figures 1-3 (with the simulation
/// and the eq. (3) construction) and the variant comparison (reports::RecordPart as JSON).
inline constexpr const char* kFiguresUnit = "analysis/figures";
inline constexpr const char* kComparisonUnit = "analysis/comparison";

std::string property_unit_key(const std::string& property_id, std::string_view variant,
                              std::string_view scalar);
std::string mutant_unit_key(std::string_view candidate);

/// Trials per Monte Carlo unit: 5000 trials cost about 65 ms of CPU (double and hfp32), a
/// grain that keeps the workers evenly loaded and the unit count small.
inline constexpr std::int64_t kMonteCarloBlock = 5000;
/// The trial blocks [begin, end) of a run of `trials` trials, in order.
std::vector<std::pair<std::int64_t, std::int64_t>> monte_carlo_blocks(std::int64_t trials);
std::string monte_carlo_unit_key(std::int64_t begin, std::int64_t end);
/// Counts as text and back (std::invalid_argument on text that is not encoded counts).
std::string encode(const analysis::McCounts& c);
analysis::McCounts decode_counts(const std::string& text);
/// The run's Monte Carlo counts: its blocks' counts summed in order.
analysis::McCounts monte_carlo_counts(const Config& config, const UnitResults& units);
/// The counts of a Monte Carlo run of `trials` trials whose block [b, e) is unit key_of(b, e):
/// its blocks' counts summed in order.
analysis::McCounts summed_counts(
    std::int64_t trials, const UnitResults& units,
    const std::function<std::string(std::int64_t, std::int64_t)>& key_of);

/// The result of unit key; throws std::runtime_error naming the key when it is missing
/// (a merge whose shards lack a unit).
const std::string& unit_result(const UnitResults& units, const std::string& key);

}  // namespace dpcheck::verify
