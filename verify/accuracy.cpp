#include "verify/accuracy.hpp"

#include <stdexcept>

namespace dpcheck::verify {

VariantComparison compare_variants(const Config& c, const AnalysisProgress& progress,
                                   const variants::Registry& reg) {
  if (c.tol_cases.empty()) throw std::invalid_argument("configuration has no TOL12 case");
  const TolCaseConfig& ref = c.tol_cases.front();
  const analysis::ComparisonInputs in{
      c.delta_rad, c.interval_s, tol12_decimal(ref, c.interval_s), ref.name, tolerance_of(ref),
      c.seed,      c.cases};
  return analysis::compare_variants(in, reg, progress);
}

}  // namespace dpcheck::verify
