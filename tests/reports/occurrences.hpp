#pragma once
// How often a report's text contains a fragment: what the writer tests count.
#include <cstddef>
#include <string>

inline std::size_t count_occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
