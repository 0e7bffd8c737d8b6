// The emulator's fixed vectors (FACTS.md, "The AP-101's arithmetic") and the rules that the
// random model comparison (test_hfp_model.cpp) cannot see by chance: policies, event
// counts, evaluation order and the wobbling precision.
#include <gtest/gtest.h>

#include <cmath>

#include "flight/hfp_eigen.hpp"

namespace {

using dpcheck::flight::AddPolicy;
using dpcheck::flight::ConstantPolicy;
using dpcheck::flight::events;
using dpcheck::flight::hfp32;
using dpcheck::flight::hfp64;
using dpcheck::flight::Policy;
using dpcheck::flight::PolicyScope;

hfp32 w32(std::uint32_t w) { return hfp32::from_bits(w); }
hfp64 w64(std::uint64_t w) { return hfp64::from_bits(w); }

/// Normalized short words from a fixed xorshift stream: the same cases every run.
struct ShortWords {
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  /// Random sign and fraction with characteristic c.
  hfp32 operator()(std::uint32_t c) {
    const auto frac = static_cast<std::uint32_t>(0x100000u + next() % 0xF00000u);
    return w32(static_cast<std::uint32_t>((next() & 1u) << 31) | (c << 24) | frac);
  }
};

TEST(HfpVectors, ConstantsTruncated) {
  EXPECT_EQ(hfp32(1).bits(), 0x41100000u);
  EXPECT_EQ(hfp32("3.14159265358979323846264338327950288").bits(), 0x413243F6u);
  EXPECT_EQ(hfp32("0.1").bits(), 0x40199999u);
  EXPECT_EQ(hfp32("1.41421356237309504880168872420969808").bits(), 0x4116A09Eu);
  // TOL12(STS-1) = cos(0.041 deg/s x 3.2 s), FACTS.md; 36 digits of the oracle's value.
  EXPECT_EQ(hfp32("0.999997378244306374181477265823049585").bits(), 0x40FFFFD4u);
  EXPECT_EQ(hfp64(1).bits(), 0x4110000000000000ull);
  EXPECT_EQ(hfp64("0.1").bits(), 0x401999999999999Aull - 1);  // truncated, not rounded
}

TEST(HfpVectors, ConstantsRounded) {
  PolicyScope round({AddPolicy::guard_digit, ConstantPolicy::round});
  EXPECT_EQ(hfp32("3.14159265358979323846264338327950288").bits(), 0x413243F7u);
  EXPECT_EQ(hfp32("0.1").bits(), 0x4019999Au);
  EXPECT_EQ(hfp64("0.1").bits(), 0x401999999999999Aull);
}

TEST(HfpVectors, GuardDigitAgainstWide) {
  const hfp32 a = w32(0x41100000), b = w32(0x3FFFFFFF);
  EXPECT_EQ((a - b).bits(), 0x40F00001u);
  PolicyScope wide({AddPolicy::wide, ConstantPolicy::truncate});
  EXPECT_EQ((a - b).bits(), 0x40F00000u);
}

TEST(HfpVectors, GuardDigitLong) {
  const hfp64 a = w64(0x4110000000000000), b = w64(0x3FFFFFFFFFFFFFFF);
  EXPECT_EQ((a - b).bits(), 0x40F0000000000001ull);
  PolicyScope wide({AddPolicy::wide, ConstantPolicy::truncate});
  EXPECT_EQ((a - b).bits(), 0x40F0000000000000ull);
}

TEST(HfpVectors, ExactCasesAndCarry) {
  EXPECT_EQ((hfp32(1) + hfp32(1)).bits(), 0x41200000u);
  EXPECT_EQ((w32(0x41FFFFFF) + w32(0x3B100000)).bits(), 0x41FFFFFFu);  // tiny addend lost
  EXPECT_EQ((w32(0x41FFFFFF) + w32(0x3C100000)).bits(),
            0x42100000u);  // carry: (16 - 16^-5) + 16^-5
  EXPECT_EQ((hfp32(3) * hfp32(5)).bits(), hfp32(15).bits());
  EXPECT_EQ((hfp32(1) / hfp32(3)).bits(), 0x40555555u);
  EXPECT_EQ(sqrt_exact_truncated(hfp32(2)).bits(), 0x4116A09Eu);
  EXPECT_EQ(sqrt_exact_truncated(hfp32(16)).bits(), hfp32(4).bits());
  EXPECT_EQ((-hfp32(1)).bits(), 0xC1100000u);
}

TEST(HfpEvents, SignificanceAndUnderflowGiveTrueZeroAndAreCounted) {
  events() = {};
  const hfp32 x = w32(0x40FFFFD4);
  EXPECT_TRUE((x - x).is_zero());
  EXPECT_EQ(events().significance, 1u);
  const hfp32 tiny = w32(0x00100000);  // 16^-65, the smallest normalized value
  EXPECT_TRUE((tiny * tiny).is_zero());
  EXPECT_EQ(events().underflow, 1u);
  EXPECT_THROW(w32(0x7FFFFFFF) * w32(0x7FFFFFFF), dpcheck::flight::ExponentOverflow);
  EXPECT_THROW(hfp32(1) / hfp32(0), dpcheck::flight::DivideByZero);
  EXPECT_THROW(w32(0x40012345), dpcheck::flight::InvalidOperand);  // not normalized
}

TEST(HfpText, HexWordsAndExactDecimals) {
  EXPECT_EQ(hex_word(w32(0x40FFFFD4)), "X'40FFFFD4'");
  EXPECT_EQ(exact_decimal(hfp32(1)), "1");
  EXPECT_EQ(exact_decimal(w32(0x40800000)), "0.5");
  EXPECT_EQ(exact_decimal(w32(0xC0199999)), "-0.099999964237213134765625");
  hfp32 parsed;
  std::string error;
  ASSERT_TRUE(parse_hex_word("X'40FFFFD4'", parsed, error));
  EXPECT_EQ(parsed.bits(), 0x40FFFFD4u);
  EXPECT_FALSE(parse_hex_word("X'40012345'", parsed, error));
  EXPECT_NE(error.find("not normalized"), std::string::npos);
  EXPECT_FALSE(parse_hex_word("X'40FFFFZ4'", parsed, error));
  EXPECT_FALSE(parse_hex_word("40FFFF", parsed, error));
}

// The relative spacing of the short format wobbles between 2^-24 (fraction near 1) and
// 2^-20 (fraction 1/16); long between 2^-56 and 2^-52.
template <class H>
void expect_wobble(int lo_bits, int hi_bits) {
  double smallest = 1, largest = 0;
  for (int k = -3; k <= 3; ++k) {
    for (const char* d : {"1", "1.000001", "8", "15.9999", "0.0625", "0.99999999"}) {
      const H x = H(std::string(d)) * H(std::ldexp(1.0, 4 * k));
      const double rel = static_cast<double>(static_cast<long double>(x.next_up() - x) /
                                             static_cast<long double>(x));
      smallest = std::min(smallest, rel);
      largest = std::max(largest, rel);
    }
  }
  EXPECT_GT(smallest, std::ldexp(1.0, -lo_bits));
  EXPECT_LT(smallest, std::ldexp(1.0, -lo_bits) * 1.0001);
  EXPECT_EQ(largest, std::ldexp(1.0, -hi_bits));
}

TEST(HfpSpacing, Wobbles) {
  expect_wobble<hfp32>(24, 20);
  expect_wobble<hfp64>(56, 52);
}

// Eigen's unrolled redux would compute a0 + (a1 + a2); the flight order is (a0 + a1) + a2.
// Sums and matrix-vector products (MV6S3): short products, short adds, left to right.
TEST(HfpEigen, SumsAndMatrixProductsAddShortLeftToRight) {
  const Eigen::Matrix<hfp32, 3, 1> a(w32(0x41100000), w32(0x3FFFFFFF), w32(0x3FFFFFFF));
  const Eigen::Matrix<hfp32, 3, 1> one(hfp32(1), hfp32(1), hfp32(1));
  const hfp32 left = (a(0) + a(1)) + a(2);
  const hfp32 right = a(0) + (a(1) + a(2));
  ASSERT_NE(left.bits(), right.bits()) << "the vector does not distinguish the orders";
  EXPECT_EQ(a.sum().bits(), left.bits());
  // The rows hold the order-sensitive terms in different columns (a(1) = a(2)): row 0 folds
  // to `left`, row 2 to `right`, and x (which weights column 1) tells m x from its transpose.
  Eigen::Matrix<hfp32, 3, 3> m;
  m << a(0), a(1), a(2), a(1), a(0), hfp32(0), a(1), a(2), a(0);
  auto fold = [&](int i, const Eigen::Matrix<hfp32, 3, 1>& v) {
    return (m(i, 0) * v(0) + m(i, 1) * v(1)) + m(i, 2) * v(2);
  };
  Eigen::Matrix<hfp32, 3, 1> y = m * one;
  EXPECT_EQ(y(0).bits(), left.bits());
  EXPECT_EQ(y(2).bits(), right.bits());
  const Eigen::Matrix<hfp32, 3, 1> x(hfp32(1), w32(0x41200000), hfp32(1));
  y = m * x;
  const Eigen::Matrix<hfp32, 3, 1> yt = m.transpose() * x;
  ASSERT_NE(y, yt) << "x does not tell m x from its transpose";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(y(i).bits(), fold(i, x).bits()) << "row " << i;
  // Random rows of mixed magnitudes, where any other order of a row's fold differs from
  // the left-to-right one in some case.
  ShortWords word;
  int differ = 0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::Matrix<hfp32, 3, 3> r;
    Eigen::Matrix<hfp32, 3, 1> v;
    for (int i = 0; i < 9; ++i) r(i) = word(62 + static_cast<std::uint32_t>(word.next() % 5));
    for (int i = 0; i < 3; ++i) v(i) = word(64 + static_cast<std::uint32_t>(word.next() % 2));
    const Eigen::Matrix<hfp32, 3, 1> p = r * v;
    for (int i = 0; i < 3; ++i) {
      const hfp32 a0 = r(i, 0) * v(0), a1 = r(i, 1) * v(1), a2 = r(i, 2) * v(2);
      ASSERT_EQ(p(i).bits(), ((a0 + a1) + a2).bits()) << "case " << k << " row " << i;
      differ += ((a0 + a2) + a1).bits() != p(i).bits() && (a0 + (a1 + a2)).bits() != p(i).bits();
    }
  }
  EXPECT_GT(differ, 100) << "the random rows do not tell the orders apart";
  // In place: the rows read the vector before any is stored.
  Eigen::Matrix<hfp32, 3, 1> z = x;
  z = m * z;
  EXPECT_EQ(z, y);
  z += m * x;
  EXPECT_EQ(z(2).bits(), (y(2) + fold(2, x)).bits());
}

// exact_product is the dot product's ME: it must equal the long multiply of the operands
// in long registers bit for bit, across the characteristic range where the long multiply
// overflows (thrown) or underflows (a counted zero).
TEST(HfpEigen, ExactProductIsTheLongMultiply) {
  ShortWords word;
  using dpcheck::flight::exact_product;
  using dpcheck::flight::to_long;
  int compared = 0;
  for (std::uint32_t ca : {0u, 1u, 31u, 32u, 33u, 64u, 65u, 96u, 126u, 127u})
    for (std::uint32_t cb : {0u, 1u, 31u, 32u, 33u, 64u, 65u, 96u, 126u, 127u})
      for (int k = 0; k < 200; ++k) {
        const hfp32 a = word(ca), b = word(cb);
        const auto before = events().underflow;
        bool threw_long = false, threw_exact = false;
        hfp64 want, got;
        try {
          want = to_long(a) * to_long(b);
        } catch (const dpcheck::flight::ExponentOverflow&) {
          threw_long = true;
        }
        const auto long_underflows = events().underflow - before;
        try {
          got = exact_product(a, b);
        } catch (const dpcheck::flight::ExponentOverflow&) {
          threw_exact = true;
        }
        ASSERT_EQ(threw_exact, threw_long)
            << dpcheck::flight::hex_word(a) << " " << dpcheck::flight::hex_word(b);
        ASSERT_EQ(got.bits(), want.bits())
            << dpcheck::flight::hex_word(a) << " " << dpcheck::flight::hex_word(b);
        ASSERT_EQ(events().underflow - before, 2 * long_underflows);
        ++compared;
      }
  EXPECT_TRUE(exact_product(hfp32(0), hfp32(3)).is_zero());
  EXPECT_TRUE(exact_product(hfp32(3), hfp32(0)).is_zero());
  EXPECT_EQ(compared, 20000);
}

// Dot products (VV6S3): exact products summed in long, left to right, stored short. With
// 1 + 16^-14 - 1 the long sum loses the middle term when taken left to right (the result is
// a true zero), and keeps it in Eigen's default order a0 + (a1 + a2).
TEST(HfpEigen, DotProductSumsLongLeftToRight) {
  const Eigen::Matrix<hfp32, 3, 1> a(hfp32(1), w32(0x33100000), hfp32(-1));
  const Eigen::Matrix<hfp32, 3, 1> one(hfp32(1), hfp32(1), hfp32(1));
  using dpcheck::flight::to_long;
  using dpcheck::flight::to_short;
  const hfp32 right = to_short(to_long(a(0)) + (to_long(a(1)) + to_long(a(2))));
  ASSERT_EQ(right.bits(), 0x33100000u);
  EXPECT_TRUE(a.dot(one).is_zero());
  // Long accumulation differs from short adds: 1 + 0.0FFFFFF + 0.0FFFFFF.
  const Eigen::Matrix<hfp32, 3, 1> b(w32(0x41100000), w32(0x3FFFFFFF), w32(0x3FFFFFFF));
  EXPECT_EQ(b.dot(one).bits(), 0x4111FFFFu);
  EXPECT_EQ(((b(0) + b(1)) + b(2)).bits(), 0x4111FFFEu);
}

}  // namespace
