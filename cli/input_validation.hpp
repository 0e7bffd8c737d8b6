#pragma once
// Checks on every number a user hands dpcheck. A number is accepted only as a strict
// decimal (oracle::Exact::parse_decimal) and compared against its range exactly, on its
// digits and power of ten, so no rounding can move a value across a limit (0.5 written
// as 0.4999...9 stays inside, 0.5000...01 stays outside). Failures throw UsageError.
#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "oracle/exact.hpp"
#include "oracle/oracle.hpp"

namespace dpcheck::cli {

/// An exact decimal value: ±0.d1d2...dn × 10^point with d1 and dn non-zero (or zero).
class DecimalValue {
 public:
  /// text must already satisfy oracle::Exact::parse_decimal.
  static DecimalValue from_validated(std::string_view text);
  bool is_zero() const { return digits_.empty(); }
  bool negative() const { return negative_; }
  DecimalValue abs() const;
  DecimalValue operator*(const DecimalValue& other) const;
  friend std::strong_ordering operator<=>(const DecimalValue& a, const DecimalValue& b);
  friend bool operator==(const DecimalValue& a, const DecimalValue& b) = default;
  /// Plain decimal text of the value (for messages), e.g. "192" or "-0.0025".
  std::string to_string() const;

 private:
  bool negative_ = false;
  std::string digits_;      ///< significant digits, no leading or trailing zeros
  std::int64_t point_ = 0;  ///< decimal exponent of the position before d1
};

/// A user's number: the text exactly as typed (a hex word: its exact decimal), the oracle's
/// exact form and its value.
struct Number {
  std::string text;
  oracle::Exact exact;
  DecimalValue value;
};

/// Names the place a value came from in messages: a flag ("--delta") or a CSV field.
using Where = std::string_view;

/// The value as it may appear inside a one-line message: control characters and bytes that
/// are not UTF-8 escaped as \xHH (text::printable_text), values over 80 bytes shortened.
std::string printable(std::string_view value);

/// Throws the one-line UsageError "<where> '<value>': <problem>; accepted: <accepted>".
[[noreturn]] void reject(Where where, std::string_view value, std::string_view problem,
                         std::string_view accepted);

/// Any strict decimal that is 0 or has magnitude within [1e-300, 1e300]. The magnitude
/// limit keeps every derived number (rates, products) finite in double.
Number parse_number(Where where, std::string_view text, std::string_view accepted);

inline constexpr std::string_view kDeltaAccepted = "a decimal number of radians with |delta| < 0.5";
inline constexpr std::string_view kTol12Accepted = "a decimal number with -1 < TOL12 < 1";
inline constexpr std::string_view kLambdaAccepted =
    "a decimal number of deg/s with lambda-ideal > 0 and lambda-ideal * interval < 180 deg";
inline constexpr std::string_view kIntervalAccepted = "a decimal number of seconds > 0";
inline constexpr std::string_view kDigitsAccepted = "an integer from 10 to 200";
inline constexpr std::string_view kVectorAccepted =
    "three decimal numbers X,Y,Z, not all zero, each |component| <= 1e15 and the largest "
    ">= 1e-15";
inline constexpr int kMinDigits = 10;
inline constexpr int kMaxDigits = 200;

Number parse_delta(Where where, std::string_view text);
Number parse_tol12(Where where, std::string_view text);
Number parse_interval(Where where, std::string_view text);
/// λ_ideal > 0 with λ_ideal · interval < 180 deg, so that TOL12 = cos(λ_ideal · interval) > −1.
Number parse_lambda_ideal(Where where, std::string_view text, const Number& interval);
int parse_digits(Where where, std::string_view text);

/// One component of a vector; where names it (e.g. a CSV field).
Number parse_component(Where where, std::string_view text);
/// Checks a whole vector: not zero and within the magnitude window of kVectorAccepted,
/// which keeps dot and cross products finite and normal even in float.
void check_vector(Where where, std::string_view text, const std::array<Number, 3>& v);
/// "X,Y,Z" from a flag.
std::array<Number, 3> parse_vector(Where where, std::string_view text);

/// Exactly one of --tol12 and --lambda-ideal, each already range-checked.
struct ToleranceInput {
  std::optional<Number> tol12;
  std::optional<Number> lambda_ideal;
  oracle::Tolerance to_oracle() const;
};
ToleranceInput parse_tolerance(const std::optional<std::string>& tol12,
                               const std::optional<std::string>& lambda_ideal,
                               const Number& interval);

/// ASCII whitespace stripped from both ends (CSV fields, CRLF line ends).
std::string_view trim(std::string_view s);

}  // namespace dpcheck::cli
