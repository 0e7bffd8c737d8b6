#pragma once
// The sensitivity table's words (issue 19, item 4), shared by the report's table and the
// summary's sentence, so that the two name a changed conclusion alike.
#include <fmt/format.h>

#include <string>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// "λ/λ_ideal − 1 exact_dp hfp32", "50 % rate / ideal exact_dp SCALAR", ...
inline std::string sensitivity_number(const SensitivityRow& row) {
  const char* what = row.quantity == "lambda_excess" ? "λ/λ_ideal − 1"
                     : row.quantity == "ratio"       ? "50 % rate / ideal test's"
                                                     : "far decisions (accepted / rejected)";
  return fmt::format("{}, {}, {}", what, row.variant, row.arithmetic);
}

/// A cell's value and verdict: "+1.62 % fails", "0.8086 ± 0.0010 holds", "0 / 3 fails".
inline std::string sensitivity_value(const SensitivityRow& row, const SensitivityCell& c) {
  if (!c.applicable) return "n/a";
  const char* verdict = c.holds ? "holds" : "fails";
  if (!c.measured) return fmt::format("{}: {}", c.note.empty() ? "not measured" : c.note, verdict);
  if (row.quantity == "lambda_excess") return fmt::format("{:+#.3g} % {}", c.value * 100, verdict);
  if (row.quantity == "ratio") return fmt::format("{:.4f} ± {:.2g} {}", c.value, c.se, verdict);
  return fmt::format("{} / {} {}", c.far_accepted, c.far_rejected, verdict);
}

/// The summary's sentence: which alternatives change which conclusions; empty when none does.
inline std::string sensitivity_changes(const SensitivitySection& s) {
  std::string out;
  for (std::size_t j = 0; j < s.alternatives.size(); ++j) {
    std::string rows;
    int n = 0;
    for (const auto& row : s.rows) {
      if (j >= row.alternatives.size() || !row.alternatives[j].changes) continue;
      if (++n <= 3)
        rows += fmt::format("{}{} {} → {}", rows.empty() ? "" : "; ", sensitivity_number(row),
                            row.baseline.holds ? "holds" : "fails",
                            row.alternatives[j].holds ? "holds" : "fails");
    }
    if (n == 0) continue;
    if (n > 3) rows += fmt::format(" and {} more", n - 3);
    out += fmt::format("{}{} ({}): {}", out.empty() ? "" : "; ", s.alternatives[j].label,
                       s.alternatives[j].assumption, rows);
  }
  if (out.empty()) return out;
  return "Some conclusions change under an alternative of the assumption register: " + out +
         " (the Sensitivity table, under Assumptions).";
}

}  // namespace dpcheck::reports
