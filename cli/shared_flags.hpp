#pragma once
// Flags that several subcommands take, declared once so they are spelt, documented and
// validated the same way everywhere.
#include <optional>
#include <string>
#include <string_view>

#include "cli/input_validation.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace dpcheck::cli {

/// The value of a flag that must be given, or a UsageError naming it.
const std::string& required_flag(const CLI::Option* opt, const std::string& value,
                                 std::string_view accepted);

/// The flag's value if it was given.
std::optional<std::string> optional_flag(const CLI::Option* opt, const std::string& value);

/// Refuses an empty value (`--shard ''`, `--seed=`) while the command line is parsed, before
/// any work: "<flag>: empty value; accepted: <accepted>", exit 2. A flag whose empty value
/// would otherwise mean "not given" must carry it.
CLI::Option* non_empty(CLI::Option* opt, std::string accepted);

/// The LOS-rate test tolerance and the precision: --tol12 | --lambda-ideal, --interval, --digits.
struct ToleranceFlags {
  std::string tol12;
  std::string lambda_ideal;
  std::string interval = "3.2";
  std::string digits = "30";
  CLI::Option* tol12_opt = nullptr;
  CLI::Option* lambda_opt = nullptr;

  void add_to(CLI::App& sub);

  struct Parsed {
    Number interval;
    int digits;
    ToleranceInput tolerance;
  };
  Parsed parse() const;
};

}  // namespace dpcheck::cli
