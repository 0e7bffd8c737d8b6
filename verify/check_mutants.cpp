// Step 4: the mutant catalogue and the benign candidates. A harness that cannot tell a
// broken variant from a good one proves nothing about the good one, so every mutant must
// be caught; one that flags a correct rewrite would block a correct change request, so no
// benign candidate may be. Both are judged on the requirements' operating domains, in each
// arithmetic the entry is meant for (mutants/registry.hpp, JudgedIn), the flight ones
// (hfp32, hfp64) included; the rates are counted per arithmetic.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "mutants/judge.hpp"
#include "mutants/registry.hpp"
#include "reports/metric_keys.hpp"
#include "verify/evidence.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

namespace {

std::string percent(int k, int n) {
  return n == 0 ? "n/a" : fmt::format("{:.1f} %", 100.0 * k / n);
}

}  // namespace

Step<MutantSection> check_mutants(const properties::RunSettings& settings,
                                  const std::vector<Requirement>& reqs, Progress& progress,
                                  const UnitResults* units) {
  Step<MutantSection> step;
  const auto harmful = mutants::registry().entries();
  const auto benign = mutants::benign_registry().entries();
  const mutants::DomainOf domain_of = [&reqs](const std::string& id) -> const properties::Domain& {
    return domain_of_check(reqs, id);
  };
  progress.begin(
      units != nullptr ? "mutant self-check: judging the computed runs" : "mutant self-check",
      static_cast<int>(harmful.size() + benign.size()));
  // Per arithmetic, over the entries judged in it: a mutant must be caught in every
  // arithmetic it is meant to be harmful in, a benign candidate in none it is meant to be
  // correct in.
  std::vector<reports::MutantRate> rates;
  for (properties::Scalar s : properties::kAllScalars)
    rates.push_back({std::string(properties::name(s))});
  std::vector<std::string> missed(rates.size()), flagged(rates.size());
  int not_caught = 0, false_positives = 0;
  auto run = [&](const variants::Entry& e, bool is_benign) {
    const mutants::Row row =
        units != nullptr ? mutants::deserialize(unit_result(*units, mutant_unit_key(e.name))).at(0)
                         : mutants::judge_variant(e, settings, domain_of);
    progress.tick(std::string(e.name));
    reports::MutantRun m{row.variant, row.role,      row.summary,        {},
                         is_benign,   row.judged_in, row.not_judged_why, {}};
    for (const auto& cell : row.cells)
      if (!cell.caught_in.empty()) m.caught_by.push_back(cell.property_id);
    bool wrong = false;
    for (std::size_t i = 0; i < rates.size(); ++i) {
      reports::MutantRate& r = rates[i];
      if (std::find(m.judged_in.begin(), m.judged_in.end(), r.arithmetic) == m.judged_in.end())
        continue;
      const bool caught = row.caught_in(r.arithmetic);
      if (caught) m.caught_in.push_back(r.arithmetic);
      ++(is_benign ? r.benign : r.mutants);
      if (caught) ++(is_benign ? r.benign_caught : r.mutants_caught);
      if (caught == is_benign) {
        std::string& list = is_benign ? flagged[i] : missed[i];
        list += (list.empty() ? "" : ", ") + m.mutant;
        wrong = true;
      }
    }
    if (wrong) ++(is_benign ? false_positives : not_caught);
    step.section.runs.push_back(std::move(m));
  };
  for (const variants::Entry& e : harmful) run(e, false);
  for (const variants::Entry& e : benign) run(e, true);
  progress.end();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string caught_text, flagged_text, missed_detail, flagged_detail;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    reports::MutantRate& r = rates[i];
    r.catch_rate = r.mutants == 0 ? nan : static_cast<double>(r.mutants_caught) / r.mutants;
    r.false_positive_rate = r.benign == 0 ? nan : static_cast<double>(r.benign_caught) / r.benign;
    const std::string sep = i == 0 ? "" : "; ";
    caught_text += sep + fmt::format("{} {}/{} ({})", r.arithmetic, r.mutants_caught, r.mutants,
                                     percent(r.mutants_caught, r.mutants));
    flagged_text += sep + fmt::format("{} {}/{} ({})", r.arithmetic, r.benign_caught, r.benign,
                                      percent(r.benign_caught, r.benign));
    if (!missed[i].empty())
      missed_detail += (missed_detail.empty() ? "" : "; ") + r.arithmetic + ": " + missed[i];
    if (!flagged[i].empty())
      flagged_detail += (flagged_detail.empty() ? "" : "; ") + r.arithmetic + ": " + flagged[i];
    namespace mk = reports::metric_key;
    step.metrics[mk::mutants("judged", r.arithmetic)] = r.mutants;
    step.metrics[mk::mutants("not_caught", r.arithmetic)] = r.mutants - r.mutants_caught;
    step.metrics[mk::benign("judged", r.arithmetic)] = r.benign;
    step.metrics[mk::benign("caught", r.arithmetic)] = r.benign_caught;
  }
  step.section.rates = rates;
  const int n = static_cast<int>(harmful.size()), b = static_cast<int>(benign.size());
  step.metrics[reports::metric_key::mutants("total")] = n;
  step.metrics[reports::metric_key::mutants("not_caught")] = not_caught;
  step.metrics[reports::metric_key::benign("total")] = b;
  step.metrics[reports::metric_key::benign("caught")] = false_positives;
  step.checks = {
      CheckResult{"MUTANTS-CAUGHT", "harness", not_caught == 0 && n > 0,
                  "every mutant caught by at least one property in every arithmetic it is "
                  "meant to be harmful in",
                  fmt::format("{} of {} mutants caught wherever judged; caught per "
                              "arithmetic: {}",
                              n - not_caught, n, caught_text),
                  fmt::format("{} not caught", not_caught), "",
                  missed_detail.empty() ? "" : "not caught: " + missed_detail},
      CheckResult{"BENIGN-NOT-CAUGHT", "harness", false_positives == 0 && b > 0,
                  "no benign candidate (a correct rewrite) caught by any property in any "
                  "arithmetic it is meant to be correct in",
                  fmt::format("{} of {} benign candidates caught somewhere; false positives "
                              "per arithmetic: {}",
                              false_positives, b, flagged_text),
                  fmt::format("{} caught", false_positives), "",
                  flagged_detail.empty() ? "" : "caught (false positives): " + flagged_detail}};
  return step;
}

}  // namespace dpcheck::verify
