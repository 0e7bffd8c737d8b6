// Every mutant must be caught by at least one property of the catalogue, judged by its
// role's expectations (rule in judge.hpp); the same rule must catch no production variant
// and no benign candidate (the "must not be caught" list). Each property is judged on the
// operating domain of the requirement naming it, as `dpcheck verify` judges it. Runs use
// mutant_settings() (judge.hpp: the environment's seed, 200 cases).
// Each test records its row under the build directory, in a folder per (seed, cases), so
// runs with other settings never mix; whichever test finds every row present writes the
// complete mutant × property table (Markdown) beside them. (A partial rerun after a code
// change can mix old and new rows of the same settings: rerun the label to refresh.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "mutants/judge.hpp"
#include "mutants/registry.hpp"
#include "verify/requirements.hpp"

namespace dv = dpcheck::variants;
namespace dm = dpcheck::mutants;
namespace dp = dpcheck::properties;
namespace fs = std::filesystem;

namespace {

const fs::path kTableDir = DPCHECK_MUTANT_TABLE_DIR;

void write_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  // Unique per process: ctest runs the tests of this file in parallel processes.
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
  }
  fs::rename(tmp, path);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path rows_dir() {
  const dp::RunSettings r = dm::mutant_settings();
  return kTableDir / "rows" /
         ("seed-" + std::to_string(r.seed) + "-cases-" + std::to_string(r.cases));
}

std::vector<std::string> property_ids() {
  std::vector<std::string> ids;
  for (const dp::PropertyDef& def : dp::catalogue()) ids.push_back(def.id);
  return ids;
}

// Writes the table once every row of `entries` is on disk. Each process writes its own row
// before reading the others, so the last to finish sees them all.
void write_table_if_complete(std::span<const dv::Entry> entries, const std::string& stem) {
  std::vector<dm::Row> rows;
  for (const dv::Entry& e : entries) {
    const fs::path p = rows_dir() / (std::string(e.name) + ".tsv");
    if (!fs::exists(p)) return;
    auto r = dm::deserialize(read_file(p));
    if (r.size() != 1) return;
    rows.push_back(r.front());
  }
  const dp::RunSettings r = dm::mutant_settings();
  const std::string md = "Seed " + std::to_string(r.seed) + ", " + std::to_string(r.cases) +
                         " cases per (property, variant, scalar).\n\n" +
                         dm::markdown(rows, property_ids());
  write_atomically(kTableDir / (stem + ".md"), md);
  std::cout << "\n"
            << stem << " (complete, " << (kTableDir / (stem + ".md")).string() << "):\n"
            << md;
}

const dp::Domain& domain_of(const std::string& property_id) {
  return dpcheck::verify::domain_of_check(dpcheck::verify::requirements(), property_id);
}

dm::Row run_and_record(const dv::Entry& e) {
  const dm::Row row = dm::judge_variant(e, dm::mutant_settings(), domain_of);
  write_atomically(rows_dir() / (row.variant + ".tsv"), dm::serialize(row));
  std::cout << dm::markdown({row}, property_ids());
  return row;
}

std::vector<std::string> names(std::span<const dv::Entry> entries) {
  std::vector<std::string> out;
  for (const dv::Entry& e : entries) out.emplace_back(e.name);
  return out;
}

}  // namespace

class MutantCaught : public testing::TestWithParam<std::string> {};

TEST_P(MutantCaught, ByAtLeastOneProperty) {
  const dv::Entry* e = dm::registry().find(GetParam());
  ASSERT_NE(e, nullptr);
  const dm::Row row = run_and_record(*e);
  EXPECT_TRUE(row.caught()) << e->name << " (" << e->summary << ") passes every property of "
                            << e->role;
  // In every arithmetic it is meant to be harmful in, not just in one of them.
  EXPECT_FALSE(row.judged_in.empty());
  for (const std::string& s : row.judged_in)
    EXPECT_TRUE(row.caught_in(s)) << e->name << " (" << e->summary << ") passes every property of "
                                  << e->role << " in " << s;
  EXPECT_EQ(row.judged_in.size() == dp::kAllScalars.size(), row.not_judged_why.empty())
      << e->name << ": a mutant judged in some arithmetics only must say why not in the rest";
  write_table_if_complete(dm::registry().entries(), "mutant-table");
}

INSTANTIATE_TEST_SUITE_P(Mutants, MutantCaught, testing::ValuesIn(names(dm::registry().entries())),
                         [](const auto& info) { return info.param; });

class ProductionNotCaught : public testing::TestWithParam<std::string> {};

TEST_P(ProductionNotCaught, ByAnyProperty) {
  const dv::Entry* e = dv::registry().find(GetParam());
  ASSERT_NE(e, nullptr);
  const dm::Row row = run_and_record(*e);
  for (const dm::Cell& c : row.cells) {
    EXPECT_TRUE(c.caught_in.empty())
        << c.property_id << " flags production " << e->name << ": " << c.detail;
    EXPECT_TRUE(c.inconclusive_in.empty()) << c.property_id << ": " << c.detail;
  }
  write_table_if_complete(dv::registry().entries(), "production-table");
}

INSTANTIATE_TEST_SUITE_P(Production, ProductionNotCaught,
                         testing::ValuesIn(names(dv::registry().entries())),
                         [](const auto& info) { return info.param; });

class BenignNotCaught : public testing::TestWithParam<std::string> {};

TEST_P(BenignNotCaught, ByAnyProperty) {
  const dv::Entry* e = dm::benign_registry().find(GetParam());
  ASSERT_NE(e, nullptr);
  const dm::Row row = run_and_record(*e);
  for (const dm::Cell& c : row.cells) {
    EXPECT_TRUE(c.caught_in.empty())
        << c.property_id << " flags benign " << e->name << " (" << e->summary << "): " << c.detail;
    EXPECT_TRUE(c.inconclusive_in.empty()) << c.property_id << ": " << c.detail;
  }
  write_table_if_complete(dm::benign_registry().entries(), "benign-table");
}

INSTANTIATE_TEST_SUITE_P(Benign, BenignNotCaught,
                         testing::ValuesIn(names(dm::benign_registry().entries())),
                         [](const auto& info) { return info.param; });

TEST(BenignList, AtLeastEightRewritesNoneAProductionVariantOrAMutant) {
  const auto benign = dm::benign_registry().entries();
  EXPECT_GE(benign.size(), 8u);
  for (const dv::Entry& e : benign) {
    EXPECT_EQ(dv::registry().find(e.name), nullptr) << e.name;
    EXPECT_EQ(dm::registry().find(e.name), nullptr) << e.name;
    EXPECT_NE(dv::registry().find(e.role), nullptr) << e.name << " re-implements " << e.role;
  }
}

// The flight-only mutants are wrong in the AP-101 arithmetic and nowhere else: caught in
// hfp32 and hfp64, and not caught in double (there they are the production code). Judged
// here in double too, on purpose, to show the IEEE gate alone passes them.
TEST(FlightOnlyMutants, CaughtInHfpAndNotInDouble) {
  const std::vector<dp::Scalar> both{dp::Scalar::f64, dp::Scalar::h32, dp::Scalar::h64};
  for (const char* name : {"mut_flight_root_estimate", "mut_flight_compare_2_digits_short"}) {
    SCOPED_TRACE(name);
    const dv::Entry* e = dm::registry().find(name);
    ASSERT_NE(e, nullptr);
    const dm::Row row = dm::judge_variant(*e, dm::mutant_settings(), domain_of, &both);
    EXPECT_TRUE(row.caught_in("hfp32"));
    EXPECT_TRUE(row.caught_in("hfp64"));
    EXPECT_FALSE(row.caught_in("double"));
  }
}

// Issue 20, item 6: a rewrite whose rule differs from U.V > TOL12 only in how it breaks a
// tie (>=, or the versine form with <=), inside the rounding margin of U.V, passes
// P-DECIDE-RULE on the requirement's domain, in every arithmetic; a threshold 64 ulps low,
// beyond the margin, still fails it wherever it is judged.
TEST(DecideRule, JudgesByEngineeringEffectNotByTheLastUnit) {
  const dp::PropertyDef* rule = dp::find_property("P-DECIDE-RULE");
  ASSERT_NE(rule, nullptr);
  const dp::Domain& domain = domain_of("P-DECIDE-RULE");
  for (const char* name : {"ok_exact_threshold_ge", "ok_exact_versine_le"}) {
    const dv::Entry* e = dm::benign_registry().find(name);
    ASSERT_NE(e, nullptr) << name;
    for (dp::Scalar s : dm::judged_in(name).scalars) {
      const dp::Outcome o = dp::run_property(*rule, *e, s, dm::mutant_settings(), domain);
      EXPECT_EQ(o.status, dp::Outcome::Status::passed)
          << name << " in " << dp::name(s) << ": "
          << (o.counterexample ? o.counterexample->message : o.error);
    }
  }
  const dv::Entry* low = dm::registry().find("mut_threshold_64ulp_low");
  ASSERT_NE(low, nullptr);
  for (dp::Scalar s : dm::judged_in(low->name).scalars)
    EXPECT_EQ(dp::run_property(*rule, *low, s, dm::mutant_settings(), domain).status,
              dp::Outcome::Status::failed)
        << dp::name(s);
}
