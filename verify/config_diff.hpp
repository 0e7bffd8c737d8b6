#pragma once
// Where two runs' configurations differ, for the messages that refuse to combine them
// (shards of different runs, a baseline from another configuration): the field and both
// values, not just "different configurations".
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dpcheck::verify {

struct ConfigDifference {
  std::string field;  ///< e.g. "seed", "system.trials", "tol12_cases[1].tol12"
  std::string a, b;   ///< the two values as JSON text, each cut to a short excerpt
};

/// The first field, in canonical order, where two canonical_json() texts differ, skipping
/// the top-level fields named in ignore; nullopt when they agree. A text that is not JSON
/// differs as a whole (field "configuration").
std::optional<ConfigDifference> first_config_difference(
    std::string_view a, std::string_view b, const std::vector<std::string>& ignore = {});

}  // namespace dpcheck::verify
