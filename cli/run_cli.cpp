#include "cli/run_cli.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>
#include <utility>

#include "cli/commands.hpp"
#include "cli/version.hpp"

namespace dpcheck::cli {
namespace {

std::vector<Command> all_commands() {
#define DPCHECK_CLI_MAKE_COMMAND(name) make_##name##_command(),
  return {DPCHECK_CLI_COMMANDS(DPCHECK_CLI_MAKE_COMMAND)};
#undef DPCHECK_CLI_MAKE_COMMAND
}

/// Messages may quote what the user typed or a file held; keep the report on one line, and
/// show a control character (a NUL, a newline, an escape sequence) as \xNN rather than
/// sending it to the terminal. Each quote is cut short where it is made; as a backstop, a
/// message over kMaxMessage bytes is cut too, saying how much was left out.
std::string one_line(std::string_view s) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  constexpr std::size_t kMaxMessage = 2000;
  std::string out;
  if (s.size() > kMaxMessage)
    return one_line(s.substr(0, kMaxMessage)) + "... (" + std::to_string(s.size() - kMaxMessage) +
           " more bytes)";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xF];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return run_cli(args, std::cin, out, err);
}

int run_cli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
            std::ostream& err) {
  CLI::App app{
      "dpcheck: verification harness for the Shuttle star-tracker DP-matrix memo "
      "(JSC-16238). Exit status: 0 success; 1 what each command's --help says (verify, "
      "merge: a gate failed; oracle, eval: the oracle could not prove a value; replay: the "
      "property still fails); 2 bad usage, bad input or an internal error.",
      "dpcheck"};
  app.set_version_flag("--version", std::string("dpcheck ") + DPCHECK_VERSION);
  // At most one subcommand; "none" is reported after parsing so that an unknown flag is
  // named rather than hidden behind CLI11's "A subcommand is required".
  app.require_subcommand(0, 1);

  std::vector<std::pair<CLI::App*, Action>> actions;
  for (const Command& c : all_commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.attach(*sub));
  }

  // CLI11 consumes arguments from the back. "--flag=" is "--flag ''": CLI11 would take it
  // for a flag given without its value (or take the next argument as the value); split, the
  // option's own check refuses the empty value and says what is accepted.
  std::vector<std::string> reversed;
  for (auto a = args.rbegin(); a != args.rend(); ++a) {
    if (a->size() > 3 && a->rfind("--", 0) == 0 && a->find('=') == a->size() - 1) {
      reversed.emplace_back();
      reversed.push_back(a->substr(0, a->size() - 1));
    } else {
      reversed.push_back(*a);
    }
  }
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
      return app.exit(e, out, err);  // --help, --version: to stdout, status 0
    err << "dpcheck: " << one_line(e.what()) << "; see dpcheck --help\n";
    return 2;
  }

  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    const std::string prefix = "dpcheck " + sub->get_name() + ": ";
    std::ostringstream buffer;
    Io io{in, buffer, err, &out};
    try {
      const int status = action(io);
      out << buffer.str() << std::flush;
      return status;
    } catch (const UsageError& e) {
      err << prefix << one_line(e.what()) << '\n';
      return 2;
    } catch (const OracleFailure& e) {
      err << prefix << one_line(e.what()) << '\n';
      return 1;
    } catch (const std::exception& e) {
      // 2, not 1: to a CI system 1 means "the gate failed" (verify, merge).
      err << prefix << "internal error: " << one_line(e.what()) << '\n';
      return 2;
    }
  }
  std::string names;
  for (const auto& [sub, action] : actions) names += (names.empty() ? "" : ", ") + sub->get_name();
  err << "dpcheck: no subcommand given; accepted: one of " << names << "; see dpcheck --help\n";
  return 2;
}

}  // namespace dpcheck::cli
