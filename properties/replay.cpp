#include "properties/replay.hpp"

#include <algorithm>

#include "properties/driver.hpp"

namespace dpcheck::properties {

std::optional<Verdict> replay(const CorpusLine& c, const variants::Registry& reg,
                              std::string* error) {
  auto fail = [&](std::string m) -> std::optional<Verdict> {
    if (error) *error = std::move(m);
    return std::nullopt;
  };
  const PropertyDef* def = find_property(c.property_id);
  if (!def) return fail("unknown property '" + excerpt(c.property_id) + "'");
  const variants::Entry* e = reg.find(c.variant);
  if (!e) return fail("unknown variant '" + excerpt(c.variant) + "'; accepted: " + reg.names());
  if (std::find(def->scalars.begin(), def->scalars.end(), c.scalar) == def->scalars.end())
    return fail(c.property_id + " does not run in " + std::string(name(c.scalar)));
  if (def->applies && !def->applies(*e))
    return fail(c.property_id + " does not apply to " + c.variant);
  return check_case(*def, *e, c.scalar, c.input);
}

std::optional<Verdict> replay_line(std::string_view line, const variants::Registry& reg,
                                   std::string* error) {
  std::string parse_error;
  const auto c = parse_corpus_line(line, &parse_error);
  if (!c) {
    if (error) *error = parse_error.empty() ? "empty corpus line" : parse_error;
    return std::nullopt;
  }
  return replay(*c, reg, error);
}

}  // namespace dpcheck::properties
