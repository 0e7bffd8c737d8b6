#pragma once
// A second, independent reading of the HAL/S run-time SQRT (RUNASM/SQRT), for holding the
// emulator (flight/halsrt.cpp) to it bit for bit. It shares no code with the emulator: it
// reads the routine at the level of values, not registers. The seed is the routine's
// documented formula y0 = 16^P 4^-Q (A - B/(C + M)) with A, B, C decoded from the constant
// words as the comments give their meaning, the correction B/(C + M) an exact GMP rational
// cut to the routine's 2^-24 grid by the rule under test; the Newton passes are the
// independent exact model of the operations (hfp_model.hpp).
#include <cstdint>

#include "hfp_model.hpp"

namespace sqrtmodel {

/// How the fixed-point quotient reaches its 2^-24 grid.
enum class Grid { toward_zero, floor, nearest };

struct Steps {
  std::uint64_t seed = 0, y1 = 0, q = 0, result = 0;
  bool ok = true;  ///< false if an operation did not give a value (never expected)
};

/// SQRT of the positive normalized short word w; guard_digit selects the add rule.
Steps sqrt_steps(hfpmodel::Model& model, std::uint32_t w, bool guard_digit, Grid grid);

/// The correctly rounded (to nearest, half up) short root of a positive normalized word.
std::uint32_t rounded_root(hfpmodel::Model& model, std::uint32_t w);

}  // namespace sqrtmodel
