// Limits on the files verify and merge read whole (issue 18, README "Limits"): a JSON text
// nested too deep, a file over its size limit, or a value too long to quote gives exit 2
// and one short line; nothing is parsed that could overflow the stack.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_run.hpp"

namespace {

using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;
namespace fs = std::filesystem;

/// A directory of this process and this test: ctest runs the tests of this file in parallel
/// processes, and two of them write a file of the same name (shard-0-of-1.json).
fs::path scratch() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::path(::testing::TempDir()) /
      ("dpcheck-limits-" + std::to_string(::getpid()) + "-" + (test ? test->name() : "suite"));
  fs::create_directories(dir);
  return dir;
}

/// Removes every scratch directory of this process when the tests are done.
struct RemoveScratch : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    const std::string prefix = "dpcheck-limits-" + std::to_string(::getpid()) + "-";
    for (const auto& d : fs::directory_iterator(::testing::TempDir(), ec))
      if (d.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(d.path(), ec);
  }
};
[[maybe_unused]] const auto* const kRemoveScratch =
    ::testing::AddGlobalTestEnvironment(new RemoveScratch);

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = (scratch() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string deep(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string out_dir() { return (scratch() / "out").string(); }

/// Exit 2, one line, at most 400 bytes, mentioning what; and --out not created.
::testing::AssertionResult refused_short(const dpcheck::cli::testing::Run& r,
                                         const std::string& what) {
  auto ok = usage_error(r, what);
  if (!ok) return ok;
  if (r.err.size() > 400) return ::testing::AssertionFailure() << r.err.size() << " bytes";
  if (fs::exists(out_dir())) return ::testing::AssertionFailure() << "--out was written";
  return ::testing::AssertionSuccess();
}

// A value nested 100k deep used to crash verify (SIGSEGV in nlohmann's serializer while
// the message quoting it was built).
TEST(InputLimits, ADeepBaselineIsRefusedBeforeItIsParsed) {
  const std::string path =
      write_file("dpcheck_deep_baseline.json", "{\"schema\": " + deep(100000) + "}");
  EXPECT_TRUE(refused_short(run({"verify", "-q", "--out", out_dir(), "--baseline", path}),
                            "nested deeper than 64 levels"));
  fs::remove(path);
}

TEST(InputLimits, AValueInABaselineIsQuotedByAnExcerpt) {
  const std::string path = write_file("dpcheck_long_baseline.json",
                                      "{\"schema\": \"" + std::string(1 << 20, 'x') + "\"}");
  const auto r = run({"verify", "-q", "--out", out_dir(), "--baseline", path});
  EXPECT_TRUE(refused_short(r, "$.schema: expected \"dpcheck-run/1\", found \"xxxx")) << r.err;
  fs::remove(path);
}

TEST(InputLimits, ABaselineOverItsSizeLimitIsRefusedUnread) {
  const std::string path = write_file("dpcheck_huge_baseline.json", "{");
  fs::resize_file(path, (64u << 20) + 1);  // sparse: no disk space taken
  EXPECT_TRUE(refused_short(run({"verify", "-q", "--out", out_dir(), "--baseline", path}),
                            "is 67108865 bytes, over the limit of 67108864"));
  fs::remove(path);
}

TEST(InputLimits, ABaselineThatIsADirectoryIsNamedSo) {
  EXPECT_TRUE(
      refused_short(run({"verify", "-q", "--out", out_dir(), "--baseline", ::testing::TempDir()}),
                    "is a directory"));
}

TEST(InputLimits, ADeepConfigIsRefused) {
  const std::string path =
      write_file("dpcheck_deep_config.json", "{\"system\": " + deep(100000) + "}");
  EXPECT_TRUE(refused_short(run({"verify", "-q", "--out", out_dir(), "--config", path}),
                            "nesting deeper than 64 levels"));
  fs::remove(path);
}

TEST(InputLimits, AConfigOverItsSizeLimitIsRefused) {
  // Valid JSON, padded with spaces past 1 MiB.
  const std::string path =
      write_file("dpcheck_big_config.json", "{" + std::string(1 << 20, ' ') + "}");
  EXPECT_TRUE(refused_short(run({"verify", "-q", "--out", out_dir(), "--config", path}),
                            "is 1048578 bytes, over the limit of 1048576"));
  fs::remove(path);
}

TEST(InputLimits, AConfigKeyOrValueIsQuotedByAnExcerpt) {
  const std::string path = write_file(
      "dpcheck_long_key.json",
      "{\"" + std::string(100000, 'k') + "\": 1, \"cases\": \"" + std::string(100000, '9') + "\"}");
  const auto r = run({"verify", "-q", "--out", out_dir(), "--config", path});
  EXPECT_TRUE(usage_error(r, "kkkk...: unknown key")) << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 600u);
  fs::remove(path);
}

TEST(InputLimits, ADeepShardIsRefused) {
  const std::string path = write_file("shard-0-of-1.json", "{\"format\": " + deep(100000) + "}");
  EXPECT_TRUE(refused_short(run({"merge", "-q", "--out", out_dir(), path}),
                            "nested deeper than 64 levels"));
  fs::remove(path);
}

TEST(InputLimits, AShardOverItsSizeLimitIsRefusedUnread) {
  const std::string path = write_file("shard-0-of-1.json", "{");
  fs::resize_file(path, (256u << 20) + 1);
  EXPECT_TRUE(refused_short(run({"merge", "-q", "--out", out_dir(), path}),
                            "is 268435457 bytes, over the limit of 268435456"));
  fs::remove(path);
}

}  // namespace
