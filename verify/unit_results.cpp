#include "verify/unit_results.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "reports/counts_fields.hpp"

namespace dpcheck::verify {

std::string property_unit_key(const std::string& property_id, std::string_view variant,
                              std::string_view scalar) {
  return "property/" + property_id + "/" + std::string(variant) + "/" + std::string(scalar);
}

std::string mutant_unit_key(std::string_view candidate) {
  return "mutant/" + std::string(candidate);
}

std::vector<std::pair<std::int64_t, std::int64_t>> monte_carlo_blocks(std::int64_t trials) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (std::int64_t b = 0; b < trials; b += kMonteCarloBlock)
    out.emplace_back(b, std::min(trials, b + kMonteCarloBlock));
  return out;
}

std::string monte_carlo_unit_key(std::int64_t begin, std::int64_t end) {
  return "montecarlo/" + std::to_string(begin) + "-" + std::to_string(end);
}

std::string encode(const analysis::McCounts& c) {
  nlohmann::json j;
  reports::counts_fields(c, [&](const char* key, const auto& v) { j[key] = v; });
  return j.dump();
}

analysis::McCounts decode_counts(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    analysis::McCounts c;
    reports::counts_fields(
        c, [&](const char* key, auto& v) { v = j.at(key).get<std::decay_t<decltype(v)>>(); });
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("encoded Monte Carlo counts: ") + e.what());
  }
}

analysis::McCounts monte_carlo_counts(const Config& config, const UnitResults& units) {
  return summed_counts(config.system.trials, units, monte_carlo_unit_key);
}

analysis::McCounts summed_counts(
    std::int64_t trials, const UnitResults& units,
    const std::function<std::string(std::int64_t, std::int64_t)>& key_of) {
  analysis::McCounts sum;
  bool first = true;
  for (const auto& [b, e] : monte_carlo_blocks(trials)) {
    const analysis::McCounts c = decode_counts(unit_result(units, key_of(b, e)));
    if (first)
      sum = c;
    else
      sum += c;
    first = false;
  }
  return sum;
}

const std::string& unit_result(const UnitResults& units, const std::string& key) {
  const auto it = units.find(key);
  if (it == units.end()) throw std::runtime_error("no result for unit " + key);
  return it->second;
}

}  // namespace dpcheck::verify
