// Counterexamples a person can read: each value in decimal beside its hex form.
#include <gtest/gtest.h>

#include "reports/case_text.hpp"
#include "reports/number_format.hpp"

namespace dpcheck::reports {
namespace {

TEST(ExactDecimal, BinaryFractionsHaveFiniteDecimals) {
  EXPECT_EQ(exact_decimal(0, 5), "0");
  EXPECT_EQ(exact_decimal(3, 0), "3");
  EXPECT_EQ(exact_decimal(1, -9), "0.001953125");
  EXPECT_EQ(exact_decimal(5, -1, true), "-2.5");
  EXPECT_EQ(exact_decimal(1, 80), "1208925819614629174706176");
  // 2^-1074, the smallest double: 751 significant digits, 1074 places.
  const std::string tiny = exact_decimal(1, -1074);
  EXPECT_EQ(tiny.size(), 2u + 1074u);
  EXPECT_EQ(tiny.substr(0, 8), "0.000000");
  EXPECT_EQ(tiny.substr(tiny.size() - 6), "265625");  // 5^1074 mod 10^6
}

TEST(CaseDecimal, DoublesToSeventeenDigitsAndHexWordsExactly) {
  EXPECT_EQ(case_decimal("delta=0x1.0624dd2f1a9fcp-9 tol12=0x1.ffffa8074a426p-1 "
                         "u=0x1p+0,0x0p+0,-0x1.8p-1 v=0x1p+0,0x0p+0,0x0p+0"),
            "delta=0.002 tol12=0.99999737824430635 u=1, 0, -0.75 v=1, 0, 0");
  // X'41100000': +, exponent 65 - 64 = 1, fraction 0x100000 / 16^6 = 1/16: 16 × 1/16 = 1.
  // X'C0800000': −, exponent 0, fraction 1/2. X'3E83126E978D4FE0' is hfp64's 0.002.
  EXPECT_EQ(case_decimal("delta=X'3E83126E978D4FE0' tol12=X'41100000' u=X'C0800000',X'00000000',"
                         "X'41100000' v=0x1p+0,0x0p+0,0x0p+0"),
            "delta=0.00200000000000000004163336342344337026588618755340576171875 tol12=1 "
            "u=-0.5, 0, 1 v=1, 0, 0");
}

TEST(CaseDecimal, WithinTextEachCaseGetsItsDecimalForm) {
  const doc::Rich r = with_case_decimals(
      "counterexample: delta=0x1p-9 tol12=0x1p-1 u=0x1p+0,0x0p+0,0x0p+0 v=0x0p+0,0x1p+0,0x0p+0. "
      "The end.");
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r[0].text, "counterexample: ");
  EXPECT_EQ(r[1].kind, doc::Span::Kind::code);
  EXPECT_EQ(r[1].text, "delta=0x1p-9 tol12=0x1p-1 u=0x1p+0,0x0p+0,0x0p+0 v=0x0p+0,0x1p+0,0x0p+0");
  EXPECT_EQ(r[3].text, "delta=0.001953125 tol12=0.5 u=1, 0, 0 v=0, 1, 0");
  EXPECT_EQ(r[5].text, ". The end.");
  // Text without a case comes back whole.
  const doc::Rich plain = with_case_decimals("delta=0.002 rad is the memo's point");
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].text, "delta=0.002 rad is the memo's point");
}

}  // namespace
}  // namespace dpcheck::reports
