#pragma once
// The one JSON shape dpcheck gives every real number it reports:
//   {"value": <double>, "decimal": "<text>", "certified_digits": <int>, "certified": <bool>}
// value is a JSON number that parses back to the identical double (nlohmann::json prints
// doubles in round-trip form); decimal carries the digits a double cannot.
#include <nlohmann/json.hpp>

#include "cli/input_validation.hpp"
#include "oracle/certified.hpp"

namespace dpcheck::cli {

/// Insertion-ordered, so output reads in the order it is built and is deterministic.
using Json = nlohmann::ordered_json;

/// An oracle result. "note" is added when the oracle could not certify it.
Json certified_json(const oracle::Certified& c);

/// An exact user input in the same shape: nearest double, the text as typed, and
/// certified_digits = digits, since an input is exact to any number of digits.
Json input_json(const Number& x, int digits);

/// The double nearest to a validated decimal (one correct rounding).
double nearest_double(const Number& x);

}  // namespace dpcheck::cli
