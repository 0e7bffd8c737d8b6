// The HAL/S run-time routines (flight/halsrt.hpp) against a second, independent reading:
// SQRT against sqrt_model.hpp (the documented seed formula in exact rationals, the Newton
// passes in the exact operation model), VV9S3, VV10S3 and VX6S3 against the same model's
// operations in the routines' order. >= 10^5 random arguments each under both add policies,
// the directed ones (the F-6 radicand X'41100004', powers of 16, the smallest and largest
// fractions, the first and last fraction of each leading digit, both exponent parities),
// and every short fraction of both parities (which is every positive argument: see
// SqrtExhaustive). The counts against the correctly rounded root are printed, not judged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "flight/halsrt.hpp"
#include "tests/flight/hfp_model.hpp"
#include "tests/flight/sqrt_model.hpp"

namespace {

namespace fl = dpcheck::flight;
using fl::AddPolicy;
using fl::FixedDivide;
using fl::hfp32;
using fl::hfp64;
using fl::PolicyScope;
using fl::Vec3s;
using hfpmodel::Model;
using Word = std::uint64_t;

constexpr std::uint64_t kSeed = 0x48414C5352544C31ull;  // "HALSRTL1"
constexpr int kRandom = 100'000;

std::string hex(Word w) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "X'%08llX'", static_cast<unsigned long long>(w));
  return buf;
}

fl::Policy with_add(AddPolicy a) {
  fl::Policy p;
  p.add = a;
  return p;
}

sqrtmodel::Grid grid_of(FixedDivide d) {
  switch (d) {
    case FixedDivide::floor:
      return sqrtmodel::Grid::floor;
    case FixedDivide::nearest:
      return sqrtmodel::Grid::nearest;
    case FixedDivide::toward_zero:
      break;
  }
  return sqrtmodel::Grid::toward_zero;
}

/// A positive normalized short word: any characteristic, any normalized fraction.
std::uint32_t random_positive(std::mt19937_64& g) {
  const auto c = static_cast<std::uint32_t>(g() % 128);
  const auto f = static_cast<std::uint32_t>(0x100000u + g() % 0xF00000u);
  return (c << 24) | f;
}

/// The directed radicands.
std::vector<std::uint32_t> directed() {
  std::vector<std::uint32_t> v = {0x41100004u, 0x41100000u, 0x40100000u, 0x42100000u,
                                  0x00100000u, 0x7F100000u, 0x00FFFFFFu, 0x7FFFFFFFu,
                                  0x4116A09Eu, 0x40FFFFD4u, 0x41200000u};
  for (std::uint32_t c : {0x00u, 0x01u, 0x3Fu, 0x40u, 0x41u, 0x42u, 0x7Eu, 0x7Fu})
    for (std::uint32_t d = 1; d < 16; ++d) {
      v.push_back((c << 24) | (d << 20));             // first fraction of leading digit d
      v.push_back((c << 24) | (d << 20) | 0xFFFFFu);  // last
      v.push_back((c << 24) | (d << 20) | 1u);
    }
  return v;
}

void expect_model(Model& model, std::uint32_t w, AddPolicy add, FixedDivide d, int& mismatches) {
  const fl::SqrtSteps e = fl::sqrt_steps(hfp32::from_bits(w), d);
  const sqrtmodel::Steps m =
      sqrtmodel::sqrt_steps(model, w, add == AddPolicy::guard_digit, grid_of(d));
  if (m.ok && e.seed == m.seed && e.y1 == m.y1 && e.q == m.q && e.result == m.result) return;
  if (++mismatches <= 10)
    ADD_FAILURE() << "SQRT " << hex(w) << " add " << fl::name(add) << " divide " << fl::name(d)
                  << ": emulator seed " << hex(e.seed) << " y1 " << hex(e.y1) << " q " << hex(e.q)
                  << " result " << hex(e.result) << "; model seed " << hex(m.seed) << " y1 "
                  << hex(m.y1) << " q " << hex(m.q) << " result " << hex(m.result)
                  << (m.ok ? "" : " (model step failed)");
}

TEST(HalSqrt, F6Radicand) {
  // FACTS, "The AP-101's arithmetic": X'41100004' has the exact root truncated X'41100001'
  // and the routine's result X'41100002'.
  const hfp32 x = hfp32::from_bits(0x41100004u);
  EXPECT_EQ(fl::sqrt_as_coded(x).bits(), 0x41100002u);
  EXPECT_EQ(fl::sqrt_exact_truncated(x).bits(), 0x41100001u);
  EXPECT_EQ(fl::sqrt(x).bits(), 0x41100002u);  // the default SqrtModel
  fl::Policy ideal;
  ideal.sqrt = fl::SqrtModel::exact_truncated;
  const PolicyScope scope(ideal);
  EXPECT_EQ(fl::sqrt(x).bits(), 0x41100001u);
}

TEST(HalSqrt, ZeroAndNegative) {
  EXPECT_TRUE(fl::sqrt_as_coded(hfp32()).is_zero());
  EXPECT_THROW(fl::sqrt_as_coded(hfp32(-4)), fl::InvalidOperand);
}

TEST(HalSqrt, AgreesWithIndependentReading) {
  Model model(6);
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    std::mt19937_64 g(kSeed + static_cast<unsigned>(add));
    int mismatches = 0;
    for (const std::uint32_t w : directed())
      expect_model(model, w, add, FixedDivide::toward_zero, mismatches);
    for (int i = 0; i < kRandom; ++i)
      expect_model(model, random_positive(g), add, FixedDivide::toward_zero, mismatches);
    EXPECT_EQ(mismatches, 0) << fl::name(add);
  }
}

TEST(HalSqrt, OtherDivideReadingsAgreeWithIndependentReading) {
  Model model(6);
  std::mt19937_64 g(kSeed + 7);
  for (const FixedDivide d : {FixedDivide::floor, FixedDivide::nearest}) {
    int mismatches = 0;
    for (const std::uint32_t w : directed())
      expect_model(model, w, AddPolicy::guard_digit, d, mismatches);
    for (int i = 0; i < kRandom / 4; ++i)
      expect_model(model, random_positive(g), AddPolicy::guard_digit, d, mismatches);
    EXPECT_EQ(mismatches, 0) << fl::name(d);
  }
}

/// floor(sqrt(n)) for n < 2^53, in integers (no code shared with the emulator's root).
std::uint64_t floor_root(std::uint64_t n) {
  std::uint64_t r = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(n)));
  while (r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return r;
}

// Every positive argument, up to scaling: x and 16^2 x take the same steps on the same
// fractions (each operation is homogeneous in powers of 16, and no intermediate of SQRT
// underflows or overflows for any characteristic), so the characteristics X'40' (Q = 0) and
// X'41' (Q = 1) with all 15 * 2^20 normalized fractions cover all of them.
// The alternative readings (RT-DR's divide, the wide add) are compared on every 16th
// fraction, or on all of them with DPCHECK_HALSRT_EXHAUSTIVE=1 (about four times the time).
TEST(HalSqrt, Exhaustive) {
  const char* env = std::getenv("DPCHECK_HALSRT_EXHAUSTIVE");
  const std::uint32_t alt_stride = env && std::string(env) == "1" ? 1 : 16;
  long total = 0, rounded = 0, truncated = 0, other = 0, above = 0;
  long alt_total = 0, dr_floor = 0, dr_nearest = 0, wide = 0, alt_other = 0;
  for (std::uint32_t c : {0x40u, 0x41u}) {
    for (std::uint32_t f = 0x100000u; f <= 0xFFFFFFu; ++f) {
      const std::uint32_t w = (c << 24) | f;
      const hfp32 x = hfp32::raw(w);
      const std::uint32_t r = fl::sqrt_as_coded(x, FixedDivide::toward_zero).bits();
      // The exact root's digits at its characteristic (c itself): c = X'40': x = f 2^-24,
      // root in [1/4, 1), digits sqrt(f 2^24); c = X'41': x = f 2^-20, root in [1, 4),
      // fraction in [1/16, 1/4), digits sqrt(f 2^20).
      const std::uint64_t n = std::uint64_t(f) << (c == 0x40u ? 24 : 20);
      const std::uint64_t t = floor_root(n);
      const std::uint64_t rn = 4 * n >= (2 * t + 1) * (2 * t + 1) ? t + 1 : t;
      const std::uint32_t char_root = c;  // the root's characteristic (sqrt(M) in [1/4, 1))
      const auto word_of = [&](std::uint64_t digits) {
        return digits == 0x1000000u ? ((char_root + 1) << 24) | 0x100000u
                                    : (char_root << 24) | static_cast<std::uint32_t>(digits);
      };
      ++total;
      if (r == word_of(rn)) ++rounded;
      if (r == word_of(t)) ++truncated;
      if (r != word_of(t) && r != word_of(t + 1)) ++other;
      if (r == word_of(t + 1)) ++above;
      if (f % alt_stride != 0) continue;
      ++alt_total;
      const std::uint32_t rf = fl::sqrt_as_coded(x, FixedDivide::floor).bits();
      const std::uint32_t rr = fl::sqrt_as_coded(x, FixedDivide::nearest).bits();
      dr_floor += rf != r ? 1 : 0;
      dr_nearest += rr != r ? 1 : 0;
      for (const std::uint32_t a : {rf, rr})
        alt_other += a != word_of(t) && a != word_of(t + 1) ? 1 : 0;
      const PolicyScope scope(with_add(AddPolicy::wide));
      wide += fl::sqrt_as_coded(x, FixedDivide::toward_zero).bits() != r ? 1 : 0;
    }
  }
  std::printf(
      "SQRT as coded over all %ld short fractions of both parities: %ld correctly rounded, "
      "%ld differ from the correctly rounded root; %ld equal the exact root truncated, %ld its "
      "successor, %ld neither. Of %ld of them, with the fixed-point divide read as floor "
      "%ld results differ, read as nearest %ld; with the wide add instead of the guard digit "
      "%ld.\n",
      total, rounded, total - rounded, truncated, above, other, alt_total, dr_floor, dr_nearest,
      wide);
  // Derived: the routine's result is within one unit of the exact root, which every error
  // budget in properties/ assumes of a short root (|error| < one unit of the last digit).
  EXPECT_EQ(other, 0);
  EXPECT_EQ(alt_other, 0);  // so a different divide reading moves a result by one unit
  EXPECT_EQ(total, 2L * 15 * (1L << 20));
}

// ---- The vector routines -------------------------------------------------------------

hfp32 random_component(std::mt19937_64& g) {
  if (g() % 16 == 0) return hfp32();
  const auto c = static_cast<std::uint32_t>(0x3E + g() % 4);
  const auto f = static_cast<std::uint32_t>(0x100000u + g() % 0xF00000u);
  return hfp32::from_bits(((g() & 1) ? 0x80000000u : 0u) | (c << 24) | f);
}

Vec3s random_vector(std::mt19937_64& g) {
  Vec3s v;
  do {
    v << random_component(g), random_component(g), random_component(g);
  } while (v(0).is_zero() && v(1).is_zero() && v(2).is_zero());
  return v;
}

/// The independent reading's pieces: long exact squares and products, the short model.
struct Reading {
  Model s{6}, l{14};
  bool guard;
  explicit Reading(bool g) : guard(g) {}
  Word to_long(Word w) { return w << 32; }
  Word root(Word w) {
    return sqrtmodel::sqrt_steps(s, static_cast<std::uint32_t>(w), guard,
                                 sqrtmodel::Grid::toward_zero)
        .result;
  }
};

TEST(HalVectors, Vv10s3UnitAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 11 + static_cast<unsigned>(add));
    int bad = 0;
    for (int i = 0; i < kRandom; ++i) {
      const Vec3s v = random_vector(g);
      const Vec3s u = fl::vv10s3_unit(v);
      // F0 = 0; for z, y, x: F0 = F0 + exact square (long add); the short part; SQRT; DER.
      Word acc = 0;
      for (int k = 2; k >= 0; --k) {
        const Word sq = m.l.multiply(m.to_long(v(k).bits()), m.to_long(v(k).bits())).word;
        acc = acc == 0 ? sq : m.l.add(acc, sq, false, m.guard).word;
      }
      const Word mag = m.root(m.s.convert(m.l, acc).word);
      for (int k = 0; k < 3; ++k) {
        const Word want = m.s.divide(v(k).bits(), mag).word;
        if (u(k).bits() != want && ++bad <= 5)
          ADD_FAILURE() << "VV10S3 (" << hex(v(0).bits()) << ", " << hex(v(1).bits()) << ", "
                        << hex(v(2).bits()) << ") element " << k << ": " << hex(u(k).bits())
                        << " against " << hex(want);
      }
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
}

TEST(HalVectors, Vv9s3AbvalAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 13 + static_cast<unsigned>(add));
    int bad = 0;
    for (int i = 0; i < kRandom; ++i) {
      const Vec3s v = random_vector(g);
      Word acc = 0;
      for (int k = 0; k < 3; ++k) {
        const Word sq = m.s.multiply(v(k).bits(), v(k).bits()).word;
        acc = acc == 0 ? sq : (sq == 0 ? acc : m.s.add(acc, sq, false, m.guard).word);
      }
      const Word want = m.root(acc);
      const Word got = fl::vv9s3_abval(v).bits();
      if (got != want && ++bad <= 5)
        ADD_FAILURE() << "VV9S3 (" << hex(v(0).bits()) << ", " << hex(v(1).bits()) << ", "
                      << hex(v(2).bits()) << "): " << hex(got) << " against " << hex(want);
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
}

TEST(HalVectors, Vx6s3CrossAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 17 + static_cast<unsigned>(add));
    int bad = 0;
    const int pick[3][4] = {{1, 2, 2, 1}, {2, 0, 0, 2}, {0, 1, 1, 0}};
    for (int i = 0; i < kRandom; ++i) {
      const Vec3s u = random_vector(g), v = random_vector(g);
      const Vec3s c = fl::vx6s3_cross(u, v);
      for (int k = 0; k < 3; ++k) {
        const Word a =
            m.l.multiply(m.to_long(u(pick[k][0]).bits()), m.to_long(v(pick[k][1]).bits())).word;
        const Word b =
            m.l.multiply(m.to_long(u(pick[k][2]).bits()), m.to_long(v(pick[k][3]).bits())).word;
        Word d;
        if (b == 0)
          d = a;
        else if (a == 0)
          d = b ^ (Word(1) << 63);
        else
          d = m.l.add(a, b, true, m.guard).word;
        const Word want = m.s.convert(m.l, d).word;
        if (c(k).bits() != want && ++bad <= 5)
          ADD_FAILURE() << "VX6S3 element " << k << ": " << hex(c(k).bits()) << " against "
                        << hex(want);
      }
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
}

// ---- The selections ------------------------------------------------------------------

TEST(HalSelection, IdealizedFormsAreNamedAlternatives) {
  std::mt19937_64 g(kSeed + 23);
  int unit_differs = 0, cross_differs = 0, root_differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3s v = random_vector(g), w = random_vector(g);
    const Vec3s coded = fl::hal_unit(v);
    EXPECT_EQ(coded, fl::vv10s3_unit(v));
    EXPECT_EQ(fl::hal_cross(v, w), fl::vx6s3_cross(v, w));
    fl::Policy ideal;
    ideal.unit = fl::UnitModel::vv6_dot;
    ideal.cross = fl::CrossModel::short_ops;
    ideal.sqrt = fl::SqrtModel::exact_truncated;
    const PolicyScope scope(ideal);
    const Vec3s idealized = fl::hal_unit(v);
    EXPECT_EQ(idealized, Vec3s(v / fl::sqrt_exact_truncated(v.dot(v))));
    EXPECT_EQ(fl::hal_cross(v, w), Vec3s(v.cross(w)));
    unit_differs += idealized != coded ? 1 : 0;
    cross_differs += fl::hal_cross(v, w) != fl::vx6s3_cross(v, w) ? 1 : 0;
    root_differs += fl::sqrt(v(0) * v(0)).bits() != fl::sqrt_as_coded(v(0) * v(0)).bits();
  }
  // The alternatives are different arithmetic, not aliases.
  EXPECT_GT(unit_differs, 0);
  EXPECT_GT(cross_differs, 0);
  EXPECT_GT(root_differs, 0);
}

TEST(HalSelection, AssumptionsHaveUniqueIds) {
  std::set<std::string> ids;
  for (const auto& a : fl::runtime_assumptions()) {
    EXPECT_FALSE(a.what.empty());
    EXPECT_FALSE(a.source.empty());
    EXPECT_FALSE(a.alternatives.empty());
    EXPECT_TRUE(ids.insert(a.id).second) << a.id;
  }
  EXPECT_TRUE(ids.count("RT-SQRT") && ids.count("RT-DR") && ids.count("RT-UNIT"));
}

}  // namespace
