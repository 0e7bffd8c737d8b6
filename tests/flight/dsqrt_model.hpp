#pragma once
// A second, independent reading of the HAL/S run-time DSQRT (RUNASM/DSQRT), for holding the
// emulator (flight/halsrt_long.cpp) to it bit for bit. It shares no code with the emulator and
// reads the routine at the level of values, not registers: the seed is the quadratic
// (A M + B) M + C of the listing's comments, its coefficients the halfword constants read as
// signed fractions, evaluated in exact GMP rationals and cut only where the instructions cut
// (MH's multiplicand is M's leading 15 bits, MR's product falls to 2^-31, the shift to 2^-24);
// the root's characteristic is 64 + ceil(e/2) and its fraction 4 q (even e) or q (odd e), as
// the routine's comments describe. The floating-point steps are the exact operation model
// (hfp_model.hpp) in the listing's order.
#include <cstdint>

#include "hfp_model.hpp"

namespace dsqrtmodel {

struct Options {
  bool guard_digit = true;   ///< the add rule (A-ADD)
  bool mr_full_word = true;  ///< MR's multiplicand and multiplier: 32 bits (else 16)
  bool long_square = true;   ///< MER's product in the long pair (else its short part)
  int a_offset = 0;          ///< added to the first coefficient A (a known-bad reading)
  bool mask = true;          ///< the final AND of the low word with X'FFC00000'
};

struct Steps {
  std::uint64_t seed = 0, x2 = 0, residual = 0, quotient = 0, result = 0;
  bool ok = true;         ///< false if a step did not give a value
  bool overflow = false;  ///< a step overflowed (the machine's program interrupt)
};

/// DSQRT of the positive normalized long word w.
Steps dsqrt_steps(hfpmodel::Model& s, hfpmodel::Model& l, std::uint64_t w, const Options& o);

/// The signed error of the long word r against the exact root of the positive long word w, in
/// units of the last digit of r's characteristic (exact, as a double).
double error_in_last_digits(hfpmodel::Model& l, std::uint64_t r, std::uint64_t w);

}  // namespace dsqrtmodel
