#pragma once
// A corpus record re-checked: the corpus format (properties/corpus.hpp) read, the property
// and variant looked up, the case run through the driver. Apart from the format so that the
// driver, which writes records, and the replay, which runs them, do not depend on each other.
#include <optional>
#include <string>
#include <string_view>

#include "properties/corpus.hpp"
#include "properties/property.hpp"
#include "variants/registry.hpp"

namespace dpcheck::properties {

/// Re-checks one record against the named property and variant (looked up in reg).
/// nullopt with *error set when the line is malformed or names an unknown property,
/// variant or scalar, or a scalar or variant the property does not apply to.
std::optional<Verdict> replay_line(std::string_view line, const variants::Registry& reg,
                                   std::string* error);
/// The same for a parsed record.
std::optional<Verdict> replay(const CorpusLine& c, const variants::Registry& reg,
                              std::string* error);

}  // namespace dpcheck::properties
