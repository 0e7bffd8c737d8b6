#pragma once
// Conclusions written from the measured values of a run, mirroring the memo's own
// conclusions (section 3.0) and adding what dpcheck found that the memo did not say.
#include <vector>

#include "reports/run_record.hpp"

namespace dpcheck::verify {

/// Findings for a record whose metrics, properties and requirements are filled. Each text
/// quotes the numbers it rests on; a finding whose evidence is missing is left out.
std::vector<reports::Finding> write_findings(const reports::RunRecord& r);

}  // namespace dpcheck::verify
