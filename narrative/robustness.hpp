#pragma once
// What a finding's claim survives, read from the Sensitivity table (issue 19, item 4): the
// sentence a finding carries about the assumptions its numbers rest on. Prose from the
// record's data, so it lives with the findings, not with the run step that fills the table
// (verify/sensitivity.hpp).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "reports/run_record.hpp"

namespace dpcheck::narrative {

/// What a finding's claim about some of the table's numbers survives: only_if, "Holds only if
/// <baseline condition> and ... (computed in the Sensitivity table: with <alternative>: ...).",
/// when some alternative makes the claim false of a number it is true of at the baseline;
/// else every, "It holds under every alternative ... (<alternatives>).", when alternatives
/// apply; both empty when the table has none of the numbers. The numbers: the rows of
/// quantity in arithmetic for the variants named; claim: the finding's own criterion on a cell.
struct Robustness {
  std::string only_if, every;
};
Robustness robustness(const reports::SensitivitySection& s, std::string_view quantity,
                      std::string_view arithmetic, const std::vector<std::string>& variants,
                      const std::function<bool(const reports::SensitivityCell&)>& claim);

}  // namespace dpcheck::narrative
