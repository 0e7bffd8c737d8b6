// dpcheck replay: re-checks one counterexample or corpus line exactly (hex floats), the
// command every failure prints. Exit 0 when the property holds on it, 1 when it still
// fails (the message says expected, measured, tolerance), 2 when the line is malformed.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "cli/command.hpp"
#include "mutants/registry.hpp"
#include "properties/corpus.hpp"
#include "properties/replay.hpp"
#include "variants/registry.hpp"

namespace dpcheck::cli {

Command make_replay_command() {
  return Command{
      "replay",
      "Re-check one printed counterexample or corpus line: '<property> <variant> <scalar> "
      "delta=... tol12=... "
      "u=x,y,z v=x,y,z' (hex floats). Exit 0 holds, 1 fails, 2 malformed",
      [](CLI::App& sub) -> Action {
        auto line = std::make_shared<std::string>();
        sub.add_option("line", *line, "the line, quoted as one argument")->required();
        return [line](Io& io) {
          std::string error;
          // A line naming a mutant or a benign candidate (from the self-check's tables or a
          // test candidate's run) replays against its list.
          const auto first_space = line->find(' ');
          const auto second =
              first_space == std::string::npos ? first_space : line->find(' ', first_space + 1);
          const std::string variant = second == std::string::npos
                                          ? ""
                                          : line->substr(first_space + 1, second - first_space - 1);
          const variants::Registry& reg =
              mutants::registry().find(variant) != nullptr          ? mutants::registry()
              : mutants::benign_registry().find(variant) != nullptr ? mutants::benign_registry()
                                                                    : variants::registry();
          const auto verdict = properties::replay_line(*line, reg, &error);
          if (!verdict) throw UsageError("line: " + error);
          switch (verdict->kind) {
            case properties::Verdict::Kind::holds:
              io.out << "holds\n";
              return 0;
            case properties::Verdict::Kind::discard:
              io.out << "not judged (inside the property's margin): " << verdict->message << '\n';
              return 0;
            case properties::Verdict::Kind::fails:
              break;
          }
          io.out << "fails: " << verdict->message << '\n';
          return 1;
        };
      }};
}

}  // namespace dpcheck::cli
