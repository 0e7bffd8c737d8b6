#pragma once
// Inputs to the oracle held without rounding. A user's number arrives as the decimal text
// they typed; a generated test input arrives as a double, which is an exact dyadic
// rational. Either converts into an oracle real type with one correct rounding.
#include <optional>
#include <string>
#include <string_view>

namespace dpcheck::oracle {

class Exact {
 public:
  /// Strict decimal: [+-]digits[.digits][(e|E)[+-]digits]. No hex, inf, nan, spaces.
  static std::optional<Exact> parse_decimal(std::string_view text);
  /// A finite double, taken exactly.
  static Exact from_double(double x);

  /// The number in real type R (an oracle backend type), correctly rounded.
  template <class R>
  R to() const {
    return is_double_ ? R(double_) : R(text_);
  }
  /// Decimal text as given, or the double in round-trip hex-float form.
  std::string text() const;
  bool is_double() const { return is_double_; }

 private:
  std::string text_;
  double double_ = 0.0;
  bool is_double_ = false;
};

}  // namespace dpcheck::oracle
