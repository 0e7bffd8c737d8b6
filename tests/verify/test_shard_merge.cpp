// Work split across processes (--jobs) and machines (--shard I/N, then dpcheck merge) gives
// the unsplit run's report directory byte for byte; shards that are not one run are refused.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/verify/whole_run.hpp"
#include "verify/run_units.hpp"
#include "verify/run_verify.hpp"
#include "verify/system.hpp"

namespace fs = std::filesystem;

namespace {

using Output = dpcheck::testing_support::CliOutput;
using dpcheck::testing_support::run_dpcheck;
using dpcheck::testing_support::slurp;

// Few cases keep the suite fast; the split does not depend on the count.
Output verify_30(std::vector<std::string> extra, const std::string& cases = "30") {
  return dpcheck::testing_support::run_verify(std::move(extra), cases);
}

const char* const kFiles[] = {"results.json", "report.md", "report.html", "junit.xml"};

// Each test makes its own runs: ctest runs every test in a process of its own.
struct ShardScratch : dpcheck::testing_support::Scratch {
  ShardScratch() : Scratch("shard-test") {}
};

void expect_same_reports(const fs::path& a, const fs::path& b) {
  for (const char* f : kFiles) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs in " << b;
}

// Runs the N shards of a verify run into dir/tag-i and returns their directories.
std::vector<std::string> shards(const fs::path& dir, const std::string& tag, int n,
                                std::vector<std::string> extra = {},
                                const std::string& cases = "30") {
  std::vector<std::string> dirs;
  for (int i = 0; i < n; ++i) {
    const fs::path d = dir / (tag + "-" + std::to_string(i));
    std::vector<std::string> args{
        "--jobs", "2", "--shard", std::to_string(i) + "/" + std::to_string(n), "--out", d.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Output r = verify_30(args, cases);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find("shard " + std::to_string(i) + "/" + std::to_string(n) + ": "), 0u)
        << r.out;
    dirs.push_back(d.string());
  }
  return dirs;
}

Output merge(std::vector<std::string> dirs, const fs::path& out) {
  std::vector<std::string> args{"merge", "-q", "--out", out.string()};
  args.insert(args.end(), dirs.begin(), dirs.end());
  return run_dpcheck(args);
}

}  // namespace

TEST(ShardMerge, WorkerProcessesAndMergedShardsGiveTheUnsplitRunsReportsByteForByte) {
  ShardScratch s;
  const fs::path whole = s.dir / "whole";
  const Output one = verify_30({"--jobs", "1", "--out", whole.string()});
  ASSERT_EQ(one.status, 0) << one.err;
  const Output two = verify_30({"--jobs", "2", "--out", (s.dir / "jobs2").string()});
  EXPECT_EQ(two.status, 0) << two.err;
  expect_same_reports(whole, s.dir / "jobs2");
  for (int n : {1, 3, 7}) {
    auto dirs = shards(s.dir, "n" + std::to_string(n), n);
    // The order the shards are named in does not matter.
    std::reverse(dirs.begin(), dirs.end());
    const fs::path out = s.dir / ("merged-" + std::to_string(n));
    const Output r = merge(dirs, out);
    ASSERT_EQ(r.status, 0) << n << " shards: " << r.err;
    // The gate lines are the unsplit run's; only the directory named differs.
    EXPECT_EQ(r.out.substr(0, r.out.rfind("PASSED")), one.out.substr(0, one.out.rfind("PASSED")));
    expect_same_reports(whole, out);
  }
}

TEST(ShardMerge, ShardsThatAreNotOneRunExitTwoAndWriteNothing) {
  ShardScratch s;
  // One case per property: the refusals come before any work is merged.
  const auto three = shards(s.dir, "three", 3, {}, "1");
  const std::string other_seed = shards(s.dir, "seed", 1, {"--seed", "7"}, "1").front();
  const fs::path out = s.dir / "refused";
  struct Case {
    std::vector<std::string> dirs;
    std::string says;
  };
  const std::vector<Case> cases{
      {{three[0], three[2]}, "shard(s) 1 of 3 missing"},
      {{three[0], three[1], three[1], three[2]}, "given twice"},
      {{three[0], three[1], other_seed}, "different shard counts"},
      {{three[0], (s.dir / "nowhere").string()}, "cannot be read"},
      {{s.dir.string()}, "holds 0 shard records"},
  };
  for (const auto& c : cases) {
    const Output r = merge(c.dirs, out);
    EXPECT_EQ(r.status, 2) << c.says;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.says;
  }
  // Same count, different seed: the configurations differ.
  const auto seeded = shards(s.dir, "seeded", 3, {"--seed", "7"}, "1");
  const Output r = merge({three[0], three[1], seeded[2]}, out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("different configurations"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ShardMerge, MalformedShardOrJobsFlagsExitTwoBeforeAnyWork) {
  ShardScratch s;
  const fs::path out = s.dir / "flags";
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--shard", "3/3"},
                                               {"--shard", "0/0"},
                                               {"--shard", "x"},
                                               {"--jobs", "0"},
                                               {"--jobs", "many"}}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", out.string()});
    const Output r = verify_30(a);
    EXPECT_EQ(r.status, 2) << args[0] << " " << args[1];
    EXPECT_NE(r.err.find("accepted:"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(ShardMerge, MonteCarloBlocksSumToTheWholeRunAndSurviveTheirEncoding) {
  namespace dv = dpcheck::verify;
  dv::Config c = dv::default_config();
  c.system.trials = 12345;  // not a multiple of the block: the last block is short
  const auto reg = dv::run_registry(c.candidate);
  const auto mc = dv::monte_carlo_config(c, reg);
  const auto blocks = dv::monte_carlo_blocks(c.system.trials);
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks.back(), (std::pair<std::int64_t, std::int64_t>{10000, 12345}));
  dv::UnitResults units;
  for (const auto& [b, e] : blocks)
    units[dv::monte_carlo_unit_key(b, e)] = dv::encode(dpcheck::analysis::run_trials(mc, b, e));
  const auto whole = dpcheck::analysis::run_trials(mc, 0, c.system.trials);
  EXPECT_EQ(dv::monte_carlo_counts(c, units), whole);
  EXPECT_EQ(dv::decode_counts(dv::encode(whole)), whole);
  EXPECT_THROW(dv::decode_counts("{}"), std::invalid_argument);
  units.erase(units.begin());
  EXPECT_THROW(dv::monte_carlo_counts(c, units), std::runtime_error);
}
