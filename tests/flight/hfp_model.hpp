#pragma once
// An independent model of System/360 hexadecimal floating point, for holding the emulator
// (flight/hfp.hpp) to the documented rules bit for bit. It shares no code with the
// emulator: it sees only bit patterns (uint64_t words), decodes them itself, and computes
// every result exactly with GMP integers before applying the rule of the Principles of
// Operation (A22-6821) in one explicit step.
//
// Why the model is exact: every HFP value, every binary double / long double and every
// decimal literal is a rational number with a power-of-two (or power-of-ten) denominator.
// Sums, products and the shifted operands of the guard-digit rule are held as n * 2^k with
// n an unbounded GMP integer, so they are exact; a quotient or a square root is reduced to
// an integer floor (mpz_tdiv_q, mpz_sqrt) at a scale at least two hex digits finer than
// the result's last digit, and truncating that floor to D digits equals truncating the real
// value (floor(floor(x * 16^m) / 16^j) = floor(x * 16^(m-j)) for x >= 0). No step rounds.
#include <gmp.h>

#include <cstdint>
#include <string>

namespace hfpmodel {

/// What an operation does: a stored word, or one of the machine's exceptions.
enum class Kind { value, overflow, divide_by_zero, invalid };

struct Result {
  Kind kind = Kind::value;
  std::uint64_t word = 0;          ///< the stored word (meaningful for Kind::value)
  std::uint64_t underflow = 0;     ///< 1 if a true zero was forced by exponent underflow
  std::uint64_t significance = 0;  ///< 1 if add/subtract gave a zero fraction
  friend bool operator==(const Result&, const Result&) = default;
};

/// The model of one format: digits = 6 (short, 32-bit word) or 14 (long, 64-bit word).
class Model {
 public:
  explicit Model(int digits);
  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  int digits() const { return digits_; }
  int word_bits() const { return digits_ == 6 ? 32 : 64; }
  /// A word is an operand if it is a true zero or has a non-zero first fraction digit.
  bool valid(std::uint64_t w) const;

  /// Add/subtract normalized (AER/SER, ADR/SDR). guard_digit: A22-6821's rule (the operand
  /// with the smaller characteristic truncated to D + 1 digits at the larger one's scale);
  /// otherwise the exact sum truncated once.
  Result add(std::uint64_t a, std::uint64_t b, bool subtract, bool guard_digit);
  /// The same rule for any two words of the format, normalized or not: A22-6821 defines
  /// Add Normalized for unnormalized operands too (a zero fraction with a characteristic
  /// takes part in the alignment), and the HAL/S SQRT adds one (flight/halsrt.cpp).
  Result add_any(std::uint64_t a, std::uint64_t b, bool subtract, bool guard_digit);
  Result multiply(std::uint64_t a, std::uint64_t b);
  Result divide(std::uint64_t a, std::uint64_t b);
  Result sqrt(std::uint64_t a);
  /// The exact sign of a - b (-1, 0, 1).
  int compare(std::uint64_t a, std::uint64_t b);

  /// Conversions from exact values; round = half up in magnitude, else truncation.
  Result from_double(double x, bool round);
  Result from_long_double(long double x, bool round);
  Result from_decimal(const std::string& text, bool round);
  /// A word of the other format (`from`, digits 6 or 14) truncated into this one.
  Result convert(const Model& from, std::uint64_t w);

  /// The exact value n * 2^k of a word: n into out (signed), returns k.
  long value_of(std::uint64_t w, mpz_t out) const;
  /// The word of the exact value n * 2^k (truncated or rounded to D digits).
  Result encode(const mpz_t n, long k, bool round);
  /// The exact value n * 2^k as a decimal literal that both parsers accept ("-15625e-5").
  static std::string decimal(const mpz_t n, long k);

 private:
  /// Truncates |n| * 2^k (n != 0) to a multiple of 2^grid, in place: n * 2^grid after.
  void truncate_to_grid(mpz_t n, long k, long grid);
  Result pack(bool negative, long exponent, const mpz_t fraction);
  Result encode_rational(bool negative, const mpz_t p, const mpz_t q, bool round);

  int digits_;
  mpz_t a_, b_, t_, u_, f_;  // scratch, reused across calls (no allocation per operation)
};

}  // namespace hfpmodel
