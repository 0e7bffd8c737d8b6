#include <gtest/gtest.h>

#include <cstdlib>

#include "verify/provenance.hpp"

namespace dv = dpcheck::verify;

TEST(Provenance, SourceDateEpochFixesTheDate) {
  ::setenv("SOURCE_DATE_EPOCH", "307584000", 1);  // 1979-10-01T00:00:00Z, the memo's month
  EXPECT_EQ(dv::run_date_utc(), "1979-10-01T00:00:00");
  ::setenv("SOURCE_DATE_EPOCH", "soon", 1);
  EXPECT_THROW(dv::run_date_utc(), std::invalid_argument);
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(dv::run_date_utc().size(), 19u);
}

TEST(Provenance, BuildInfoNamesCommitCompilerAndLibraries) {
  const auto b = dv::build_info();
  EXPECT_TRUE(b.git_commit == "unknown" ||
              (b.git_commit.size() == 40 &&
               b.git_commit.find_first_not_of("0123456789abcdef") == std::string::npos))
      << b.git_commit;
  EXPECT_FALSE(b.compiler.empty());
  EXPECT_NE(b.compiler_flags.find("-Wall"), std::string::npos);
  for (const char* lib :
       {"Eigen", "Boost", "MPFR", "GMP", "rapidcheck", "nlohmann_json", "CLI11", "fmt"}) {
    ASSERT_TRUE(b.libraries.count(lib)) << lib;
    EXPECT_FALSE(b.libraries.at(lib).empty()) << lib;
  }
}
