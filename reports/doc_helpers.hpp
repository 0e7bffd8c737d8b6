#pragma once
// Small constructors shared by the builders of the report and of the summary, so that both
// say PASS, FAIL and FINDING the same way.
#include <algorithm>
#include <string>
#include <vector>

#include "reports/document.hpp"
#include "reports/number_format.hpp"
#include "reports/run_record.hpp"

namespace dpcheck::reports::doc {

inline Span text(std::string s) { return {Span::Kind::text, std::move(s), Tone::none}; }
inline Span strong(std::string s, Tone t = Tone::none) {
  return {Span::Kind::strong, std::move(s), t};
}
inline Span code(std::string s) { return {Span::Kind::code, std::move(s), Tone::none}; }
inline Span link(std::string s, std::string href) {
  return {Span::Kind::link, std::move(s), Tone::none, std::move(href)};
}
inline Cell cell(std::string s, Tone t = Tone::none) { return {std::move(s), t, false}; }
inline Cell code_cell(std::string s) { return {std::move(s), Tone::none, true}; }
inline Cell num_cell(double v, int sig = 6) { return cell(format_number(v, sig)); }

inline Cell verdict_cell(RequirementResult::Verdict v) {
  using V = RequirementResult::Verdict;
  switch (v) {
    case V::pass:
      return cell("PASS", Tone::pass);
    case V::fail:
      return cell("FAIL", Tone::fail);
    case V::finding:
      return cell("FINDING", Tone::finding);
    case V::not_evaluated:
      return cell("NOT EVALUATED", Tone::muted);
  }
  return cell("?");
}
/// Assumption ids as the reports list them: "A-ADD, RT-SQRT".
inline std::string join_ids(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

inline Cell pass_fail_cell(bool passed) {
  return passed ? cell("PASS", Tone::pass) : cell("FAIL", Tone::fail);
}

/// Variants in order of first appearance in the requirement rows: the order the run
/// evaluated them.
inline std::vector<std::string> variants_in(const RunRecord& r) {
  std::vector<std::string> out;
  for (const auto& q : r.requirements) {
    if (std::find(out.begin(), out.end(), q.variant) == out.end()) out.push_back(q.variant);
  }
  return out;
}

/// At most `max` bytes of s, cut at a UTF-8 character boundary, with `more` appended when
/// anything was cut.
inline std::string clip(const std::string& s, std::size_t max, const std::string& more) {
  if (s.size() <= max) return s;
  std::size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
  return s.substr(0, n) + more;
}

}  // namespace dpcheck::reports::doc
