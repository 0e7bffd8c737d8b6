#pragma once
// What a subcommand is to run_cli: a name, a one-line description, and a function that
// declares its flags on a CLI11 subcommand and hands back the action to run after parsing.
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace CLI {
class App;
}

namespace dpcheck::cli {

/// Streams an action may use. out is a buffer: run_cli copies it to the real stdout only
/// when the action returns normally, so a rejected input never leaves half an answer.
struct Io {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;  ///< warnings, written as they arise (the action may still fail)
  /// stdout itself, for an action that streams its answer (eval): what is written here stays
  /// even if the action fails later. Null when the caller gives none.
  std::ostream* stream = nullptr;
};

/// Runs a parsed subcommand; returns the exit status (0 on success).
using Action = std::function<int(Io& io)>;

struct Command {
  std::string name;
  std::string description;
  /// Declares flags on sub; the returned action reads the values they were bound to.
  std::function<Action(CLI::App& sub)> attach;
};

/// Bad user input. what() is the whole message for stderr: one line naming the flag, the
/// value and what is accepted. run_cli prefixes the program and subcommand and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The oracle could not deliver a trustworthy number (exit 1): not the user's fault.
class OracleFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dpcheck::cli
