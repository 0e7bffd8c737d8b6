#include "cli/input_validation.hpp"

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cctype>
#include <limits>

#include "cli/command.hpp"
#include "flight/hfp.hpp"
#include "text/utf8.hpp"

namespace dpcheck::cli {
namespace {

// Exponents beyond this are saturated: any such number is far outside every accepted
// range, so the saturated value still compares on the right side of each limit.
constexpr std::int64_t kExponentCap = 1'000'000'000'000'000LL;

std::int64_t saturating_exponent(std::string_view digits, bool negative) {
  std::int64_t e = 0;
  for (char c : digits) {
    e = e * 10 + (c - '0');
    if (e > kExponentCap) {
      e = kExponentCap;
      break;
    }
  }
  return negative ? -e : e;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

DecimalValue exact_value(std::string_view text) { return DecimalValue::from_validated(text); }

}  // namespace

DecimalValue DecimalValue::from_validated(std::string_view text) {
  DecimalValue d;
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) d.negative_ = text[i++] == '-';
  std::string all;  // integer and fraction digits
  std::int64_t integer_digits = 0;
  for (; i < text.size() && is_digit(text[i]); ++i, ++integer_digits) all += text[i];
  if (i < text.size() && text[i] == '.')
    for (++i; i < text.size() && is_digit(text[i]); ++i) all += text[i];
  std::int64_t exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool negative_exponent = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative_exponent = text[i++] == '-';
    exponent = saturating_exponent(text.substr(i), negative_exponent);
  }
  const auto first = all.find_first_not_of('0');
  if (first == std::string::npos) {
    d.negative_ = false;  // -0 and +0 are the same input
    return d;
  }
  const auto last = all.find_last_not_of('0');
  d.digits_ = all.substr(first, last - first + 1);
  d.point_ = integer_digits - static_cast<std::int64_t>(first) + exponent;
  return d;
}

DecimalValue DecimalValue::abs() const {
  DecimalValue d = *this;
  d.negative_ = false;
  return d;
}

DecimalValue DecimalValue::operator*(const DecimalValue& other) const {
  if (is_zero() || other.is_zero()) return DecimalValue{};
  using boost::multiprecision::cpp_int;
  const cpp_int product = cpp_int(digits_) * cpp_int(other.digits_);
  const std::string p = product.str();
  // Each factor is 0.digits × 10^point = digits × 10^(point − n).
  const std::int64_t scale = point_ - static_cast<std::int64_t>(digits_.size()) + other.point_ -
                             static_cast<std::int64_t>(other.digits_.size());
  DecimalValue d;
  d.negative_ = negative_ != other.negative_;
  d.digits_ = p.substr(0, p.find_last_not_of('0') + 1);
  d.point_ = static_cast<std::int64_t>(p.size()) + scale;
  return d;
}

std::strong_ordering operator<=>(const DecimalValue& a, const DecimalValue& b) {
  const int sa = a.is_zero() ? 0 : (a.negative_ ? -1 : 1);
  const int sb = b.is_zero() ? 0 : (b.negative_ ? -1 : 1);
  if (sa != sb || sa == 0) return sa <=> sb;
  std::strong_ordering magnitude = a.point_ <=> b.point_;
  if (magnitude == 0) {
    // Same leading position: digit strings compare like the fractions they spell.
    const int c = a.digits_.compare(b.digits_);
    magnitude = c <=> 0;
  }
  return sa > 0 ? magnitude : 0 <=> magnitude;
}

std::string DecimalValue::to_string() const {
  if (is_zero()) return "0";
  std::string s = negative_ ? "-" : "";
  const auto n = static_cast<std::int64_t>(digits_.size());
  if (point_ > 30 || point_ < -30) {  // scientific for extreme exponents
    s += digits_.substr(0, 1);
    if (n > 1) s += "." + digits_.substr(1);
    return s + "e" + std::to_string(point_ - 1);
  }
  if (point_ <= 0) return s + "0." + std::string(static_cast<std::size_t>(-point_), '0') + digits_;
  if (point_ >= n) return s + digits_ + std::string(static_cast<std::size_t>(point_ - n), '0');
  return s + digits_.substr(0, static_cast<std::size_t>(point_)) + "." +
         digits_.substr(static_cast<std::size_t>(point_));
}

std::string printable(std::string_view value) {
  constexpr std::size_t kMax = 80;
  std::string out = text::printable_text(value.substr(0, kMax));
  if (value.size() > kMax) out += "...";
  return out;
}

void reject(Where where, std::string_view value, std::string_view problem,
            std::string_view accepted) {
  std::string m(where);
  m += " '" + printable(value) + "': ";
  m += problem;
  m += "; accepted: ";
  m += accepted;
  throw UsageError(m);
}

namespace {

// An AP-101 value as printed in reports, replay lines and the corpus: X'hhhhhhhh' (short)
// or X'hhhhhhhhhhhhhhhh' (long). It stands for its exact decimal value.
std::optional<std::string> hex_word_decimal(Where where, std::string_view text,
                                            std::string_view accepted) {
  if (text.size() < 3 || (text[0] != 'X' && text[0] != 'x') || text[1] != '\'') return std::nullopt;
  std::string error;
  if (text.size() == 11) {
    flight::hfp32 h;
    if (flight::parse_hex_word(text, h, error)) return flight::exact_decimal(h);
  } else if (text.size() == 19) {
    flight::hfp64 h;
    if (flight::parse_hex_word(text, h, error)) return flight::exact_decimal(h);
  } else {
    error = "has neither 8 (short) nor 16 (long) hex digits";
  }
  // parse_hex_word quotes the word and lists its own accepted forms; reject does both.
  const std::string quoted = "'" + std::string(text) + "' ";
  if (error.rfind(quoted, 0) == 0) error.erase(0, quoted.size());
  error = error.substr(0, error.find("; accepted"));
  reject(where, text, "not an AP-101 hex word: " + error,
         "X'hhhhhhhh' (short) or X'hhhhhhhhhhhhhhhh' (long) with a normalized fraction or a "
         "true zero, or " +
             std::string(accepted));
}

}  // namespace

Number parse_number(Where where, std::string_view given, std::string_view accepted) {
  const std::optional<std::string> word = hex_word_decimal(where, given, accepted);
  const std::string_view text = word ? std::string_view(*word) : given;
  const std::optional<oracle::Exact> exact = oracle::Exact::parse_decimal(text);
  if (!exact)
    reject(where, text,
           "not a plain decimal number or hex word X'hhhhhhhh' (no nan, inf, C hex floats, "
           "spaces or trailing text)",
           accepted);
  Number n{std::string(text), *exact, DecimalValue::from_validated(text)};
  if (!n.value.is_zero()) {
    static const DecimalValue kSmall = exact_value("1e-300");
    static const DecimalValue kLarge = exact_value("1e300");
    const DecimalValue m = n.value.abs();
    if (m < kSmall || m > kLarge)
      reject(where, text,
             "magnitude outside 1e-300..1e300 (the range dpcheck accepts for any input)", accepted);
  }
  return n;
}

Number parse_delta(Where where, std::string_view text) {
  Number n = parse_number(where, text, kDeltaAccepted);
  static const DecimalValue kHalf = exact_value("0.5");
  if (n.value.abs() >= kHalf) reject(where, text, "|delta| is not < 0.5", kDeltaAccepted);
  return n;
}

Number parse_tol12(Where where, std::string_view text) {
  Number n = parse_number(where, text, kTol12Accepted);
  static const DecimalValue kOne = exact_value("1");
  if (n.value.abs() >= kOne) reject(where, text, "not strictly between -1 and 1", kTol12Accepted);
  return n;
}

Number parse_interval(Where where, std::string_view text) {
  Number n = parse_number(where, text, kIntervalAccepted);
  if (n.value <= DecimalValue{}) reject(where, text, "not > 0", kIntervalAccepted);
  return n;
}

Number parse_lambda_ideal(Where where, std::string_view text, const Number& interval) {
  Number n = parse_number(where, text, kLambdaAccepted);
  if (n.value <= DecimalValue{}) reject(where, text, "not > 0", kLambdaAccepted);
  static const DecimalValue kHalfTurnDeg = exact_value("180");
  const DecimalValue angle = n.value * interval.value;
  if (angle >= kHalfTurnDeg)
    reject(where, text,
           "lambda-ideal * interval (" + interval.text + " s) = " + angle.to_string() +
               " deg is not < 180, so cos(lambda-ideal * interval) would not be > -1",
           kLambdaAccepted);
  return n;
}

int parse_digits(Where where, std::string_view text) {
  std::string_view t = text;
  bool negative = false;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    negative = t[0] == '-';
    t.remove_prefix(1);
  }
  if (t.empty() || !std::all_of(t.begin(), t.end(), is_digit))
    reject(where, text, "not an integer", kDigitsAccepted);
  const std::size_t nz = std::min(t.find_first_not_of('0'), t.size());
  t.remove_prefix(nz);
  if (negative || t.size() > 3) reject(where, text, "out of range", kDigitsAccepted);
  int v = 0;
  for (char c : t) v = v * 10 + (c - '0');
  if (v < kMinDigits || v > kMaxDigits) reject(where, text, "out of range", kDigitsAccepted);
  return v;
}

Number parse_component(Where where, std::string_view text) {
  return parse_number(where, trim(text), kVectorAccepted);
}

void check_vector(Where where, std::string_view text, const std::array<Number, 3>& v) {
  static const DecimalValue kSmall = exact_value("1e-15");
  static const DecimalValue kLarge = exact_value("1e15");
  DecimalValue largest;
  for (const Number& c : v) {
    const DecimalValue m = c.value.abs();
    if (m > kLarge)
      reject(where, text, "a component is larger than 1e15 in magnitude", kVectorAccepted);
    largest = std::max(largest, m);
  }
  if (largest.is_zero()) reject(where, text, "zero vector", kVectorAccepted);
  if (largest < kSmall)
    reject(where, text, "every component is below 1e-15 in magnitude", kVectorAccepted);
}

std::array<Number, 3> parse_vector(Where where, std::string_view text) {
  std::array<std::string_view, 3> parts;
  std::size_t count = 0;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    if (count == parts.size()) reject(where, text, "more than three components", kVectorAccepted);
    parts[count++] = rest.substr(0, comma);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (count != parts.size()) reject(where, text, "fewer than three components", kVectorAccepted);
  std::array<Number, 3> v;
  for (std::size_t i = 0; i < parts.size(); ++i)
    v[i] = parse_component(std::string(where) + " component " + std::to_string(i + 1), parts[i]);
  check_vector(where, text, v);
  return v;
}

oracle::Tolerance ToleranceInput::to_oracle() const {
  oracle::Tolerance t;
  if (tol12) t.tol12 = tol12->exact;
  if (lambda_ideal) t.lambda_ideal_deg_s = lambda_ideal->exact;
  return t;
}

ToleranceInput parse_tolerance(const std::optional<std::string>& tol12,
                               const std::optional<std::string>& lambda_ideal,
                               const Number& interval) {
  constexpr std::string_view kExactlyOne = "exactly one of --tol12 T and --lambda-ideal DEG_PER_S";
  if (tol12 && lambda_ideal)
    throw UsageError("--tol12 '" + printable(*tol12) + "' and --lambda-ideal '" +
                     printable(*lambda_ideal) +
                     "': both given; accepted: " + std::string(kExactlyOne));
  if (!tol12 && !lambda_ideal)
    throw UsageError("--tol12 / --lambda-ideal: neither given; accepted: " +
                     std::string(kExactlyOne));
  ToleranceInput t;
  if (tol12) t.tol12 = parse_tol12("--tol12", *tol12);
  if (lambda_ideal) t.lambda_ideal = parse_lambda_ideal("--lambda-ideal", *lambda_ideal, interval);
  return t;
}

std::string_view trim(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n\v\f";
  const auto b = s.find_first_not_of(kSpace);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(kSpace);
  return s.substr(b, e - b + 1);
}

}  // namespace dpcheck::cli
