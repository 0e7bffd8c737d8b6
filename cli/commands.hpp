#pragma once
// The subcommand list. Adding a subcommand is one file, cli/cmd_<name>.cpp defining
// `Command make_<name>_command()`, plus one X(<name>) line here (and the file in
// cli/CMakeLists.txt). The order here is the order in --help.
#include "cli/command.hpp"

#define DPCHECK_CLI_COMMANDS(X) \
  X(variants)                   \
  X(oracle)                     \
  X(eval)                       \
  X(verify)                     \
  X(merge)                      \
  X(replay)

namespace dpcheck::cli {

#define DPCHECK_CLI_DECLARE_COMMAND(name) Command make_##name##_command();
DPCHECK_CLI_COMMANDS(DPCHECK_CLI_DECLARE_COMMAND)
#undef DPCHECK_CLI_DECLARE_COMMAND

}  // namespace dpcheck::cli
