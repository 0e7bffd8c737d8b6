#pragma once
// Exact text for binary floating-point values: failures are printed so that pasting the
// line back replays the very same bits.
#include <optional>
#include <string>
#include <string_view>

namespace dpcheck::properties {

/// C99 hex-float text ("0x1.0624dd2f1a9fcp-9"), exact for every finite double.
std::string hex(double x);
/// Shortest-enough decimal that reads back to the same double (max_digits10 = 17).
std::string roundtrip(double x);
/// Parses hex-float text with its exponent ("0x1.8p-3"; "0x1.8" is incomplete), decimal text,
/// or an AP-101 hex word (X'40FFFFD4', short or long) whose value a double holds exactly,
/// completely; nullopt on junk, nan, inf or an incomplete number.
std::optional<double> parse_double(std::string_view text);

}  // namespace dpcheck::properties
