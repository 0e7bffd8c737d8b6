#pragma once
// The rule that decides whether a property caught a mutant, and the mutant × property
// table built from it.
//
// Rule: a property catches a mutant when it reaches a definite verdict (passed or failed)
// that contradicts what the property expects of the mutant's role, the production
// variant it impersonates:
//   - the role must satisfy the property (Expectation::holds) and the mutant fails it; or
//   - the role is expected to break it (anomaly_expected, finding) and the mutant passes:
//     the suite asserts that the role's failure is found, so a copy that no longer fails
//     is flagged by the very same assertion.
// gave-up and error outcomes are not verdicts: they are reported as inconclusive and
// never count as caught. The same rule applied to the production variants must catch
// nothing, else it would flag correct code too.
#include <functional>
#include <string>
#include <vector>

#include "mutants/registry.hpp"
#include "properties/driver.hpp"
#include "properties/outcome.hpp"

namespace dpcheck::mutants {

enum class Judgement { caught, not_caught, inconclusive };

/// How one outcome is judged; why holds a short reason when caught or inconclusive.
struct Judged {
  Judgement judgement = Judgement::not_caught;
  std::string why;
};

Judged judge(const properties::Outcome& o);

/// One variant (mutant or production) under one property, over the property's scalars.
struct Cell {
  std::string property_id;
  bool applies = false;
  std::vector<std::string> caught_in;        ///< scalar names
  std::vector<std::string> inconclusive_in;  ///< scalar names, with the error text in detail
  std::string detail;                        ///< first catch: why, counterexample line and message
  /// Fewest cases any scalar ran before its failure (0: caught by passing, or not caught):
  /// how far below the case count the catch sits.
  int cases_to_catch = 0;
};

struct Row {
  std::string variant;
  std::string role;
  std::string summary;
  std::vector<Cell> cells;  ///< in catalogue order, one per property
  /// The arithmetics it was judged in (scalar names, kAllScalars order) and why not the rest.
  std::vector<std::string> judged_in;
  std::string not_judged_why;
  bool caught() const;
  /// Whether some property caught it in arithmetic `scalar` (a name as properties::name).
  bool caught_in(const std::string& scalar) const;
};

/// Cases per (property, variant, scalar) for mutant and control runs unless
/// DPCHECK_MUTANT_CASES says otherwise. Measured at the default seed: every mutant is
/// caught within 8 cases (the table's @N), while approx_dp's control needs more than 50 to
/// reproduce its findings (F-2 in P-DECIDE-EQ5); 200 passes for seeds 1-8 (all tests) and
/// 10-40 (controls). The label then takes ~10 s on 2 cores; 1000 cases took 31 s.
inline constexpr int kMutantCases = 200;

/// The run seed from properties::settings_from_environment() (DPCHECK_SEED, RC_PARAMS);
/// cases from DPCHECK_MUTANT_CASES (1 to 10000000), else kMutantCases. Bad values throw
/// std::invalid_argument naming the variable.
properties::RunSettings mutant_settings();

/// The operating domain a property is judged on (verify::domain_of_check binds the
/// requirements catalogue's); empty: every property unrestricted.
using DomainOf = std::function<const properties::Domain&(const std::string& property_id)>;

/// The self-check's cases per (property, variant, scalar) in the IEEE types and mp50: the
/// run's count, but at least kMinMutantCases. Judged per arithmetic, a mutant must be caught
/// in each: at the default seed two need more than 40 in float (mut_no_hemisphere_check,
/// mut_guard_cos_0_9), and 60 catches every one; a run of fewer cases (a quick check) still
/// gets a self-check that means something.
inline constexpr int kMinMutantCases = 60;

/// The self-check's cases per (property, variant, scalar) in the flight arithmetics (hfp32,
/// hfp64), whatever the run's count: emulated, a case there costs several IEEE cases.
/// Measured single-threaded under a load of 8: every entry judged in hfp32 and hfp64 at 25
/// cases took 13.4 s, in the IEEE types and mp50 at 200 cases 30.9 s. At the default seed
/// every catch there needs at most 8 cases (the table's @N, tests/mutants).
inline constexpr int kFlightMutantCases = 25;

/// The cases judge_variant runs in scalar s for a run of `cases`, and the most in any.
int self_check_cases(properties::Scalar s, int cases);
int most_self_check_cases(int cases);

/// Runs every property of the catalogue that applies to e, in each of its scalars that e
/// is judged in (judged_in(e.name), or `only` when given), with the given seed and
/// self_check_cases(s, settings.cases) cases, on each property's domain, and
/// judges each outcome. An outcome in an IEEE or mp50 scalar the domain does not gate in is
/// not judged (it cannot catch); the flight arithmetics are judged on the domain's TOL12,
/// separation and delta whatever its scalar list says, since a candidate's arithmetic plan
/// puts every candidate-gated requirement there (issue 20, item 2).
Row judge_variant(const variants::Entry& e, const properties::RunSettings& settings,
                  const DomainOf& domain_of = {},
                  const std::vector<properties::Scalar>* only = nullptr);

/// Row as lines of tab-separated text, and back (for collecting rows across processes).
std::string serialize(const Row& r);
std::vector<Row> deserialize(const std::string& text);

/// The table as Markdown: one line per row, one column per property, then the catching
/// counterexample of every caught cell.
std::string markdown(const std::vector<Row>& rows, const std::vector<std::string>& property_ids);

}  // namespace dpcheck::mutants
