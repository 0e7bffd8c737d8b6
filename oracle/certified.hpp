#pragma once
#include <string>

namespace dpcheck::oracle {

/// An oracle result with the number of decimal digits it can be trusted to.
/// certified_digits counts the significant digits on which two successive precisions of
/// the primary backend (MPFR) agree, confirmed by the independent cpp_bin_float backend.
/// A result that never reached the requested digits has certified == false: it still
/// carries its best value, but callers must treat it as unverified, never as a number.
struct Certified {
  bool certified = false;
  int certified_digits = 0;
  int requested_digits = 0;
  std::string decimal;     ///< highest-precision value, requested_digits significant digits
  double value = 0.0;      ///< the same value rounded to nearest double
  int precision_bits = 0;  ///< precision of the highest evaluation used
  std::string note;        ///< why certification failed, empty when certified
};

}  // namespace dpcheck::oracle
