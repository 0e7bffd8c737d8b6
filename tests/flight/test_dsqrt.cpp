// The HAL/S run-time long routines (flight/halsrt.hpp: DSQRT, VV9D3, VV10D3, VX6D3) against a
// second, independent reading: DSQRT against dsqrt_model.hpp (the quadratic seed in exact
// rationals, the Newton steps in the exact operation model), the vector routines against the
// same model's operations in the routines' order. >= 10^5 random arguments each under both add
// policies, and the directed ones: powers of 16, the smallest and largest fractions, both
// exponent parities, either side of the coefficients' 0.25 split, radicands near 1 (the F-6
// kind). DSQRT's distance from the exact root truncated is printed and held to the listing's
// own claim ("31 BITS ACCURACY"); known-bad readings (no mask, a coefficient one unit off)
// must fail the comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "flight/halsrt.hpp"
#include "tests/flight/dsqrt_model.hpp"
#include "tests/flight/hfp_model.hpp"

// A named namespace around the anonymous one: the unity build puts this file beside
// test_halsrt.cpp, whose helpers have the same names.
namespace dsqrt_test {
namespace {

namespace fl = dpcheck::flight;
using fl::AddPolicy;
using fl::hfp32;
using fl::hfp64;
using fl::PolicyScope;
using fl::Vec3d;
using hfpmodel::Model;
using Word = std::uint64_t;

constexpr std::uint64_t kSeed = 0x4453515254443331ull;  // "DSQRTD31"
constexpr int kRandom = 100'000;

std::string hex(Word w) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "X'%016llX'", static_cast<unsigned long long>(w));
  return buf;
}

fl::Policy with_add(AddPolicy a) {
  fl::Policy p;
  p.add = a;
  return p;
}

/// A positive normalized long word: any characteristic, any normalized 56-bit fraction.
Word random_positive(std::mt19937_64& g) {
  const Word c = g() % 128;
  const Word f = (Word(1) << 52) + g() % (Word(15) << 52);
  return (c << 56) | f;
}

/// The directed radicands.
std::vector<Word> directed() {
  std::vector<Word> v = {0x4110000400000000u, 0x4110000000000001u, 0x40FFFFFFFFFFFFFFu,
                         0x4110000000000000u, 0x40FFFFD400000000u, 0x4116A09E667F3BCCu,
                         0x0010000000000000u, 0x7F10000000000000u, 0x00FFFFFFFFFFFFFFu,
                         0x7FFFFFFFFFFFFFFFu, 0x4040000000000000u, 0x403FFFFFFFFFFFFFu,
                         0x4140000000000000u, 0x413FFFFFFFFFFFFFu, 0x40400000FFFFFFFFu};
  // Powers of 16 and the first and last fraction of each leading digit, both parities.
  for (Word c : {0x00u, 0x01u, 0x3Fu, 0x40u, 0x41u, 0x42u, 0x7Eu, 0x7Fu})
    for (Word d = 1; d < 16; ++d) {
      v.push_back((c << 56) | (d << 52));
      v.push_back((c << 56) | (d << 52) | ((Word(1) << 52) - 1));
      v.push_back((c << 56) | (d << 52) | 1u);
    }
  // Either side of the 0.25 split (the short part's fraction X'400000'), both parities.
  for (Word c : {0x40u, 0x41u})
    for (Word f : {0x3FFFFFFFFFFFFFu, 0x3FFFFF00000000u, 0x40000000000000u, 0x40000100000000u})
      v.push_back((c << 56) | f);
  // Near 1: the short F-6 radicand X'41100004' and its neighbours, with low digits.
  for (Word k = 0; k < 16; ++k) {
    v.push_back(0x4110000000000000u | (k << 32));
    v.push_back(0x4110000000000000u | (k << 32) | 0xFFFFFFFFu);
    v.push_back(0x40FFFFFF00000000u - (k << 32));
  }
  return v;
}

dsqrtmodel::Options options(AddPolicy add, fl::DsqrtReading r = {}) {
  dsqrtmodel::Options o;
  o.guard_digit = add == AddPolicy::guard_digit;
  o.mr_full_word = r.mr == fl::FixedMultiply::full_word;
  o.long_square = r.square == fl::SquareProduct::long_pair;
  return o;
}

/// One argument through the emulator and the independent reading; a failure message if
/// they differ anywhere.
bool agrees(Model& s, Model& l, Word w, const dsqrtmodel::Options& o, fl::DsqrtReading r,
            int& mismatches) {
  const dsqrtmodel::Steps m = dsqrtmodel::dsqrt_steps(s, l, w, o);
  fl::DsqrtSteps e;
  try {
    e = fl::dsqrt_steps(hfp64::raw(w), r);
  } catch (const fl::ExponentOverflow&) {
    // X2 X2 overflows for the largest arguments whose X2 reaches 16^32 / 4: the machine's
    // program interrupt, in the emulator and in the reading alike.
    if (m.overflow) return true;
    if (++mismatches <= 10) ADD_FAILURE() << "DSQRT " << hex(w) << ": emulator overflow only";
    return false;
  }
  if (m.ok && e.seed == m.seed && e.x2 == m.x2 && e.residual == m.residual &&
      e.quotient == m.quotient && e.result == m.result)
    return true;
  if (++mismatches <= 10)
    ADD_FAILURE() << "DSQRT " << hex(w) << " mr " << fl::name(r.mr) << " square "
                  << fl::name(r.square) << ": emulator seed " << hex(e.seed) << " X2 " << hex(e.x2)
                  << " residual " << hex(e.residual) << " quotient " << hex(e.quotient)
                  << " result " << hex(e.result) << "; model seed " << hex(m.seed) << " X2 "
                  << hex(m.x2) << " residual " << hex(m.residual) << " quotient " << hex(m.quotient)
                  << " result " << hex(m.result) << (m.ok ? "" : " (model step failed)");
  return false;
}

/// Whether DSQRT's MER overflows for w (under either reading; see agrees()).
bool overflows(Word w) {
  try {
    fl::dsqrt_steps(hfp64::raw(w));
    fl::dsqrt_steps(hfp64::raw(w), {fl::FixedMultiply::halfword, fl::SquareProduct::long_pair});
    fl::dsqrt_steps(hfp64::raw(w), {fl::FixedMultiply::full_word, fl::SquareProduct::short_part});
  } catch (const fl::ExponentOverflow&) {
    return true;
  }
  return false;
}

TEST(HalDsqrt, ZeroAndNegative) {
  EXPECT_TRUE(fl::dsqrt_as_coded(hfp64()).is_zero());
  EXPECT_THROW(fl::dsqrt_as_coded(hfp64(-4)), fl::InvalidOperand);
  EXPECT_THROW(fl::sqrt(hfp64(-4)), fl::InvalidOperand);
}

TEST(HalDsqrt, AgreesWithIndependentReading) {
  Model s(6), l(14);
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    std::mt19937_64 g(kSeed + static_cast<unsigned>(add));
    int mismatches = 0;
    for (const Word w : directed()) agrees(s, l, w, options(add), {}, mismatches);
    for (int i = 0; i < kRandom; ++i)
      agrees(s, l, random_positive(g), options(add), {}, mismatches);
    EXPECT_EQ(mismatches, 0) << fl::name(add);
  }
}

// RT-MR and RT-MER's alternatives, each against the independent reading of the same
// alternative, and how many results they change (printed: the register's numbers).
TEST(HalDsqrt, OtherReadingsAgreeWithIndependentReading) {
  Model s(6), l(14);
  const fl::DsqrtReading readings[] = {
      {fl::FixedMultiply::halfword, fl::SquareProduct::long_pair},
      {fl::FixedMultiply::full_word, fl::SquareProduct::short_part}};
  for (const fl::DsqrtReading r : readings) {
    std::mt19937_64 g(kSeed + 5);
    int mismatches = 0;
    long changed = 0, seeds_changed = 0, total = 0;
    double worst = 0;
    auto one = [&](Word w) {
      if (!agrees(s, l, w, options(AddPolicy::guard_digit, r), r, mismatches)) return;
      if (overflows(w)) return;
      const fl::DsqrtSteps d = fl::dsqrt_steps(hfp64::raw(w));
      const fl::DsqrtSteps a = fl::dsqrt_steps(hfp64::raw(w), r);
      ++total;
      seeds_changed += d.seed != a.seed ? 1 : 0;
      if (d.result != a.result && (w >> 56) >= 0x08) {
        ++changed;
        const double dv = static_cast<double>(hfp64::raw(d.result));
        worst = std::max(worst, std::abs(static_cast<double>(hfp64::raw(a.result)) - dv) / dv);
      }
    };
    for (const Word w : directed()) one(w);
    for (int i = 0; i < kRandom; ++i) one(random_positive(g));
    EXPECT_EQ(mismatches, 0) << fl::name(r.mr) << " " << fl::name(r.square);
    std::printf(
        "DSQRT reading MR %s, MER %s: %ld of %ld seeds differ from the default "
        "reading's, and %ld results at characteristics X'08' and up, by at most 2^%.2f "
        "relative\n",
        std::string(fl::name(r.mr)).c_str(), std::string(fl::name(r.square)).c_str(), seeds_changed,
        total, changed, changed ? std::log2(worst) : -999.0);
  }
}

// The distance from the exact root. DSQRT keeps 24 + 10 fraction bits (the mask), so it cannot
// be the 56-bit root truncated; the listing claims "31 BITS ACCURACY". Held: the relative error
// is below 2^-30 wherever the residual x - X2 X2 does not underflow (characteristics X'08' and
// up: the residual is about x 2^-16 or more, above 16^-65 for x >= 16^-56). Derivation: the
// mask truncates to a multiple of 2^-34 of a fraction >= 1/16, an error below 2^-30 relative
// (31 significant bits when the leading digit is 1); X3's own error, (X2's 2^-16)^2 / 2 plus
// the short quotient's 2^-24 of a correction below 2^-16, is below 2^-39 and keeps the sum
// below 2^-30 except within 2^-39 of it. Below X'08' the residual underflows to a true zero
// and DSQRT returns X2 (about 16 bits): counted and printed. Printed also: how often DSQRT
// equals the exact root truncated, and the error in units of the long last digit.
TEST(HalDsqrt, AccuracyAgainstExactRoot) {
  Model l(14);
  std::mt19937_64 g(kSeed + 9);
  long total = 0, equal_truncated = 0, below = 0, above = 0, overflow = 0, tiny = 0;
  double worst_below = 0, worst_above = 0, worst_relative = 0, worst_tiny = 0;
  auto one = [&](Word w) {
    if (overflows(w)) {
      ++overflow;
      return;
    }
    const Word r = fl::dsqrt_as_coded(hfp64::raw(w)).bits();
    const Word t = fl::sqrt_exact_truncated(hfp64::raw(w)).bits();
    const double err = dsqrtmodel::error_in_last_digits(l, r, w);
    // The root's fraction in units of its last digit, for the relative error.
    const double relative = std::abs(err) / static_cast<double>(r & ((Word(1) << 56) - 1));
    if ((w >> 56) < 0x08) {
      ++tiny;
      worst_tiny = std::max(worst_tiny, relative);
      return;
    }
    ++total;
    equal_truncated += r == t ? 1 : 0;
    if (err < 0) ++below, worst_below = std::min(worst_below, err);
    if (err >= 1) ++above, worst_above = std::max(worst_above, err);
    worst_relative = std::max(worst_relative, relative);
  };
  for (const Word w : directed()) one(w);
  for (int i = 0; i < kRandom; ++i) one(random_positive(g));
  std::printf(
      "DSQRT vs the exact root, characteristics X'08'-X'7F': %ld of %ld equal the "
      "root truncated (%.4f %%); %ld below the exact root (worst %.0f units of the long "
      "last digit), %ld a unit or more above it (worst %.0f); largest relative error "
      "2^%.3f. Characteristics below X'08': %ld, largest relative error 2^%.2f (the "
      "residual underflows). %ld arguments overflow (X2 X2 above 16^63)\n",
      equal_truncated, total, 100.0 * static_cast<double>(equal_truncated) / total, below,
      worst_below, above, worst_above, std::log2(worst_relative), tiny, std::log2(worst_tiny),
      overflow);
  EXPECT_LT(worst_relative, std::ldexp(1.0, -30)) << "the listing's '31 BITS ACCURACY'";
  // The mask leaves 22 bits of the low word zero: few results are the 56-bit root truncated.
  EXPECT_LT(equal_truncated, total / 100);
  EXPECT_GT(tiny, 0);
}

TEST(HalDsqrt, KnownBadReadingsFail) {
  Model s(6), l(14);
  std::mt19937_64 g(kSeed + 13);
  dsqrtmodel::Options no_mask = options(AddPolicy::guard_digit);
  no_mask.mask = false;
  dsqrtmodel::Options bad_a = options(AddPolicy::guard_digit);
  bad_a.a_offset = 64;  // A one unit of 2^-9 off: about the seed's own error
  int seed_or_result_differs = 0, mask_differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const Word w = random_positive(g);
    const fl::DsqrtSteps e = fl::dsqrt_steps(hfp64::raw(w));
    const dsqrtmodel::Steps nm = dsqrtmodel::dsqrt_steps(s, l, w, no_mask);
    const dsqrtmodel::Steps ba = dsqrtmodel::dsqrt_steps(s, l, w, bad_a);
    mask_differs += nm.result != e.result ? 1 : 0;
    seed_or_result_differs += (ba.seed != e.seed || ba.result != e.result) ? 1 : 0;
  }
  // Each bad reading is told apart from the routine on most arguments.
  EXPECT_GT(mask_differs, 1900);
  EXPECT_GT(seed_or_result_differs, 1000);
  std::printf("known-bad readings told apart: no mask %d of 2000, A + 2^-9 %d of 2000\n",
              mask_differs, seed_or_result_differs);
}

TEST(HalDsqrt, PolicySelectsTheLongRoot) {
  const hfp64 x = hfp64::raw(0x4110000400000000u);
  EXPECT_EQ(fl::sqrt(x), fl::dsqrt_as_coded(x));
  fl::Policy ideal;
  ideal.sqrt = fl::SqrtModel::exact_truncated;
  const PolicyScope scope(ideal);
  EXPECT_EQ(fl::sqrt(x), fl::sqrt_exact_truncated(x));
  EXPECT_NE(fl::sqrt_exact_truncated(x), fl::dsqrt_as_coded(x));
}

// ---- The vector routines -------------------------------------------------------------

hfp64 random_component(std::mt19937_64& g) {
  if (g() % 16 == 0) return hfp64();
  const Word c = 0x3E + g() % 4;
  const Word f = (Word(1) << 52) + g() % (Word(15) << 52);
  return hfp64::raw(((g() & 1) ? Word(1) << 63 : 0) | (c << 56) | f);
}

Vec3d random_vector(std::mt19937_64& g) {
  Vec3d v;
  do {
    v << random_component(g), random_component(g), random_component(g);
  } while (v(0).is_zero() && v(1).is_zero() && v(2).is_zero());
  return v;
}

/// The model's |V|: F0 = 0; for z, y, x: F0 = F0 + V(i) V(i) (long product, long add); DSQRT.
struct Reading {
  Model s{6}, l{14};
  bool guard;
  explicit Reading(bool g) : guard(g) {}
  Word add(Word a, Word b, bool subtract) {
    if (b == 0) return a;
    if (a == 0) return subtract ? b ^ (Word(1) << 63) : b;
    return l.add(a, b, subtract, guard).word;
  }
  Word magnitude(const Vec3d& v) {
    Word acc = 0;
    for (int k = 2; k >= 0; --k) acc = add(acc, l.multiply(v(k).bits(), v(k).bits()).word, false);
    dsqrtmodel::Options o;
    o.guard_digit = guard;
    return acc == 0 ? 0 : dsqrtmodel::dsqrt_steps(s, l, acc, o).result;
  }
};

TEST(HalLongVectors, Vv9d3AbvalAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 17 + static_cast<unsigned>(add));
    int bad = 0;
    for (int i = 0; i < kRandom; ++i) {
      const Vec3d v = random_vector(g);
      const Word got = fl::vv9d3_abval(v).bits(), want = m.magnitude(v);
      if (got != want && ++bad <= 5)
        ADD_FAILURE() << "VV9D3 (" << hex(v(0).bits()) << ", " << hex(v(1).bits()) << ", "
                      << hex(v(2).bits()) << "): " << hex(got) << " against " << hex(want);
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
}

TEST(HalLongVectors, Vv10d3UnitAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 19 + static_cast<unsigned>(add));
    int bad = 0;
    for (int i = 0; i < kRandom; ++i) {
      const Vec3d v = random_vector(g);
      const Vec3d u = fl::vv10d3_unit(v);
      // 1 / |V| (long divide), then each component times it (long multiply).
      const Word recip = m.l.divide(0x4110000000000000u, m.magnitude(v)).word;
      for (int k = 0; k < 3; ++k) {
        const Word want = v(k).is_zero() ? 0 : m.l.multiply(v(k).bits(), recip).word;
        if (u(k).bits() != want && ++bad <= 5)
          ADD_FAILURE() << "VV10D3 element " << k << ": " << hex(u(k).bits()) << " against "
                        << hex(want);
      }
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
  EXPECT_THROW(fl::vv10d3_unit(Vec3d::Zero()), fl::DivideByZero);
}

TEST(HalLongVectors, Vx6d3CrossAgreesWithIndependentReading) {
  for (const AddPolicy add : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const PolicyScope scope(with_add(add));
    Reading m(add == AddPolicy::guard_digit);
    std::mt19937_64 g(kSeed + 23 + static_cast<unsigned>(add));
    int bad = 0;
    const int pick[3][4] = {{1, 2, 2, 1}, {2, 0, 0, 2}, {0, 1, 1, 0}};
    for (int i = 0; i < kRandom; ++i) {
      const Vec3d u = random_vector(g), v = random_vector(g);
      const Vec3d c = fl::vx6d3_cross(u, v);
      for (int k = 0; k < 3; ++k) {
        const Word a = m.l.multiply(u(pick[k][0]).bits(), v(pick[k][1]).bits()).word;
        const Word b = m.l.multiply(u(pick[k][2]).bits(), v(pick[k][3]).bits()).word;
        const Word want = m.add(a, b, true);
        if (c(k).bits() != want && ++bad <= 5)
          ADD_FAILURE() << "VX6D3 element " << k << ": " << hex(c(k).bits()) << " against "
                        << hex(want);
      }
    }
    EXPECT_EQ(bad, 0) << fl::name(add);
  }
}

TEST(HalLongVectors, SelectionsFollowThePolicy) {
  std::mt19937_64 g(kSeed + 29);
  int unit_differs = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3d v = random_vector(g), w = random_vector(g);
    const Vec3d coded = fl::hal_unit(v);
    EXPECT_EQ(coded, fl::vv10d3_unit(v));
    EXPECT_EQ(fl::hal_abval(v), fl::vv9d3_abval(v));
    EXPECT_EQ(fl::hal_cross(v, w), fl::vx6d3_cross(v, w));
    fl::Policy ideal;
    ideal.unit = fl::UnitModel::vv6_dot;
    ideal.cross = fl::CrossModel::short_ops;
    ideal.sqrt = fl::SqrtModel::exact_truncated;
    const PolicyScope scope(ideal);
    const Vec3d idealized = fl::hal_unit(v);
    EXPECT_EQ(idealized, Vec3d(v / fl::sqrt_exact_truncated(v.dot(v))));
    // VX6D3 is the long products' long difference: the idealized form's arithmetic.
    EXPECT_EQ(fl::hal_cross(v, w), Vec3d(v.cross(w)));
    unit_differs += idealized != coded ? 1 : 0;
  }
  EXPECT_GT(unit_differs, 1000);  // DSQRT's 34-bit root against the 56-bit one
}

}  // namespace
}  // namespace dsqrt_test
