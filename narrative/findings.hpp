#pragma once
// Conclusions written from the measured values of a run, mirroring the memo's own
// conclusions (section 3.0) and adding what dpcheck found that the memo did not say. The memo
// speaks of its four designs; the findings name the variant of each design (MemoVariants,
// narrative/memo_variants.hpp), never a spelled name.
#include <string>
#include <vector>

#include "narrative/memo_variants.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::narrative {

/// Findings for a record whose metrics, properties and requirements are filled. Each text
/// quotes the numbers it rests on; a finding whose evidence is missing is left out. Without
/// names, those of the production registry.
std::vector<reports::Finding> write_findings(const reports::RunRecord& r, const MemoVariants& n);
std::vector<reports::Finding> write_findings(const reports::RunRecord& r);

}  // namespace dpcheck::narrative
