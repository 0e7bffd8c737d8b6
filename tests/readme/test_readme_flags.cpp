// Driven by README.md: every flag in the usage of `verify`, `merge` (the block under "The
// main job") and of `variants`, `oracle`, `eval`, `replay` (the code spans under "The other
// commands") is a flag of that command's --help and the reverse; every one is accepted with
// a valid value and does what the README says where the output shows it; and every value
// flag refuses an empty value with one usage line (exit 2) before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_run.hpp"
#include "tests/verify/whole_run.hpp"

namespace fs = std::filesystem;
using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;
using dpcheck::testing_support::Scratch;
using dpcheck::testing_support::slurp;
using Json = nlohmann::json;

namespace {

const std::vector<std::string> kCommands = {"variants", "oracle", "eval",
                                            "verify",   "merge",  "replay"};

/// A flag as a usage line or the help shows it: its names and whether it takes a value.
struct Flag {
  std::vector<std::string> names;  ///< "-q", "--quiet"
  bool takes_value = false;
};

std::string readme() {
  const char* dir = std::getenv("DPCHECK_SOURCE_DIR");
  if (dir == nullptr) return "";
  return slurp(fs::path(dir) / "README.md");
}

/// The text from heading to the next heading of the same or a higher level.
std::string section(const std::string& text, const std::string& heading) {
  const auto start = text.find("\n" + heading + "\n");
  if (start == std::string::npos) return "";
  const auto end = text.find("\n## ", start + heading.size() + 2);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// The usage forms of each command: the lines of the main job's code block (a line starting
/// "dpcheck CMD" and its indented continuations), and the code spans starting "dpcheck CMD"
/// in the other commands' list.
std::map<std::string, std::vector<std::string>> readme_usage(const std::string& text) {
  std::map<std::string, std::vector<std::string>> usage;
  const std::string main_job = section(text, "## The main job: `dpcheck verify`");
  const auto open = main_job.find("\n```\n");
  const auto close = main_job.find("\n```\n", open + 1);
  if (open != std::string::npos && close != std::string::npos) {
    std::istringstream block(main_job.substr(open + 5, close - open - 5));
    std::string last;  // the command whose first line came last
    for (std::string line; std::getline(block, line);) {
      if (line.rfind("dpcheck ", 0) == 0) {
        last = line.substr(8, line.find(' ', 8) - 8);
        usage[last].push_back(line);
      } else if (!last.empty() && !line.empty() && line.front() == ' ') {
        usage[last].back() += " " + line;
      }
    }
  }
  const std::string others = section(text, "## The other commands");
  static const std::regex span("`(dpcheck ([a-z]+)[^`]*)`");
  for (std::sregex_iterator it(others.begin(), others.end(), span), end; it != end; ++it)
    usage[(*it)[2].str()].push_back((*it)[1].str());
  return usage;
}

/// Flags of one usage form: a token starting with '-' (brackets and parentheses stripped),
/// taking a value when the next token is a placeholder rather than a flag or '|'.
std::vector<Flag> usage_flags(const std::string& form) {
  std::vector<std::string> tokens;
  std::istringstream s(form);
  for (std::string t; s >> t;) {
    const auto first = t.find_first_not_of("[(");
    const auto last = t.find_last_not_of("])");
    tokens.push_back(first == std::string::npos ? "" : t.substr(first, last - first + 1));
  }
  std::vector<Flag> flags;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t.size() < 2 || t[0] != '-' || t == "-") continue;
    const bool value = i + 1 < tokens.size() && !tokens[i + 1].empty() && tokens[i + 1][0] != '-' &&
                       tokens[i + 1] != "|" && tokens[i + 1].find('\'') == std::string::npos &&
                       tokens[i + 1].find("...") == std::string::npos;
    flags.push_back(Flag{{t}, value});
  }
  return flags;
}

/// The options of `dpcheck CMD --help` (the "Options:" lines), --help itself left out.
std::vector<Flag> help_flags(const std::string& cmd) {
  const auto r = run({cmd, "--help"});
  EXPECT_EQ(r.status, 0) << r.err;
  std::vector<Flag> flags;
  std::istringstream s(r.out);
  bool in_options = false;
  static const std::regex option_line(R"(^  (-[^ ]+)( [^ ]+)?(  |$))");
  for (std::string line; std::getline(s, line);) {
    if (line == "Options:") in_options = true;
    if (line.empty() || line.back() == ':') in_options = line == "Options:";
    std::smatch m;
    if (!in_options || !std::regex_search(line, m, option_line)) continue;
    Flag f;
    std::istringstream names(m[1].str());
    for (std::string n; std::getline(names, n, ',');) f.names.push_back(n);
    f.takes_value = m[2].matched;
    if (std::find(f.names.begin(), f.names.end(), "--help") == f.names.end()) flags.push_back(f);
  }
  return flags;
}

bool same_flag(const Flag& a, const Flag& b) {
  for (const auto& n : a.names)
    if (std::find(b.names.begin(), b.names.end(), n) != b.names.end()) return true;
  return false;
}

}  // namespace

TEST(ReadmeFlags, UsageBlocksListExactlyTheFlagsOfEachCommandsHelp) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty()) << "README.md not found: DPCHECK_SOURCE_DIR unset";
  const auto usage = readme_usage(text);
  for (const std::string& cmd : kCommands) {
    ASSERT_TRUE(usage.count(cmd)) << "README: no usage for dpcheck " << cmd;
    std::vector<Flag> documented;
    for (const std::string& form : usage.at(cmd))
      for (const Flag& f : usage_flags(form)) documented.push_back(f);
    const std::vector<Flag> help = help_flags(cmd);
    for (const Flag& d : documented) {
      const auto h =
          std::find_if(help.begin(), help.end(), [&](const Flag& x) { return same_flag(d, x); });
      if (h == help.end()) {
        ADD_FAILURE() << "README documents " << d.names[0] << " for dpcheck " << cmd
                      << "; its --help has no such flag";
        continue;
      }
      EXPECT_EQ(d.takes_value, h->takes_value)
          << "dpcheck " << cmd << " " << d.names[0] << ": the README and --help disagree on "
          << "whether it takes a value";
    }
    for (const Flag& h : help)
      EXPECT_TRUE(std::any_of(documented.begin(), documented.end(),
                              [&](const Flag& d) { return same_flag(d, h); }))
          << "dpcheck " << cmd << " --help has " << h.names.back()
          << "; the README's usage does not";
  }
}

// Every value flag of every command, with '' and with '=': one usage line naming the flag
// and what it accepts, exit 2, before any work (an empty --shard used to run the whole
// unsharded job and replace --out).
TEST(ReadmeFlags, EveryValueFlagRefusesAnEmptyValue) {
  int checked = 0;
  for (const std::string& cmd : kCommands)
    for (const Flag& f : help_flags(cmd)) {
      if (!f.takes_value) continue;
      const std::string& name = f.names.back();
      for (const std::vector<std::string>& args :
           {std::vector<std::string>{cmd, name, ""}, std::vector<std::string>{cmd, name + "="}}) {
        const auto r = run(args);
        EXPECT_TRUE(usage_error(r, name + ": empty value; accepted: "))
            << "dpcheck " << cmd << " " << args.back();
        ++checked;
      }
    }
  EXPECT_GE(checked, 2 * 20);  // verify 10, merge 3, oracle 5, eval 10 value flags
}

namespace {

/// A valid value for every value flag the README documents: a flag the README gains gets
/// one here, or the test below fails.
const std::map<std::string, std::string>& valid_values() {
  static const std::map<std::string, std::string> v = {
      {"--delta", "0.002"},
      {"--lambda-ideal", "0.041"},
      {"--tol12", "0.999997378244306"},
      {"--interval", "3.2"},
      {"--digits", "12"},
      {"--u", "1,0,0"},
      {"--v", "0.9999999,0.0004,0"},
      {"--scalar", "hfp32"},
      {"--add-policy", "wide"},
      {"--seed", "5"},
      {"--cases", "1"},
      {"--mc-trials", "7"},
      {"--jobs", "1"},
      {"--shard", "0/1"},
      {"--candidate", "approx_dp"},
      {"--plan", "DOUBLE"},
  };
  return v;
}

Json results(const fs::path& dir) { return Json::parse(slurp(dir / "results.json")); }

}  // namespace

TEST(ReadmeFlags, EveryDocumentedValueFlagHasAValidValueHere) {
  const auto usage = readme_usage(readme());
  // Flags whose value is a path made by the test below.
  const std::set<std::string> paths = {"--config", "--out", "--baseline", "--summary-to",
                                       "--input"};
  for (const auto& [cmd, forms] : usage)
    for (const std::string& form : forms)
      for (const Flag& f : usage_flags(form)) {
        if (!f.takes_value) continue;
        EXPECT_TRUE(valid_values().count(f.names[0]) || paths.count(f.names[0]))
            << "dpcheck " << cmd << " " << f.names[0] << ": no valid value known to this test";
      }
}

TEST(ReadmeFlags, VariantsOracleEvalReplayAcceptTheirFlagsAndShowTheValues) {
  const auto& v = valid_values();
  {
    const auto r = run({"variants", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(Json::parse(r.out).at(0).at("name"), "approx_dp");
  }
  {
    const auto r =
        run({"oracle", "--delta", v.at("--delta"), "--lambda-ideal", v.at("--lambda-ideal"),
             "--interval", v.at("--interval"), "--digits", v.at("--digits"), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j.at("delta_rad").at("decimal"), "0.002");
    EXPECT_EQ(j.at("interval_s").at("decimal"), "3.2");
    EXPECT_EQ(j.at("digits_requested"), 12);
    EXPECT_EQ(j.at("lambda_ideal_deg_s").at("decimal"), "4.10000000000e-02");
  }
  {
    const auto r = run({"oracle", "--delta", v.at("--delta"), "--tol12", v.at("--tol12")});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("JSC-16238 equations at delta = 0.002 rad"), std::string::npos) << r.out;
  }
  Scratch s("readme-flags");
  for (const std::string policy : {"guard-digit", "wide"}) {
    const auto r =
        run({"eval", "--delta", v.at("--delta"), "--tol12", v.at("--tol12"), "--u", v.at("--u"),
             "--v", v.at("--v"), "--scalar", v.at("--scalar"), "--add-policy", policy, "--interval",
             v.at("--interval"), "--digits", v.at("--digits"), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j.at("variant_tol12"), v.at("--tol12"));
    EXPECT_EQ(j.at("variants").at(0).at("scalar"), "hfp32");
    EXPECT_EQ(j.at("input").at("u"), Json::array({"1", "0", "0"}));
  }
  {
    const fs::path csv = s.dir / "pairs.csv";
    std::ofstream(csv) << "delta,ux,uy,uz,vx,vy,vz\n0.002,1,0,0,0.9999999,0.0004,0\n";
    const auto r =
        run({"eval", "--input", csv.string(), "--lambda-ideal", v.at("--lambda-ideal"), "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j.at("input").at("line"), 2);
    EXPECT_EQ(j.at("variant_tol12").get<std::string>().substr(0, 17), "9.999973782443063");
  }
  {
    const std::string line =
        "P-COS-LE-1 exact_dp double delta=0x1.0624dd2f1a9fcp-9 tol12=0x1.ffffa8074a426p-1 "
        "u=0x1p+0,0x0p+0,0x0p+0 v=0x1p+0,0x0p+0,0x0p+0;";
    const auto r = run({"replay", line});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "holds\n");
  }
}

// verify and merge with every documented flag: each value reaches the record (the trial
// count of --mc-trials, the seed, the cases, the candidate, the configuration), the
// baseline gate appears, the shard file is written, merge turns it into a report, and
// --summary-to appends. One case keeps it fast (the self-check then fails: exit 1).
TEST(ReadmeFlags, VerifyAndMergeAcceptTheirFlagsAndTheValuesReachTheRecord) {
  const auto& v = valid_values();
  Scratch s("readme-verify");
  const fs::path cfg = s.dir / "config.json";
  std::ofstream(cfg) << R"({"case_name": "README flags"})"
                     << "\n";
  const std::vector<std::string> common{
      "verify",       "-q",          "--config",      cfg.string(),  "--seed",
      v.at("--seed"), "--cases",     v.at("--cases"), "--mc-trials", v.at("--mc-trials"),
      "--jobs",       v.at("--jobs")};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  };
  const fs::path a = s.dir / "a", b = s.dir / "b", shards = s.dir / "shards", m = s.dir / "m";
  const auto ra = with({"--candidate", v.at("--candidate"), "--out", a.string(), "--summary-to",
                        (s.dir / "a.md").string()});
  ASSERT_NE(ra.status, 2) << ra.err;
  const Json ja = results(a);
  EXPECT_EQ(ja.at("system").at("trials"), 7);
  EXPECT_EQ(ja.at("provenance").at("seed"), 5);
  EXPECT_EQ(ja.at("provenance").at("cases"), 1);
  EXPECT_EQ(ja.at("provenance").at("config_source"), cfg.string());
  EXPECT_EQ(ja.at("case_name"), "README flags");
  EXPECT_EQ(ja.at("candidate"), "approx_dp");
  EXPECT_EQ(slurp(s.dir / "a.md"), slurp(a / "summary.md"));

  // A baseline must come from the same configuration (the candidate included).
  const auto rb = with({"--candidate", v.at("--candidate"), "--baseline",
                        (a / "results.json").string(), "--out", b.string()});
  ASSERT_NE(rb.status, 2) << rb.err;
  EXPECT_NE(rb.out.find("baseline: " + (a / "results.json").string()), std::string::npos) << rb.out;

  const auto rs = with(
      {"--candidate", v.at("--candidate"), "--shard", v.at("--shard"), "--out", shards.string()});
  ASSERT_EQ(rs.status, 0) << rs.err;
  EXPECT_TRUE(fs::exists(shards / "shard-0-of-1.json"));

  const bool chromium = std::system("command -v chromium >/dev/null 2>&1") == 0;
  std::vector<std::string> merge{"merge",
                                 "-q",
                                 shards.string(),
                                 "--out",
                                 m.string(),
                                 "--baseline",
                                 (b / "results.json").string(),
                                 "--summary-to",
                                 (s.dir / "m.md").string()};
  if (chromium) merge.push_back("--pdf");
  const auto rm = run(merge);
  ASSERT_NE(rm.status, 2) << rm.err;
  const Json jm = results(m);
  EXPECT_EQ(jm.at("system").at("trials"), 7);
  EXPECT_EQ(jm.at("provenance").at("seed"), 5);
  EXPECT_NE(rm.out.find("baseline: " + (b / "results.json").string()), std::string::npos) << rm.out;
  EXPECT_EQ(slurp(s.dir / "m.md"), slurp(m / "summary.md"));
  if (!chromium) GTEST_SKIP() << "chromium not installed: merge --pdf NOT checked";
  EXPECT_TRUE(fs::exists(m / "report.pdf"));
}

// Each command's help states its own exit codes, and the top-level help no longer gives
// one meaning of 1 for all (it said "the oracle could not certify", which for verify and
// merge is wrong: there 1 is a failed gate). verify's agree with the README's list.
TEST(ReadmeFlags, EachCommandsHelpStatesItsOwnExitCodes) {
  const std::map<std::string, std::string> one = {{"variants", "Exit 0; 2: bad usage"},
                                                  {"oracle", "1: a value could not be proven"},
                                                  {"eval", "1: the oracle could not prove one"},
                                                  {"verify", "1: a gate failed"},
                                                  {"merge", "1: a gate failed"},
                                                  {"replay", "1 fails"}};
  for (const auto& [cmd, meaning] : one) {
    const auto r = run({cmd, "--help"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string first = r.out.substr(0, r.out.find('\n'));
    EXPECT_NE(first.find("Exit 0"), std::string::npos) << cmd << ": " << first;
    EXPECT_NE(first.find(meaning), std::string::npos) << cmd << ": " << first;
    EXPECT_NE(first.find("2"), std::string::npos) << cmd << ": " << first;
  }
  const auto top = run({"--help"});
  EXPECT_EQ(top.out.find("1 the oracle could not certify a result"), std::string::npos) << top.out;
  EXPECT_NE(top.out.find("verify, merge: a gate failed"), std::string::npos) << top.out;
  const std::string text = readme();
  const std::string codes = section(text, "## The main job: `dpcheck verify`");
  EXPECT_NE(codes.find("- 1: a gate failed."), std::string::npos);
  EXPECT_NE(codes.find("- 2: bad usage, bad configuration, or an internal error"),
            std::string::npos);
}
