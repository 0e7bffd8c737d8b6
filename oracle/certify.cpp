#include "oracle/certify.hpp"

#include <algorithm>

namespace dpcheck::oracle::detail {

int agreeing_digits(const CompareReal& a, const CompareReal& b, int cap) {
  if (a == b) return cap;
  if (b == 0) return 0;
  const CompareReal rel = abs(a - b) / abs(b);
  const CompareReal d = -log10(rel);
  if (d <= 0) return 0;
  return std::min(cap, static_cast<int>(floor(d).convert_to<long>()));
}

void describe(Certified& c, const CompareReal& best, int digits, int bits) {
  // In scientific notation str() counts digits after the point, one stands before it.
  c.decimal = best.str(digits - 1, std::ios_base::scientific);
  c.value = best.convert_to<double>();
  c.precision_bits = bits;
}

}  // namespace dpcheck::oracle::detail
