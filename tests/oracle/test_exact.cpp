#include <gtest/gtest.h>

#include "oracle/backends.hpp"
#include "oracle/exact.hpp"

using dpcheck::oracle::Exact;

TEST(Exact, AcceptsStrictDecimals) {
  for (const char* s :
       {"0", "-0", "+1", "0.002", ".5", "5.", "1e-3", "-2.5E+07", "123456789012345678901234567890"})
    EXPECT_TRUE(Exact::parse_decimal(s).has_value()) << s;
}

TEST(Exact, RejectsEverythingElse) {
  for (const char* s : {"", " 1", "1 ", "nan", "NaN", "inf", "-inf", "0x1p-3", "1e", "e5", ".", "-",
                        "1.2.3", "1e+", "1,5", "1e1234567890", "++1", "1f"})
    EXPECT_FALSE(Exact::parse_decimal(s).has_value()) << s;
}

TEST(Exact, DecimalReachesTheOracleWithoutPassingThroughADouble) {
  using R = dpcheck::oracle::MpfrRung<2>;
  const R from_text = Exact::parse_decimal("0.1")->to<R>();
  const R from_double = Exact::from_double(0.1).to<R>();
  // 0.1 is not a double: its double is 0.1000000000000000055511151231257827...
  EXPECT_NE(from_text, from_double);
  EXPECT_EQ(from_text * 10, R(1));
  EXPECT_EQ(from_double, R(0.1));
}

TEST(Exact, DoublesAreKeptExactlyAndPrintedRoundTrip) {
  const Exact e = Exact::from_double(0.1);
  EXPECT_TRUE(e.is_double());
  EXPECT_EQ(e.text(), "0x1.999999999999ap-4");
  EXPECT_THROW(Exact::from_double(std::numeric_limits<double>::infinity()), std::invalid_argument);
}
