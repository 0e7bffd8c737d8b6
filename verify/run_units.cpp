#include "verify/run_units.hpp"

#include "distribute/process_pool.hpp"
#include "mutants/judge.hpp"
#include "mutants/registry.hpp"
#include "properties/driver.hpp"
#include "properties/outcome_codec.hpp"
#include "properties/property.hpp"
#include "verify/evidence.hpp"
#include "verify/sensitivity.hpp"
#include "verify/system.hpp"
#include "verify/unit_checks.hpp"

namespace dpcheck::verify {

UnitPlan plan_units(const Config& config, const std::vector<Requirement>& reqs,
                    const variants::Registry& reg) {
  // Copies of what each unit needs, so the plan outlives nothing it points into but the
  // static catalogues and registries.
  struct PropertyUnit {
    const properties::PropertyDef* def;
    variants::Entry entry;
    properties::Scalar scalar;
  };
  struct Units {
    variants::Registry reg;  // the Monte Carlo's variants point into it
    analysis::McConfig mc;
    std::vector<std::pair<std::int64_t, std::int64_t>> blocks;
    /// The sensitivity table's Monte Carlo runs and their blocks (run index, block).
    std::vector<SensitivityMonteCarlo> sens;
    std::vector<std::pair<std::size_t, std::pair<std::int64_t, std::int64_t>>> sens_blocks;
    std::vector<variants::Entry> candidates;  // mutant self-check
    std::vector<PropertyUnit> runs;
    std::vector<Requirement> reqs;
    properties::RunSettings settings;
    properties::RunSettings mutant_settings;
    Config config;
  };
  auto u = std::make_shared<Units>();
  u->reqs = reqs;
  u->settings = properties::RunSettings{config.seed, config.cases};
  // Every catch in the mutant table needs at most 8 cases (tests/mutants): 200 per
  // property finds each with a wide margin and keeps the self-check a few seconds.
  u->mutant_settings = properties::RunSettings{config.seed, std::min(config.cases, kMutantCases)};

  UnitPlan plan;
  // The analyses first: the comparison grows with --cases, and either would otherwise be
  // what the parent computes alone after the workers finish (issue 23, item 2).
  u->config = config;
  plan.keys.push_back(kFiguresUnit);
  plan.keys.push_back(kComparisonUnit);
  // The self-check's candidates next: they are the largest units, and handing them out
  // early keeps the workers evenly loaded at the end.
  for (const auto& e : mutants::registry().entries()) u->candidates.push_back(e);
  for (const auto& e : mutants::benign_registry().entries()) u->candidates.push_back(e);
  for (const auto& e : u->candidates) plan.keys.push_back(mutant_unit_key(e.name));
  u->reg = reg;
  u->mc = monte_carlo_config(config, u->reg);
  u->blocks = monte_carlo_blocks(config.system.trials);
  for (const auto& [b, e] : u->blocks) plan.keys.push_back(monte_carlo_unit_key(b, e));
  u->sens = sensitivity_monte_carlo(config, u->reg);
  for (std::size_t k = 0; k < u->sens.size(); ++k)
    for (const auto& [b, e] : monte_carlo_blocks(u->sens[k].mc.trials)) {
      u->sens_blocks.push_back({k, {b, e}});
      plan.keys.push_back(sensitivity_unit_key(u->sens[k].name, b, e));
    }
  for (const auto& def : properties::catalogue())
    for (const auto& e : reg.entries())
      if (def.applies(e))
        for (properties::Scalar s : def.scalars) {
          u->runs.push_back(PropertyUnit{&def, e, s});
          plan.keys.push_back(property_unit_key(def.id, e.name, properties::name(s)));
        }
  plan.compute = [u](std::size_t i) -> std::string {
    if (i == 0) return reports::to_part_json(figures_part(u->config));
    if (i == 1) return reports::to_part_json(comparison_part(u->config, u->reg));
    i -= 2;
    if (i < u->candidates.size()) {
      const mutants::DomainOf domain_of = [&](const std::string& id) -> const properties::Domain& {
        return domain_of_check(u->reqs, id);
      };
      return mutants::serialize(
          mutants::judge_variant(u->candidates[i], u->mutant_settings, domain_of));
    }
    i -= u->candidates.size();
    if (i < u->blocks.size())
      return encode(analysis::run_trials(u->mc, u->blocks[i].first, u->blocks[i].second));
    i -= u->blocks.size();
    if (i < u->sens_blocks.size()) {
      const auto& [k, be] = u->sens_blocks[i];
      return encode(analysis::run_trials(u->sens[k].mc, be.first, be.second));
    }
    const PropertyUnit& r = u->runs.at(i - u->sens_blocks.size());
    return properties::encode(properties::run_property(*r.def, r.entry, r.scalar, u->settings,
                                                       domain_of_check(u->reqs, r.def->id)));
  };
  plan.fault = [u](std::size_t i, const std::string& text) -> std::string {
    if (i < 2) return analysis_unit_fault(text, i == 0, u->config, u->reg);
    i -= 2;
    if (i < u->candidates.size())
      return mutant_unit_fault(text, u->candidates[i], u->mutant_settings.cases);
    i -= u->candidates.size();
    if (i < u->blocks.size())
      return monte_carlo_unit_fault(text, u->mc, u->blocks[i].first, u->blocks[i].second);
    i -= u->blocks.size();
    if (i < u->sens_blocks.size()) {
      const auto& [k, be] = u->sens_blocks[i];
      return monte_carlo_unit_fault(text, u->sens[k].mc, be.first, be.second);
    }
    const PropertyUnit& r = u->runs.at(i - u->sens_blocks.size());
    return property_unit_fault(text, *r.def, r.entry, r.scalar, u->settings,
                               domain_of_check(u->reqs, r.def->id));
  };
  return plan;
}

UnitResults compute_units(const UnitPlan& plan, int jobs, std::chrono::milliseconds stall_timeout,
                          const distribute::Shard* shard, Progress& progress) {
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < plan.keys.size(); ++i)
    if (shard == nullptr || shard->owns(i)) mine.push_back(i);
  progress.begin(jobs > 1 ? "figures, comparison, properties, self-check, Monte Carlo (" +
                                std::to_string(jobs) + " processes)"
                          : std::string("figures, comparison, properties, self-check, Monte Carlo"),
                 static_cast<int>(mine.size()));
  distribute::PoolOptions pool;
  pool.stall_timeout = stall_timeout;
  pool.name = [&](std::size_t i) { return plan.keys[i]; };
  const std::vector<std::string> results = distribute::map_in_processes(
      mine, jobs, plan.compute, [&](std::size_t i) { progress.tick(plan.keys[i]); }, pool);
  progress.end();
  UnitResults out;
  for (std::size_t k = 0; k < mine.size(); ++k) out.emplace(plan.keys[mine[k]], results[k]);
  return out;
}

}  // namespace dpcheck::verify
