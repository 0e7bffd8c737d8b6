#pragma once
// A property case as a person reads it: the case text the properties print and replay reads
// ("delta=<hex> tol12=<hex> u=<hex>,<hex>,<hex> v=<hex>,<hex>,<hex>", hex floats or the
// hexadecimal formats' X'...' words) beside its values in decimal.
#include <string>

#include "reports/document.hpp"

namespace dpcheck::reports {

/// The case with every value in decimal: 17 significant digits for a hex float (a double;
/// 17 digits round-trip it), the exact value for an hfp32 or hfp64 word. A field that is not
/// one of these is kept as written.
std::string case_decimal(const std::string& case_text);

/// text as spans, each case in it ("delta=... tol12=... u=... v=...") a code span followed by
/// its decimal form.
doc::Rich with_case_decimals(const std::string& text);

}  // namespace dpcheck::reports
