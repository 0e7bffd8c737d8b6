#pragma once
// The debris Monte Carlo's counts, listed once: the fields of analysis::McCounts (what the
// trials count) and of SystemCounts (what the run record keeps of them) have the same names
// in the same order, and every reader and writer of either goes through this list
// (json_writer.cpp for results.json, verify/unit_results.cpp for the units and the copy into
// the record).

#include <string_view>
#include <type_traits>

namespace dpcheck::reports {

/// Calls f(name, member) for each count field of c, in the record's order.
template <class Counts, class F>
void counts_fields(Counts& c, F&& f) {
  f("bins", c.bins);
  f("variants", c.variants);
  f("arithmetics", c.arithmetics);
  f("trials", c.trials);
  f("ideal", c.ideal);
  f("accepted", c.accepted);
  f("excess", c.excess);
  f("missed", c.missed);
  f("near_limit", c.near_limit);
  f("far_excess", c.far_excess);
  f("far_missed", c.far_missed);
  f("interrupted", c.interrupted);
}

/// The counts of from in another counts struct (McCounts <-> SystemCounts), name by name
/// through the one list; the vectors' element types may differ (the counts are never
/// negative).
template <class To, class From>
To copy_counts(const From& from) {
  To out;
  counts_fields(from, [&](const char* key, const auto& value) {
    counts_fields(out, [&](const char* to_key, auto& to) {
      if (std::string_view(key) != to_key) return;
      using V = std::decay_t<decltype(value)>;
      using T = std::decay_t<decltype(to)>;
      if constexpr (std::is_same_v<V, int> && std::is_same_v<T, int>)
        to = value;
      else if constexpr (!std::is_same_v<V, int> && !std::is_same_v<T, int>)
        to.assign(value.begin(), value.end());
    });
  });
  return out;
}

}  // namespace dpcheck::reports
