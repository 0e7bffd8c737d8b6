#pragma once
// Drives run_cli in-process with string streams, as the real binary would be driven.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_cli.hpp"

namespace dpcheck::cli::testing {

struct Run {
  int status;
  std::string out;
  std::string err;
};

inline Run run(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  const int status = run_cli(args, in, out, err);
  return Run{status, out.str(), err.str()};
}

/// The contract for bad input: status 2, nothing on stdout, exactly one stderr line,
/// and that line mentions what it is about.
inline ::testing::AssertionResult usage_error(const Run& r, const std::string& mentions) {
  if (r.status != 2)
    return ::testing::AssertionFailure() << "status " << r.status << ", err: " << r.err;
  if (!r.out.empty()) return ::testing::AssertionFailure() << "stdout not empty: " << r.out;
  if (r.err.empty() || r.err.back() != '\n' || r.err.find('\n') != r.err.size() - 1)
    return ::testing::AssertionFailure() << "stderr is not exactly one line: [" << r.err << "]";
  if (r.err.find(mentions) == std::string::npos)
    return ::testing::AssertionFailure()
           << "stderr does not mention '" << mentions << "': " << r.err;
  return ::testing::AssertionSuccess();
}

/// One JSON document per output line.
inline std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> docs;
  std::istringstream s(out);
  for (std::string line; std::getline(s, line);) docs.push_back(nlohmann::json::parse(line));
  return docs;
}

/// Significant digits of a decimal in the oracle's d.ddd...e±XX form (or plain text).
inline int significant_digits(const std::string& decimal) {
  std::string mantissa = decimal.substr(0, decimal.find_first_of("eE"));
  std::string digits;
  for (char c : mantissa)
    if (c >= '0' && c <= '9') digits += c;
  const auto first = digits.find_first_not_of('0');
  return first == std::string::npos ? static_cast<int>(digits.size())
                                    : static_cast<int>(digits.size() - first);
}

/// The {value, decimal, certified_digits} shape every reported number has.
inline ::testing::AssertionResult certified_shape(const nlohmann::json& j) {
  if (!j.is_object()) return ::testing::AssertionFailure() << "not an object: " << j;
  if (!j.contains("value") || !j["value"].is_number_float())
    return ::testing::AssertionFailure() << "value is not a JSON number: " << j;
  if (!j.contains("decimal") || !j["decimal"].is_string())
    return ::testing::AssertionFailure() << "decimal is not a string: " << j;
  if (!j.contains("certified_digits") || !j["certified_digits"].is_number_integer())
    return ::testing::AssertionFailure() << "certified_digits is not an integer: " << j;
  return ::testing::AssertionSuccess();
}

}  // namespace dpcheck::cli::testing
