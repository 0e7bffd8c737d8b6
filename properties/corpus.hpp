#pragma once
// The regression corpus: shrunk counterexamples kept as text and replayed as ordinary
// tests. One case a line:
//   <property-id> <variant> <scalar> delta=<hex> tol12=<hex> u=<hex>,<hex>,<hex> v=...;  # comment
// which is Counterexample::corpus_line (corpus_record) plus an optional comment. The record
// ends in ';', its only one, so a line cut short is refused rather than replayed as another
// case. Blank lines and lines starting with # are ignored.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "properties/property.hpp"
#include "variants/registry.hpp"

namespace dpcheck::properties {

struct CorpusLine {
  std::string property_id;
  std::string variant;
  Scalar scalar = Scalar::f64;
  PassCase input;
  std::string comment;  ///< text after '#', trimmed
  int line_number = 0;  ///< 1-based, when read from a file
};

/// The record's end marker, and the longest line parse_corpus_line reads.
inline constexpr char kRecordEnd = ';';
inline constexpr std::size_t kMaxCorpusLineBytes = 4096;

/// The record for one case: "<property-id> <variant> <scalar> <fields>;".
std::string corpus_record(std::string_view property_id, std::string_view variant, Scalar scalar,
                          std::string_view fields);

/// s cut to 80 bytes (then "...") with control characters as '?', for quoting in a message.
std::string excerpt(std::string_view s);

/// Parses one record. nullopt with *error set when malformed; nullopt with *error empty for
/// a blank or comment-only line.
std::optional<CorpusLine> parse_corpus_line(std::string_view line, std::string* error);

/// Every record of a corpus text; malformed lines are reported in *errors (one per line,
/// "line N: ...").
std::vector<CorpusLine> parse_corpus(std::string_view text, std::vector<std::string>* errors);

}  // namespace dpcheck::properties
