#pragma once
// Number text for reports: locale-independent (fmt never consults the C locale for these
// formats) and fixed in precision, so the same record always gives the same bytes.
#include <cstdint>
#include <string>

namespace dpcheck::reports {

/// `sig` significant digits, shortest of fixed/exponent ("%g" style); "NaN", "inf", "-inf".
std::string format_number(double v, int sig = 6);

/// Fixed `decimals` after the point; never "-0.00" (a sign flip of zero is not a change).
std::string format_fixed(double v, int decimals);

/// The exact decimal value of ±mantissa × 2^exp2 (every binary fraction has one), with no
/// exponent: "0.001953125", "-3", "1208925819614629174706176". mantissa 0 gives "0".
std::string exact_decimal(std::uint64_t mantissa, int exp2, bool negative = false);

}  // namespace dpcheck::reports
