#include "verify/baseline.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "oracle/backends.hpp"
#include "reports/json_writer.hpp"
#include "reports/metric_keys.hpp"
#include "verify/config_diff.hpp"
#include "verify/input_limits.hpp"

namespace dpcheck::verify {

double relative_tolerance_for(const std::string& metric, double configured) {
  namespace mk = reports::metric_key;
  if (mk::has_head(metric, mk::kProperty) || mk::has_head(metric, mk::kMutants) ||
      mk::has_head(metric, mk::kOracle))
    return 0.0;
  if (mk::has_head(metric, mk::kMemo)) return 1e-12;
  return configured;
}

std::vector<reports::BaselineComparison> compare_with_baseline(const reports::RunRecord& baseline,
                                                               const reports::RunRecord& current,
                                                               double configured_rel_tolerance) {
  std::vector<reports::BaselineComparison> out;
  for (const auto& [name, base] : baseline.metrics) {
    reports::BaselineComparison c;
    c.metric = name;
    c.baseline = base;
    c.tolerance =
        relative_tolerance_for(name, configured_rel_tolerance) * std::max(std::abs(base), 1e-300);
    const auto it = current.metrics.find(name);
    if (it == current.metrics.end()) {
      c.current = std::numeric_limits<double>::quiet_NaN();
      c.regressed = true;
    } else {
      c.current = it->second;
      // NaN on either side never compares within tolerance: a metric that became NaN regressed.
      c.regressed = !(std::abs(c.current - c.baseline) <= c.tolerance);
    }
    out.push_back(c);
  }
  return out;
}

reports::RunRecord read_baseline(const std::filesystem::path& path) {
  const std::string text = [&] {
    try {
      return read_bounded_file(path, kMaxBaselineBytes,
                               "a results.json from a previous run, at most 64 MiB");
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }();
  const auto refuse = [&](const std::string& what) {
    return std::runtime_error(excerpt(path.string()) +
                              ": not a dpcheck results.json: " + clip_message(what));
  };
  // nlohmann's serializer recurses through a value as deep as it is nested (the messages
  // below may dump one): refuse a deep text before it is parsed.
  if (const int line = json_too_deep_line(text))
    throw refuse("line " + std::to_string(line) + ": arrays and objects nested deeper than " +
                 std::to_string(kMaxJsonDepth) + " levels; accepted: at most " +
                 std::to_string(kMaxJsonDepth));
  reports::RunRecord r;
  try {
    r = reports::from_results_json(text);
  } catch (const std::exception& e) {
    throw refuse(e.what());
  }
  if (r.metrics.empty())
    throw std::runtime_error(path.string() +
                             ": holds no metrics, so it would pass any run; accepted: a "
                             "results.json from a previous run, with its metrics");
  return r;
}

void check_baseline_configuration(const reports::RunRecord& baseline,
                                  const std::filesystem::path& path, const Config& config) {
  const auto d = first_config_difference(baseline.provenance.config_canonical,
                                         canonical_json(config), kBaselineFreeFields);
  if (!d) return;
  throw std::runtime_error(path.string() + ": recorded with " + d->field + " " + d->a +
                           ", this run has " + d->field + " " + d->b +
                           "; accepted: a results.json of a run with the same configuration "
                           "(only case_name, change_request, change_title, change_description and "
                           "baseline_rel_tolerance may differ)");
}

BaselineGate baseline_gate(const Config& config, const reports::RunRecord& baseline,
                           const reports::RunRecord& current, const std::string& source) {
  const double rel = oracle::Exact::parse_decimal(config.baseline_rel_tolerance)
                         ->to<oracle::MpfrRung<0>>()
                         .convert_to<double>();
  BaselineGate out{compare_with_baseline(baseline, current, rel),
                   {"baseline: " + source, true, ""}};
  reports::Gate& g = out.gate;
  int regressed = 0;
  for (const auto& b : out.comparisons)
    if (b.regressed) {
      ++regressed;
      if (regressed <= 5) g.detail += (g.detail.empty() ? "regressed: " : ", ") + b.metric;
    }
  g.passed = regressed == 0;
  g.detail = g.passed
                 ? fmt::format("{} metrics within tolerance", out.comparisons.size())
                 : g.detail + (regressed > 5 ? fmt::format(" and {} more", regressed - 5) : "");
  return out;
}

}  // namespace dpcheck::verify
