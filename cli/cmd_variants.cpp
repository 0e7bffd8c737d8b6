// dpcheck variants: what the registry holds, one line each.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "cli/command.hpp"
#include "cli/json_certified.hpp"
#include "cli/text_table.hpp"
#include "variants/registry.hpp"

namespace dpcheck::cli {

Command make_variants_command() {
  return Command{
      "variants",
      "List the registered variants: name, LOS quantity (cos/sin), summary. Exit 0; 2: bad "
      "usage",
      [](CLI::App& sub) -> Action {
        auto json = std::make_shared<bool>(false);
        sub.add_flag("--json", *json, "one JSON array of {name, los_quantity, summary}");
        return [json](Io& io) {
          const auto entries = variants::registry().entries();
          if (*json) {
            Json list = Json::array();
            for (const variants::Entry& e : entries)
              list.push_back(Json{{"name", e.name},
                                  {"los_quantity", variants::to_string(e.kind())},
                                  {"summary", e.summary},
                                  {"first_sample", e.first_sample},
                                  {"last_sample", e.last_sample}});
            io.out << list.dump() << '\n';
            return 0;
          }
          std::vector<std::vector<std::string>> rows{{"name", "los", "summary"}};
          for (const variants::Entry& e : entries)
            rows.push_back({std::string(e.name), std::string(variants::to_string(e.kind())),
                            std::string(e.summary)});
          io.out << format_table(rows);
          return 0;
        };
      }};
}

}  // namespace dpcheck::cli
