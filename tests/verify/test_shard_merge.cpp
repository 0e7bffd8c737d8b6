// Work split across processes (--jobs) and machines (--shard I/N, then dpcheck merge) gives
// the unsplit run's report directory byte for byte; shards that are not one run are refused.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "properties/outcome_codec.hpp"
#include "reports/json_writer.hpp"
#include "tests/verify/whole_run.hpp"
#include "verify/run_units.hpp"
#include "verify/run_verify.hpp"
#include "verify/shard_record.hpp"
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
  // The comparison covers the sensitivity table (issue 19, item 4), whose Monte Carlo
  // alternatives are units of their own: it is there, with its Monte Carlo cells measured.
  {
    const auto record = dpcheck::reports::from_results_json(slurp(whole / "results.json"));
    ASSERT_TRUE(record.sensitivity.ran);
    int measured = 0;
    for (const auto& row : record.sensitivity.rows)
      if (row.quantity == "ratio")
        for (const auto& c : row.alternatives) measured += c.measured ? 1 : 0;
    EXPECT_GE(measured, 4 * 6);
  }
  for (int n : {1, 2, 3, 7}) {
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
  // The field that differs and both values, with the files they came from.
  EXPECT_NE(r.err.find("different configurations: seed is 19791001 in " + three[0] +
                       "/shard-0-of-3.json and 7 in " + seeded[2] + "/shard-2-of-3.json"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

namespace {

// Rewrites a shard file with one byte replaced: the first digit after `after`, found at or
// after the text of `near` (the file's first occurrence when near is empty).
void change_digit(const fs::path& file, const std::string& near, const std::string& after) {
  std::string text = slurp(file);
  const std::size_t from = near.empty() ? 0 : text.find(near);
  ASSERT_NE(from, std::string::npos) << near;
  const std::size_t at = text.find(after, from);
  ASSERT_NE(at, std::string::npos) << after;
  char& digit = text[at + after.size()];
  ASSERT_TRUE(digit >= '0' && digit <= '9') << text.substr(at, 40);
  digit = digit == '9' ? '8' : static_cast<char>(digit + 1);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

// The key of the first unit (in file order) whose result holds needle.
std::string first_unit_holding(const fs::path& file, const std::string& needle) {
  const auto r = dpcheck::verify::read_shard(file);
  for (const auto& [key, result] : r.units)
    if (result.find(needle) != std::string::npos) return key;
  return "";
}

// Rewrites the shard as a forger would: a unit's result changed and the record written by
// dpcheck's own encoder, so whatever digests it carries match.
void forge(const fs::path& file, const std::string& key,
           const std::function<std::string(const std::string&)>& change) {
  auto r = dpcheck::verify::read_shard(file);
  r.units.at(key) = change(r.units.at(key));
  std::ofstream(file, std::ios::binary | std::ios::trunc) << dpcheck::verify::encode(r);
}

}  // namespace

TEST(ShardMerge, ATamperedOrCorruptedShardExitsTwoNamingTheFileAndTheField) {
  ShardScratch s;
  const fs::path clean = shards(s.dir, "clean", 1, {}, "3").front();
  const fs::path file = clean / "shard-0-of-1.json";
  const std::string original = slurp(file);
  // The first unit whose result counts cases (the first the file holds), and a passed one.
  const std::string first = first_unit_holding(file, "\"cases_run\":");
  const std::string property = first_unit_holding(file, "\"status\":\"passed\"");
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(property.empty());
  const fs::path out = s.dir / "merged";
  const auto refused = [&](const std::string& says) {
    const Output r = merge({clean.string()}, out);
    EXPECT_EQ(r.status, 2) << says << ": " << r.out;
    EXPECT_NE(r.err.find(file.string() + ": " + says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << says;
    fs::remove_all(out);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << original;
  };
  // One digit changed inside a number: in a unit's result (cases run, Monte Carlo
  // counts) and in a field of the record.
  change_digit(file, "", "\\\"cases_run\\\":");
  refused("unit '" + first + "' does not match its SHA-256 digest");
  change_digit(file, "\"montecarlo/0-", "\\\"accepted\\\":[");
  refused("unit 'montecarlo/0-");
  change_digit(file, "", "\n \"units_planned\": ");  // the field, not its digest
  refused("field 'units_planned' does not match its SHA-256 digest");
  // Content the digests match, but no run computes: fewer cases run than configured (the
  // candidate would pass on them), more accepts than trials (P(accept) above 1).
  namespace dv = dpcheck::verify;
  forge(file, property, [](const std::string& text) {
    auto o = dpcheck::properties::decode_outcome(text);
    o.cases_run = 1;
    o.distribution = {{"untagged", 1}};
    o.outside = 0;
    return dpcheck::properties::encode(o);
  });
  refused("unit '" + property + "': cases_run is 1, but a passed run judged every case " +
          "requested (3)");
  const std::string block = dv::monte_carlo_unit_key(0, dv::kMonteCarloBlock);
  forge(file, block, [](const std::string& text) {
    auto c = dv::decode_counts(text);
    c.accepted[3] = c.trials[3] + 1;
    return dv::encode(c);
  });
  refused("unit '" + block + "': accepted[3] is ");
  // More interrupted trials than rejects (an interrupted trial is a reject).
  forge(file, block, [](const std::string& text) {
    auto c = dv::decode_counts(text);
    std::int64_t bin0 = 0;
    for (int j = 0; j < dpcheck::analysis::cells_per_bin(c.bins); ++j) bin0 += c.trials[j];
    c.interrupted[c.at(0, 0, 0)] = bin0 + 1;
    return dv::encode(c);
  });
  refused("unit '" + block + "': interrupted[0] is ");
  // The analysis units (issue 23, item 2): a comparison row that drew fewer pairs than the
  // run, a figure metric dropped, a figure point that is not finite.
  forge(file, dv::kComparisonUnit, [](const std::string& text) {
    auto p = dpcheck::reports::from_part_json(text);
    p.accuracy.at(0).samples -= 1;
    return dpcheck::reports::to_part_json(p);
  });
  refused(std::string("unit '") + dv::kComparisonUnit + "': accuracy[0]: ");
  forge(file, dv::kFiguresUnit, [](const std::string& text) {
    auto p = dpcheck::reports::from_part_json(text);
    p.metrics.erase("figure2.max_rel_dev");
    return dpcheck::reports::to_part_json(p);
  });
  refused(std::string("unit '") + dv::kFiguresUnit + "': metrics: 'figure2.max_rel_dev' missing");
  forge(file, dv::kFiguresUnit, [](const std::string& text) {
    auto p = dpcheck::reports::from_part_json(text);
    p.figures.at(1).series.at(0).points.at(0).second = 1e308 * 10;
    return dpcheck::reports::to_part_json(p);
  });
  refused(std::string("unit '") + dv::kFiguresUnit + "': ");
  forge(file, property, [](const std::string& text) {
    auto o = dpcheck::properties::decode_outcome(text);
    o.cases_requested = 1;
    o.cases_run = 1;
    return dpcheck::properties::encode(o);
  });
  refused("unit '" + property + "': cases_requested is '1', this run's is '3'");
  // A run that could not resolve what it tests is not passed off as passed (issue 20).
  const std::string unresolved = first_unit_holding(file, "\"status\":\"not-resolvable\"");
  ASSERT_FALSE(unresolved.empty());
  forge(file, unresolved, [](const std::string& text) {
    auto o = dpcheck::properties::decode_outcome(text);
    o.status = dpcheck::properties::Outcome::Status::passed;
    o.unresolved.clear();
    return dpcheck::properties::encode(o);
  });
  refused("unit '" + unresolved + "': status passed with unresolved '', but the property " +
          "and counts give 'allowance at least the effect sought (");
  // The untouched shard merges (3 cases are too few for the self-check to pass: exit 1).
  const Output r = merge({clean.string()}, out);
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(fs::exists(out / "results.json"));
}

TEST(ShardMerge, AFullDiskDuringAShardWriteNamesTheSystemsReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  ShardScratch s;
  // The shard's partial file leads to /dev/full, where every write fails with ENOSPC.
  const fs::path dir = s.dir / "full";
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "shard-0-of-2.json.partial");
  const Output r = verify_30({"--shard", "0/2", "--out", dir.string()}, "1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find("cannot write '" + (dir / "shard-0-of-2.json.partial").string() +
                       "': " + std::string(std::strerror(ENOSPC))),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "shard-0-of-2.json"));
  EXPECT_FALSE(fs::is_symlink(dir / "shard-0-of-2.json.partial"));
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
