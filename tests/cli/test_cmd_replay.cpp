// dpcheck replay: a printed counterexample line re-checks exactly.
#include <gtest/gtest.h>

#include "tests/cli/cli_run.hpp"

using dpcheck::cli::testing::run;
using dpcheck::cli::testing::usage_error;

namespace {
// The memo's anomaly as the property suite shrank it: u = v = (1, 0, 0) at delta = 0.002,
// STS-1 TOL12. approx_dp's computed cosine is 1 + delta^2 > 1.
const std::string kFields =
    "delta=0x1.0624dd2f1a9fcp-9 tol12=0x1.ffffa8074a426p-1 u=0x1p+0,0x0p+0,0x0p+0 "
    "v=0x1p+0,0x0p+0,0x0p+0;";
}  // namespace

TEST(CmdReplay, TheAnomalyStillFailsForTheFlightSoftware) {
  const auto r = run({"replay", "P-COS-LE-1 approx_dp double " + kFields});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("fails: ", 0), 0u) << r.out;
}

TEST(CmdReplay, TheFixHoldsOnTheSameInput) {
  const auto r = run({"replay", "P-COS-LE-1 exact_dp double " + kFields});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "holds\n");
}

TEST(CmdReplay, MalformedLinesAreUsageErrors) {
  EXPECT_TRUE(usage_error(run({"replay", "P-COS-LE-1 approx_dp double delta=zz"}), "line"));
  EXPECT_TRUE(usage_error(run({"replay", "P-NOPE approx_dp double " + kFields}), "line"));
  EXPECT_TRUE(usage_error(run({"replay", "P-COS-LE-1 no_such_variant double " + kFields}), "line"));
}

// The same anomaly in the AP-101's long format, written as the hex words a hfp64 replay
// line carries (0.002 and TOL12 truncated into the long format; exact in a double).
TEST(CmdReplay, HexWordLinesReplayInTheFlightFormats) {
  const std::string words =
      "delta=X'3E83126E978D4FE0' tol12=X'40FFFFD403A52130' "
      "u=X'4110000000000000',X'0000000000000000',X'0000000000000000' "
      "v=X'4110000000000000',X'0000000000000000',X'0000000000000000';";
  const auto r = run({"replay", "P-COS-LE-1 approx_dp hfp64 " + words});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("fails: ", 0), 0u) << r.out;
  const auto fix = run({"replay",
                        "P-COS-LE-1 exact_dp hfp32 delta=X'3E83126E' tol12=X'40FFFFD4' "
                        "u=X'41100000',X'00000000',X'00000000' "
                        "v=X'41100000',X'00000000',X'00000000';"});
  EXPECT_EQ(fix.status, 0) << fix.out << fix.err;
}

// The list of accepted scalars names every one the parser accepts (hfp32 and hfp64 were
// missing), and a line cut inside its last number is refused rather than replayed.
TEST(CmdReplay, UnknownScalarListsEveryAcceptedOne) {
  const auto r = run({"replay", "P-COS-LE-1 approx_dp quad " + kFields});
  EXPECT_TRUE(usage_error(r, "accepted: float, double, long-double, mp50, hfp32, hfp64")) << r.err;
}

TEST(CmdReplay, ALineCutInsideItsLastNumberIsRefused) {
  const std::string line = "P-COS-LE-1 approx_dp double " + kFields;
  ASSERT_EQ(run({"replay", line}).status, 1);
  for (std::size_t cut = 1; cut <= 8; ++cut)
    EXPECT_TRUE(usage_error(run({"replay", line.substr(0, line.size() - cut)}), "line"))
        << line.substr(0, line.size() - cut);
}
