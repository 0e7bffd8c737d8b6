// The memo's numbers (JSC-16238 eqs. (1)-(5), STS-1 case) from the certified oracle,
// against FACTS.md's independent 50-digit values and the memo's printed figures.
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstdlib>

#include "properties/lambda_window.hpp"
#include "tests/memo/sts1_point.hpp"

using dpcheck::properties::half_unit_last_place;
using memo_test::Mp;
using memo_test::sts1;

namespace {

/// Certified to at least 30 digits, the project's floor for a reported oracle value.
void expect_certified(const dpcheck::oracle::Certified& c, const char* what) {
  EXPECT_TRUE(c.certified) << what << ": " << c.note;
  EXPECT_GE(c.certified_digits, 30) << what;
}

/// |oracle − quoted| within half a unit in the last quoted place (the quoted value is the
/// truth rounded), widened by the oracle's own certified error, one unit in its last
/// certified digit.
void expect_quoted(const Mp& got, int certified_digits, const std::string& quoted,
                   const char* what) {
  const Mp tol = half_unit_last_place(quoted) + abs(got) * pow(Mp(10), Mp(1 - certified_digits));
  EXPECT_LE(abs(got - Mp(quoted)), tol)
      << what << ": oracle " << got.str(20) << ", quoted " << quoted;
}

Mp arcsec(const Mp& rad) { return rad * 648000 / boost::math::constants::pi<Mp>(); }

}  // namespace

TEST(MemoReproduction, OracleValuesAreCertified) {
  const auto& a = sts1();
  expect_certified(a.tol12, "TOL12");
  expect_certified(a.eps_direction_max_rad, "eq. (1)");
  expect_certified(a.eps_los_max_rad, "eq. (3)");
  expect_certified(a.lambda_ideal_deg_s, "eq. (4)");
  expect_certified(a.lambda_approx_deg_s, "eq. (5)");
  expect_certified(a.degradation, "degradation");
}

TEST(MemoReproduction, OracleMatchesFactsDigits) {
  const auto& a = sts1();
  auto val = [](const dpcheck::oracle::Certified& c) { return Mp(c.decimal); };
  expect_quoted(val(a.tol12), a.tol12.certified_digits, "0.999997378244306", "TOL12");
  expect_quoted(val(a.lambda_approx_deg_s), a.lambda_approx_deg_s.certified_digits, "0.0651589",
                "eq. (5) lambda");
  expect_quoted(val(a.degradation), a.degradation.certified_digits, "0.58924", "degradation");
  expect_quoted(val(a.eps_los_max_rad), a.eps_los_max_rad.certified_digits, "2.82842241071e-3",
                "eq. (3) rad");
  expect_quoted(arcsec(val(a.eps_los_max_rad)), a.eps_los_max_rad.certified_digits, "583.404",
                "eq. (3) arcsec");
  expect_quoted(val(a.eps_direction_max_rad), a.eps_direction_max_rad.certified_digits,
                "2.66666026668e-9", "eq. (1) rad");
  expect_quoted(arcsec(val(a.eps_direction_max_rad)), a.eps_direction_max_rad.certified_digits,
                "5.50038e-4", "eq. (1) arcsec");
  // λ_ideal is the input TOL12 was built from (eq. (4) inverted): it must come back.
  expect_quoted(val(a.lambda_ideal_deg_s), a.lambda_ideal_deg_s.certified_digits, "0.041",
                "eq. (4) lambda_ideal");
}

TEST(MemoReproduction, MemoPrintedFiguresAreTheOracleRounded) {
  // The memo prints λ = 0.065 deg/s and "59% greater": two significant digits each, so
  // the truth must be within half a unit of the last printed digit.
  const auto& a = sts1();
  expect_quoted(Mp(a.lambda_approx_deg_s.decimal), a.lambda_approx_deg_s.certified_digits, "0.065",
                "memo lambda");
  expect_quoted(Mp(a.degradation.decimal) * 100, a.degradation.certified_digits, "59",
                "memo degradation %");
  // The worst case depends on δ² only: the negative IMU misalignment gives the same λ.
  EXPECT_EQ(sts1('-').lambda_approx_deg_s.decimal, a.lambda_approx_deg_s.decimal);
}

TEST(MemoReproduction, NaiveDoubleEq1CollapsesToZero) {
  // Eq. (1) as printed, in double: cos ε ≈ 1 − ε²/2 = 1 − 3.6e-18, far below the spacing
  // of doubles under 1 (1.1e-16), so the quotient rounds to 1 and acos returns 0: the
  // memo's "insignificant" error is not even representable this way. strtod keeps δ a
  // run-time value so the compiler cannot fold the expression with its own arithmetic.
  const double d = std::strtod(memo_test::kDelta.c_str(), nullptr);
  const double naive = std::acos((std::cos(d) + d * std::sin(d)) / std::sqrt(1.0 + d * d));
  EXPECT_EQ(naive, 0.0);
  const auto& eq1 = sts1().eps_direction_max_rad;
  expect_certified(eq1, "eq. (1)");
  EXPECT_GT(eq1.value, 0.0);
  expect_quoted(Mp(eq1.decimal), eq1.certified_digits, "2.66666026668e-9", "eq. (1) rad");
}
