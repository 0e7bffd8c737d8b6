#include "narrative/robustness.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace dpcheck::narrative {

namespace {

/// One cell in words: "lambda +0.123 %", "50 % rate ratio 0.9876 ± 0.0012", "N far accepted /
/// M far rejected", or the cell's note when it was not measured.
std::string cell_words(const reports::SensitivityRow& row, const reports::SensitivityCell& c) {
  if (!c.measured) return c.note;
  if (row.quantity == "lambda_excess") return fmt::format("lambda {:+.3g} %", c.value * 100);
  if (row.quantity == "ratio") return fmt::format("50 % rate ratio {:.4f} ± {:.2g}", c.value, c.se);
  return fmt::format("{} far accepted / {} far rejected", c.far_accepted, c.far_rejected);
}

}  // namespace

Robustness robustness(const reports::SensitivitySection& s, std::string_view quantity,
                      std::string_view arithmetic, const std::vector<std::string>& variants,
                      const std::function<bool(const reports::SensitivityCell&)>& claim) {
  Robustness out;
  std::vector<std::string> conditions, details, kept;
  for (std::size_t j = 0; j < s.alternatives.size(); ++j) {
    std::string what;
    bool applies = false;
    for (const auto& row : s.rows) {
      if (row.quantity != quantity || row.arithmetic != arithmetic ||
          j >= row.alternatives.size() ||
          std::find(variants.begin(), variants.end(), row.variant) == variants.end())
        continue;
      const auto& c = row.alternatives[j];
      if (!c.applicable) continue;
      applies = true;
      // The claim made of the baseline number, no longer true of the alternative's.
      if (!claim(row.baseline) || claim(c)) continue;
      what += fmt::format("{}{} {}", what.empty() ? "" : ", ", row.variant, cell_words(row, c));
    }
    const auto& a = s.alternatives[j];
    if (!applies) continue;
    if (what.empty()) {
      std::string values;
      for (const auto& row : s.rows)
        if (row.quantity == quantity && row.arithmetic == arithmetic &&
            j < row.alternatives.size() && row.alternatives[j].applicable &&
            std::find(variants.begin(), variants.end(), row.variant) != variants.end())
          values += fmt::format("{}{} {}", values.empty() ? "" : ", ", row.variant,
                                cell_words(row, row.alternatives[j]));
      kept.push_back(a.assumption + " " + a.label + ": " + values);
      continue;
    }
    if (std::find(conditions.begin(), conditions.end(), a.baseline) == conditions.end())
      conditions.push_back(a.baseline);
    details.push_back("with " + a.label + ": " + what);
  }
  if (!conditions.empty()) {
    out.only_if = "Holds only if ";
    for (std::size_t i = 0; i < conditions.size(); ++i)
      out.only_if += (i == 0 ? "" : i + 1 == conditions.size() ? " and " : ", ") + conditions[i];
    out.only_if += " (computed in the Sensitivity table: ";
    for (std::size_t i = 0; i < details.size(); ++i)
      out.only_if += (i == 0 ? "" : "; ") + details[i];
    out.only_if += ").";
  } else if (!kept.empty()) {
    out.every =
        "It holds under every alternative the Sensitivity table computes for these numbers (";
    for (std::size_t i = 0; i < kept.size(); ++i) out.every += (i == 0 ? "" : "; ") + kept[i];
    out.every += ").";
  }
  return out;
}

}  // namespace dpcheck::narrative
