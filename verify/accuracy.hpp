#pragma once
// The variant comparison (analysis/comparison.hpp measures it) fed from the configuration:
// δ, the interval, the seed and the case count from it, the reference TOL12 from the oracle.
#include <string>
#include <vector>

#include "analysis/comparison.hpp"
#include "reports/run_record.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/memo_inputs.hpp"
#include "verify/progress.hpp"

namespace dpcheck::verify {

using analysis::AccuracyDetail;
using analysis::kComparisonDecades;
using analysis::kComparisonLowDecade;
using analysis::VariantComparison;

/// analysis::compare_variants on the configuration's δ, interval, seed and cases and its
/// reference TOL12 case (the first).
VariantComparison compare_variants(const Config& c, const AnalysisProgress& progress = {},
                                   const variants::Registry& reg = variants::registry());

}  // namespace dpcheck::verify
