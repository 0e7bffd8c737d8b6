#include "properties/corpus.hpp"

#include <algorithm>

namespace dpcheck::properties {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// The next space-separated word of s, advancing s past it.
std::string_view word(std::string_view& s) {
  s = trim(s);
  const auto end = std::min(s.find(' '), s.size());
  const std::string_view w = s.substr(0, end);
  s.remove_prefix(end);
  return w;
}

}  // namespace

std::string excerpt(std::string_view s) {
  constexpr std::size_t kMax = 80;
  std::string out;
  for (char c : s.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += u < 0x20 || u == 0x7f ? '?' : c;
  }
  if (s.size() > kMax) out += "...";
  return out;
}

std::string scalar_list() {
  std::string list;
  for (Scalar s : kAllScalars) list += (list.empty() ? "" : ", ") + std::string(name(s));
  return list;
}

std::string corpus_record(std::string_view property_id, std::string_view variant, Scalar scalar,
                          std::string_view fields) {
  return std::string(property_id) + " " + std::string(variant) + " " + std::string(name(scalar)) +
         " " + std::string(fields) + kRecordEnd;
}

std::optional<CorpusLine> parse_corpus_line(std::string_view line, std::string* error) {
  if (error) error->clear();
  auto fail = [&](std::string m) -> std::optional<CorpusLine> {
    if (error) *error = std::move(m);
    return std::nullopt;
  };
  if (line.size() > kMaxCorpusLineBytes)
    return fail("a line of " + std::to_string(line.size()) + " bytes ('" + excerpt(line) +
                "'); accepted: at most " + std::to_string(kMaxCorpusLineBytes) + " bytes");
  CorpusLine c;
  const auto hash = line.find('#');
  if (hash != std::string_view::npos) {
    c.comment = std::string(trim(line.substr(hash + 1)));
    line = line.substr(0, hash);
  }
  line = trim(line);
  if (line.empty()) return std::nullopt;
  // The record ends in kRecordEnd and holds it nowhere else, so no proper prefix of a record
  // is one: a line cut anywhere (inside its last number too) is refused, never replayed.
  if (line.back() != kRecordEnd || line.find(kRecordEnd) != line.size() - 1)
    return fail("'" + excerpt(line) + "' does not end in '" + std::string(1, kRecordEnd) +
                "' (cut short?); expected exactly one '" + std::string(1, kRecordEnd) +
                "', at the end: '<property-id> <variant> <scalar> delta=... tol12=... u=... "
                "v=...;'");
  line = trim(line.substr(0, line.size() - 1));
  c.property_id = std::string(word(line));
  c.variant = std::string(word(line));
  const std::string_view scalar = word(line);
  if (c.variant.empty() || scalar.empty())
    return fail("expected '<property-id> <variant> <scalar> delta=... tol12=... u=... v=...;'");
  const auto s = parse_scalar(scalar);
  if (!s) return fail("unknown scalar '" + excerpt(scalar) + "'; accepted: " + scalar_list());
  c.scalar = *s;
  const auto input = parse_fields(trim(line));
  if (!input)
    return fail("malformed fields '" + excerpt(trim(line)) +
                "'; expected delta=<x> tol12=<x> u=<x>,<x>,<x> v=<x>,<x>,<x> "
                "[gimbals=<x>,<x>,<x>,<x>], each <x> a finite hex float [-]0x<h>[.<h>]p<+|-><d>, "
                "decimal or AP-101 hex word X'...'");
  c.input = *input;
  return c;
}

std::vector<CorpusLine> parse_corpus(std::string_view text, std::vector<std::string>* errors) {
  std::vector<CorpusLine> out;
  int n = 0;
  while (!text.empty()) {
    const auto end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    ++n;
    std::string error;
    auto c = parse_corpus_line(line, &error);
    if (c) {
      c->line_number = n;
      out.push_back(std::move(*c));
    } else if (!error.empty() && errors) {
      errors->push_back("line " + std::to_string(n) + ": " + error);
    }
  }
  return out;
}

}  // namespace dpcheck::properties
