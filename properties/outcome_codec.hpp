#pragma once
// An Outcome as text and back, so a property run computed in another process or on another
// machine (a --jobs worker, a --shard record) is the same value in the process that reports.
#include <string>

#include "properties/outcome.hpp"

namespace dpcheck::properties {

/// A JSON object holding every field of o.
std::string encode(const Outcome& o);
/// The inverse of encode. Throws std::invalid_argument when text is not an encoded Outcome.
Outcome decode_outcome(const std::string& text);

}  // namespace dpcheck::properties
