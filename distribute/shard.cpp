#include "distribute/shard.hpp"

#include <stdexcept>

namespace dpcheck::distribute {

namespace {

bool parse_int(std::string_view s, int& v) {
  if (s.empty() || s.size() > 5) return false;
  v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  return true;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("--shard: '" + std::string(text) + "' " + why +
                                 "; accepted: I/N with 0 <= I < N and 1 <= N <= 10000");
  };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw fail("has no '/'");
  Shard s;
  if (!parse_int(text.substr(0, slash), s.index) || !parse_int(text.substr(slash + 1), s.count))
    throw fail("is not two unsigned integers");
  if (s.count < 1 || s.count > 10000) throw fail("has N out of range");
  if (s.index >= s.count) throw fail("has I >= N");
  return s;
}

}  // namespace dpcheck::distribute
