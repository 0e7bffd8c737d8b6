#include <gtest/gtest.h>

#include "oracle/backends.hpp"
#include "oracle/oracle.hpp"

namespace do_ = dpcheck::oracle;

namespace {

do_::Exact pair_dec(const char* s) { return *do_::Exact::parse_decimal(s); }

do_::PairQuery query(std::array<const char*, 3> u, std::array<const char*, 3> v) {
  return do_::PairQuery{pair_dec("0.002"),
                        do_::Tolerance{std::nullopt, pair_dec("0.041")},
                        pair_dec("3.2"),
                        {pair_dec(u[0]), pair_dec(u[1]), pair_dec(u[2])},
                        {pair_dec(v[0]), pair_dec(v[1]), pair_dec(v[2])},
                        30};
}

}  // namespace

TEST(OraclePair, RightAngleIsHalfPi) {
  const auto a = do_::pair(query({"1", "0", "0"}, {"0", "1", "0"}));
  ASSERT_TRUE(a.true_angle_rad.certified);
  EXPECT_EQ(a.true_angle_rad.decimal, "1.57079632679489661923132169164e+00");
  ASSERT_TRUE(a.accepted.has_value());
  EXPECT_FALSE(*a.accepted);
}

TEST(OraclePair, ParallelVectorsOfAnyLengthHaveZeroAngle) {
  const auto a = do_::pair(query({"1", "0", "0"}, {"2.5", "0", "0"}));
  EXPECT_TRUE(a.true_angle_rad.certified);
  EXPECT_EQ(a.true_angle_rad.value, 0.0);
  EXPECT_TRUE(a.accepted.value_or(false));
}

TEST(OraclePair, VerdictFollowsTheIdealLimit) {
  // The ideal limit is 0.041 deg/s × 3.2 s = 2.2898e-3 rad. v = (1, t, 0) is at atan t.
  const auto inside = do_::pair(query({"1", "0", "0"}, {"1", "0.00228", "0"}));
  const auto outside = do_::pair(query({"1", "0", "0"}, {"1", "0.00230", "0"}));
  EXPECT_TRUE(inside.accepted.value_or(false));
  EXPECT_FALSE(outside.accepted.value_or(true));
  // rate = atan(0.00228)/3.2 s in deg/s, recomputed here.
  using R = do_::MpfrRung<1>;
  const R rate = atan(R("0.00228")) / R("3.2") * 180 / boost::math::constants::pi<R>();
  EXPECT_NEAR(inside.true_rate_deg_s.value, rate.convert_to<double>(), 1e-17);
}

TEST(OraclePair, ZeroVectorIsRejected) {
  EXPECT_THROW(do_::pair(query({"0", "0", "0"}, {"1", "0", "0"})), std::invalid_argument);
  EXPECT_THROW(do_::pair(query({"1", "0", "0"}, {"0", "0.0", "-0"})), std::invalid_argument);
}
