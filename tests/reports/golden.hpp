#pragma once
// Golden-file comparison. The golden files live in tests/reports/golden/ and are the
// reviewed output of the writers on fixture_record(). To regenerate them after an intended
// change, run the tests with DPCHECK_UPDATE_GOLDEN=1 (those tests then report SKIPPED, not
// passed) and review the diff with git before committing:
//   DPCHECK_UPDATE_GOLDEN=1 ctest --test-dir build/<dir> -L reports
#include <filesystem>
#include <string>

namespace dpcheck::reports::testing {

/// tests/reports/golden, from the build's source tree.
std::filesystem::path golden_dir();

/// Empty when `actual` equals the golden file `name`, else a description of the first
/// difference. In update mode writes the file and returns "updated".
std::string compare_golden(const std::string& name, const std::string& actual);

bool update_golden_mode();

std::string read_file(const std::filesystem::path& p);

}  // namespace dpcheck::reports::testing

// Compares with the golden file; skips (never passes) when the file was just rewritten.
#define EXPECT_GOLDEN(name, actual)                                                             \
  do {                                                                                          \
    const std::string golden_diff_ = ::dpcheck::reports::testing::compare_golden(name, actual); \
    if (::dpcheck::reports::testing::update_golden_mode()) GTEST_SKIP() << "updated " << name;  \
    EXPECT_EQ(golden_diff_, "") << "golden file " << name;                                      \
  } while (0)
