#pragma once
// What the tests that drive whole `dpcheck verify` runs in-process share: the CLI call, its
// output, reading a report file back, and a scratch directory per test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_cli.hpp"

namespace dpcheck::testing_support {

/// What one CLI call returned and printed.
struct CliOutput {
  int status;
  std::string out;
  std::string err;
};

/// `dpcheck ARGS...`, in this process.
inline CliOutput run_dpcheck(const std::vector<std::string>& args) {
  std::istringstream in;
  std::ostringstream out, err;
  const int status = dpcheck::cli::run_cli(args, in, out, err);
  return {status, out.str(), err.str()};
}

/// `dpcheck verify -q --cases CASES EXTRA...`: few cases keep the suite fast, and neither
/// the gate logic nor the split of the work depends on the count.
inline CliOutput run_verify(std::vector<std::string> extra, const std::string& cases) {
  std::vector<std::string> args{"verify", "-q", "--cases", cases};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_dpcheck(args);
}

/// The whole file, bytes as they are; empty when it does not exist.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A fresh directory named for the tag, the process and the running test, removed
/// afterwards. It also pins SOURCE_DATE_EPOCH, so that the runs made in it are comparable
/// byte for byte.
struct Scratch {
  explicit Scratch(const std::string& tag) {
    ::setenv("SOURCE_DATE_EPOCH", "307584000", 1);
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = std::filesystem::temp_directory_path() /
          ("dpcheck-" + tag + "-" + std::to_string(::getpid()) + "-" +
           (test ? test->name() : "suite"));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::filesystem::path dir;
};

}  // namespace dpcheck::testing_support
