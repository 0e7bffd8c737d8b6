#include "verify/config_diff.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "text/utf8.hpp"
#include "verify/input_limits.hpp"

namespace dpcheck::verify {

namespace {

using Json = nlohmann::ordered_json;

// A value in a one-line message: printable, at most 60 bytes of it.
std::string cut(std::string_view s) {
  return text::printable_text(s.size() > 60 ? std::string(s.substr(0, 57)) + "..."
                                            : std::string(s));
}
std::string excerpt(const Json& v) {
  return cut(v.dump(-1, ' ', false, Json::error_handler_t::replace));
}

// A canonical configuration nests three deep; text nested deeper than this is not one, and
// is not parsed (nlohmann's values recurse on destruction).
constexpr int kMaxDepth = 8;

Json parsed(std::string_view s) {
  return json_too_deep_line(s, kMaxDepth) == 0 ? Json::parse(s, nullptr, false)
                                               : Json(Json::value_t::discarded);
}

std::optional<ConfigDifference> walk(const std::string& at, const Json& a, const Json& b,
                                     const std::vector<std::string>& ignore) {
  const auto member = [&](const std::string& key) { return at.empty() ? key : at + "." + key; };
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, va] : a.items()) {
      if (at.empty() && std::find(ignore.begin(), ignore.end(), key) != ignore.end()) continue;
      if (!b.contains(key)) return ConfigDifference{member(key), excerpt(va), "(absent)"};
      if (auto d = walk(member(key), va, b.at(key), ignore)) return d;
    }
    for (const auto& [key, vb] : b.items())
      if (!a.contains(key) &&
          !(at.empty() && std::find(ignore.begin(), ignore.end(), key) != ignore.end()))
        return ConfigDifference{member(key), "(absent)", excerpt(vb)};
    return std::nullopt;
  }
  if (a.is_array() && b.is_array()) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      if (auto d = walk(at + "[" + std::to_string(i) + "]", a[i], b[i], ignore)) return d;
    if (a.size() != b.size())
      return ConfigDifference{at, std::to_string(a.size()) + " entries",
                              std::to_string(b.size()) + " entries"};
    return std::nullopt;
  }
  if (a != b) return ConfigDifference{at, excerpt(a), excerpt(b)};
  return std::nullopt;
}

}  // namespace

std::optional<ConfigDifference> first_config_difference(std::string_view a, std::string_view b,
                                                        const std::vector<std::string>& ignore) {
  const Json ja = parsed(a);
  const Json jb = parsed(b);
  if (ja.is_discarded() || jb.is_discarded()) {
    if (a == b) return std::nullopt;
    return ConfigDifference{"configuration", cut(a), cut(b)};
  }
  return walk("", ja, jb, ignore);
}

}  // namespace dpcheck::verify
