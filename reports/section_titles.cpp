#include "reports/section_titles.hpp"

namespace dpcheck::reports {

std::string heading_anchor(std::string_view title) {
  std::string out;
  // ASCII by hand: <cctype> follows the global locale, and the output must not.
  for (char c : title) {
    if (c >= 'A' && c <= 'Z') {
      out += static_cast<char>(c - 'A' + 'a');
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
               static_cast<unsigned char>(c) >= 0x80) {
      out += c;
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

const std::vector<std::string>& report_section_titles() {
  static const std::vector<std::string> titles = {
      "Summary",          "Memo reproduction",  "Traceability matrix",
      "Figures",          "Variant comparison", "Flight arithmetic (AP-101)",
      "Property results", "Mutant self-check",  "Baseline comparison",
      "Provenance",       "Assumptions",        kAppendixTitle};
  return titles;
}

}  // namespace dpcheck::reports
