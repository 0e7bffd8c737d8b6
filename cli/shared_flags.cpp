#include "cli/shared_flags.hpp"

#include <CLI/CLI.hpp>

#include "cli/command.hpp"

namespace dpcheck::cli {

const std::string& required_flag(const CLI::Option* opt, const std::string& value,
                                 std::string_view accepted) {
  if (opt->count() == 0)
    throw UsageError(opt->get_name() + ": not given; accepted: " + std::string(accepted));
  return value;
}

std::optional<std::string> optional_flag(const CLI::Option* opt, const std::string& value) {
  if (opt->count() == 0) return std::nullopt;
  return value;
}

CLI::Option* non_empty(CLI::Option* opt, std::string accepted) {
  // No description: the help keeps the option's own type name.
  return opt->check(CLI::Validator(
      [accepted = std::move(accepted)](std::string& value) {
        return value.empty() ? "empty value; accepted: " + accepted : std::string();
      },
      "", "non-empty"));
}

void ToleranceFlags::add_to(CLI::App& sub) {
  tol12_opt = non_empty(sub.add_option("--tol12", tol12,
                                       "LOS rate test tolerance TOL12, -1 < T < 1 (give this or "
                                       "--lambda-ideal)")
                            ->type_name("T"),
                        std::string(kTol12Accepted));
  lambda_opt =
      non_empty(sub.add_option("--lambda-ideal", lambda_ideal,
                               "ideal LOS rate sensitivity in deg/s, eq. (4): TOL12 = "
                               "cos(lambda-ideal * interval); > 0, lambda-ideal * interval < 180")
                    ->type_name("DEG_PER_S"),
                std::string(kLambdaAccepted));
  non_empty(sub.add_option("--interval", interval,
                           "seconds between the first and last samples, > 0 (default 3.2, the "
                           "memo's)")
                ->type_name("S"),
            std::string(kIntervalAccepted));
  non_empty(sub.add_option("--digits", digits,
                           "significant digits requested from the oracle, 10..200 (default 30)")
                ->type_name("N"),
            std::string(kDigitsAccepted));
}

ToleranceFlags::Parsed ToleranceFlags::parse() const {
  Number iv = parse_interval("--interval", interval);
  const int d = parse_digits("--digits", digits);
  ToleranceInput t =
      parse_tolerance(optional_flag(tol12_opt, tol12), optional_flag(lambda_opt, lambda_ideal), iv);
  return Parsed{std::move(iv), d, std::move(t)};
}

}  // namespace dpcheck::cli
