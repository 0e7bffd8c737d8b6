#pragma once
// A small JSON reader for configuration files. nlohmann::json would turn 0.002 into a
// double before we saw it; a configuration's numbers must reach the oracle as the exact
// decimals the user wrote, and every error must name the file's line. So numbers are
// kept as their source text and every value remembers the line it starts on.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dpcheck::text {

struct JsonValue {
  enum class Type { null, boolean, number, string, array, object } type = Type::null;
  int line = 0;
  bool boolean = false;
  std::string text;              ///< number: its source text; string: its decoded value
  std::vector<JsonValue> items;  ///< array elements
  std::vector<std::pair<std::string, JsonValue>> members;  ///< object members, in file order
  std::vector<int> member_lines;                           ///< line of each member's key

  const char* type_name() const;
};

/// A parse error at a line of the text.
struct JsonSyntaxError : std::runtime_error {
  JsonSyntaxError(int line, const std::string& what) : std::runtime_error(what), line(line) {}
  int line;
};

/// Parses a whole JSON document (RFC 8259; duplicate keys are an error). Strings are kept
/// as their bytes; check them with first_invalid_utf8 (text/utf8.hpp).
JsonValue parse_json_text(std::string_view text);

}  // namespace dpcheck::text
