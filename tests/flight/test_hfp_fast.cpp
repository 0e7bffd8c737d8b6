// The emulator's fast paths (flight/hfp.hpp) held bit for bit against the reference they
// replaced (flight/hfp_reference.hpp): the stored word, the exception taken and the
// underflow / significance counts of every operation, per format and add policy.
//
// HfpFast.* (test_hfp_fast) draws 10^6 operand pairs an operation; HfpFastLong.*
// (test_hfp_fast_long, the same file built with DPCHECK_HFP_FAST_LONG; ctest label flight-long,
// which the whole suite and so CI run: about 1 min of CPU) draws 10^7. Operands cover the whole
// characteristic range, clustered characteristics (equal or a few apart: alignment, carry and
// cancellation), close fractions (cancellation to few digits or to zero) and the extremes;
// HfpFastDirected.* pairs every value of a list of edge cases with every other. A mismatch prints a
// replayable line.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "flight/hfp.hpp"
#include "flight/hfp_reference.hpp"
#include "tests/flight/hfp_pairs.hpp"

namespace {

namespace fl = dpcheck::flight;
namespace ref = dpcheck::flight::reference;
using fl::AddPolicy;
using fl::hfp32;
using fl::hfp64;

constexpr std::uint64_t kSeed = 0x4641535448465032ull;  // "FASTHFP2"
constexpr long kPairs = 1'000'000;
constexpr long kLongPairs = 10'000'000;

using dpcheck::flight::testing::Draw;
using dpcheck::flight::testing::hex;
using dpcheck::flight::testing::observe;
using dpcheck::flight::testing::Outcome;
using dpcheck::flight::testing::Tally;
using dpcheck::flight::testing::Word;

enum class Op { add, sub, mul, div };

const char* op_name(Op op) {
  switch (op) {
    case Op::add:
      return "add";
    case Op::sub:
      return "sub";
    case Op::mul:
      return "mul";
    case Op::div:
      break;
  }
  return "div";
}

template <class H>
Outcome fast(Op op, Word a, Word b) {
  const H x = H::raw(static_cast<typename H::Word>(a)),
          y = H::raw(static_cast<typename H::Word>(b));
  switch (op) {
    case Op::add:
      return observe([&] { return x + y; });
    case Op::sub:
      return observe([&] { return x - y; });
    case Op::mul:
      return observe([&] { return x * y; });
    case Op::div:
      break;
  }
  return observe([&] { return x / y; });
}

template <class H>
Outcome reference(Op op, Word a, Word b) {
  const H x = H::raw(static_cast<typename H::Word>(a)),
          y = H::raw(static_cast<typename H::Word>(b));
  switch (op) {
    case Op::add:
      return observe([&] { return ref::add(x, y); });
    case Op::sub:
      return observe([&] { return ref::sub(x, y); });
    case Op::mul:
      return observe([&] { return ref::mul(x, y); });
    case Op::div:
      break;
  }
  return observe([&] { return ref::div(x, y); });
}

template <class H>
void compare(Op op, AddPolicy policy, long pairs, std::uint64_t seed) {
  const fl::PolicyScope scope({.add = policy});
  Tally t{std::string(op_name(op)) + (H::digits == 6 ? " short " : " long ") +
              std::string(fl::name(policy)),
          H::digits};
  std::printf("seed 0x%016llX\n", static_cast<unsigned long long>(seed));
  Draw draw(H::digits, seed);
  for (long i = 0; i < pairs; ++i) {
    const auto [a, b] = draw.pair();
    t.check(fast<H>(op, a, b), reference<H>(op, a, b), a, b);
  }
  EXPECT_EQ(t.mismatches, 0) << t.name;
  // The draws reach the exceptions, or the run proves less than it says.
  if (op != Op::div) {
    EXPECT_GT(t.zero, 0) << t.name;
  }
  if (op == Op::add || op == Op::sub) {
    EXPECT_GT(t.significance, 0) << t.name;
  }
  EXPECT_GT(t.overflow, 0) << t.name;
  EXPECT_GT(t.underflow, 0) << t.name;
}

/// ME: the short operands' full product in a long register.
void compare_exact_product(long pairs, std::uint64_t seed) {
  Tally t{"exact product", 14};
  Draw draw(6, seed);
  for (long i = 0; i < pairs; ++i) {
    const auto [a, b] = draw.pair();
    const hfp32 x = hfp32::raw(static_cast<std::uint32_t>(a)),
                y = hfp32::raw(static_cast<std::uint32_t>(b));
    t.check(observe([&] { return fl::exact_product(x, y); }),
            observe([&] { return ref::exact_product(x, y); }), a, b);
  }
  EXPECT_EQ(t.mismatches, 0);
  EXPECT_GT(t.overflow, 0);
  EXPECT_GT(t.underflow, 0);
}

template <class H>
void compare_all(long pairs, std::uint64_t seed) {
  compare<H>(Op::add, AddPolicy::guard_digit, pairs, seed + 1);
  compare<H>(Op::add, AddPolicy::wide, pairs, seed + 2);
  compare<H>(Op::sub, AddPolicy::guard_digit, pairs, seed + 3);
  compare<H>(Op::sub, AddPolicy::wide, pairs, seed + 4);
  compare<H>(Op::mul, AddPolicy::guard_digit, pairs, seed + 5);
  compare<H>(Op::div, AddPolicy::guard_digit, pairs, seed + 6);
}

#ifdef DPCHECK_HFP_FAST_LONG
TEST(HfpFastLong, AddShort) {
  compare<hfp32>(Op::add, AddPolicy::guard_digit, kLongPairs, kSeed + 101);
  compare<hfp32>(Op::add, AddPolicy::wide, kLongPairs, kSeed + 102);
}
TEST(HfpFastLong, SubShort) {
  compare<hfp32>(Op::sub, AddPolicy::guard_digit, kLongPairs, kSeed + 103);
  compare<hfp32>(Op::sub, AddPolicy::wide, kLongPairs, kSeed + 104);
}
TEST(HfpFastLong, MulDivShort) {
  compare<hfp32>(Op::mul, AddPolicy::guard_digit, kLongPairs, kSeed + 105);
  compare<hfp32>(Op::div, AddPolicy::guard_digit, kLongPairs, kSeed + 106);
}
TEST(HfpFastLong, AddLong) {
  compare<hfp64>(Op::add, AddPolicy::guard_digit, kLongPairs, kSeed + 111);
  compare<hfp64>(Op::add, AddPolicy::wide, kLongPairs, kSeed + 112);
}
TEST(HfpFastLong, SubLong) {
  compare<hfp64>(Op::sub, AddPolicy::guard_digit, kLongPairs, kSeed + 113);
  compare<hfp64>(Op::sub, AddPolicy::wide, kLongPairs, kSeed + 114);
}
TEST(HfpFastLong, MulDivLong) {
  compare<hfp64>(Op::mul, AddPolicy::guard_digit, kLongPairs, kSeed + 115);
  compare<hfp64>(Op::div, AddPolicy::guard_digit, kLongPairs, kSeed + 116);
}
TEST(HfpFastLong, ExactProduct) { compare_exact_product(kLongPairs, kSeed + 120); }

#else
TEST(HfpFast, Short) { compare_all<hfp32>(kPairs, kSeed); }
TEST(HfpFast, Long) { compare_all<hfp64>(kPairs, kSeed + 10); }
TEST(HfpFast, ExactProduct) { compare_exact_product(kPairs, kSeed + 20); }

/// Edge values of a format: zero, the extremes, the ends of [1/16, 1) at characteristics
/// 0, 1, 63, 64, 65, 126, 127 and at every distance 0..D+3 below X'41', both signs.
template <class H>
std::vector<Word> edge_values() {
  const Word limit = H::frac_limit, min = H::frac_min;
  const Word fractions[] = {min, min + 1, limit - 1, limit - 2, limit >> 1, min | 1, limit - 16};
  std::vector<unsigned> chars = {0, 1, 2, 63, 64, 65, 125, 126, 127};
  for (int s = 0; s <= H::digits + 3; ++s) chars.push_back(0x41 - s);
  std::vector<Word> out = {0};
  for (unsigned c : chars)
    for (Word f : fractions)
      for (Word sign : {Word(0), Word(1) << (H::word_bits - 1)})
        out.push_back(sign | (Word(c) << H::fraction_bits) | f);
  return out;
}

template <class H>
void directed() {
  const std::vector<Word> v = edge_values<H>();
  for (AddPolicy policy : {AddPolicy::guard_digit, AddPolicy::wide}) {
    const fl::PolicyScope scope({.add = policy});
    for (Op op : {Op::add, Op::sub, Op::mul, Op::div}) {
      if (policy == AddPolicy::wide && (op == Op::mul || op == Op::div)) continue;
      Tally t{std::string("directed ") + op_name(op) + " " + std::string(fl::name(policy)),
              H::digits};
      for (Word a : v)
        for (Word b : v) t.check(fast<H>(op, a, b), reference<H>(op, a, b), a, b);
      EXPECT_EQ(t.mismatches, 0) << t.name;
    }
  }
}

TEST(HfpFastDirected, Short) { directed<hfp32>(); }
TEST(HfpFastDirected, Long) { directed<hfp64>(); }

TEST(HfpFastDirected, ExactProduct) {
  const std::vector<Word> v = edge_values<hfp32>();
  Tally t{"directed exact product", 14};
  for (Word a : v)
    for (Word b : v) {
      const hfp32 x = hfp32::raw(static_cast<std::uint32_t>(a)),
                  y = hfp32::raw(static_cast<std::uint32_t>(b));
      t.check(observe([&] { return fl::exact_product(x, y); }),
              observe([&] { return ref::exact_product(x, y); }), a, b);
    }
  EXPECT_EQ(t.mismatches, 0);
}

// The documented cases, on both paths: the guard digit's example, cancellation to zero
// (significance), carry out at the top characteristic (overflow), borrow below the bottom
// one (underflow), an operand too far below to matter.
TEST(HfpFastDirected, Documented) {
  struct Case {
    AddPolicy policy;
    Word a, b, sum;  // a - b
    Outcome::Kind kind;
    std::uint64_t underflow, significance;
  };
  const Case cases[] = {
      {AddPolicy::guard_digit, 0x41100000, 0x3FFFFFFF, 0x40F00001, Outcome::Kind::value, 0, 0},
      {AddPolicy::wide, 0x41100000, 0x3FFFFFFF, 0x40F00000, Outcome::Kind::value, 0, 0},
      {AddPolicy::guard_digit, 0x41123456, 0x41123456, 0, Outcome::Kind::value, 0, 1},
      {AddPolicy::wide, 0x41123456, 0x41123456, 0, Outcome::Kind::value, 0, 1},
      {AddPolicy::guard_digit, 0x7FFFFFFF, 0xFFFFFFFF, 0, Outcome::Kind::overflow, 0, 0},
      {AddPolicy::wide, 0x7FFFFFFF, 0xFFFFFFFF, 0, Outcome::Kind::overflow, 0, 0},
      {AddPolicy::guard_digit, 0x00100001, 0x00100000, 0, Outcome::Kind::value, 1, 0},
      {AddPolicy::wide, 0x00100001, 0x00100000, 0, Outcome::Kind::value, 1, 0},
      {AddPolicy::guard_digit, 0x41100000, 0x39FFFFFF, 0x41100000, Outcome::Kind::value, 0, 0},
      {AddPolicy::wide, 0x41100000, 0x39FFFFFF, 0x40FFFFFF, Outcome::Kind::value, 0, 0},
  };
  for (const Case& c : cases) {
    const fl::PolicyScope scope({.add = c.policy});
    const Outcome want{c.kind, c.sum, c.underflow, c.significance};
    const hfp32 a = hfp32::raw(static_cast<std::uint32_t>(c.a)),
                b = hfp32::raw(static_cast<std::uint32_t>(c.b));
    EXPECT_EQ(observe([&] { return a - b; }), want)
        << hex(c.a, 6) << " - " << hex(c.b, 6) << " " << fl::name(c.policy);
    EXPECT_EQ(observe([&] { return ref::sub(a, b); }), want)
        << "reference " << hex(c.a, 6) << " - " << hex(c.b, 6) << " " << fl::name(c.policy);
  }
}

// The short elementary functions through binary64 against MPFR alone, under both constant
// policies: arguments in [-8, 8] (the angles and cosines the variants take), anywhere in the
// range, and the exact cases (cos 0 = 1, sin 0 = 0, acos 1 = 0) and domain errors that
// must fall through to MPFR.
TEST(HfpFastElementary, MatchesMpfr) {
  using Fn = hfp32 (*)(const hfp32&);
  struct Pair {
    const char* name;
    Fn fast, reference;
  };
  const Pair fns[] = {{"cos", &fl::cos, &ref::cos},
                      {"sin", &fl::sin, &ref::sin},
                      {"acos", &fl::acos, &ref::acos},
                      {"asin", &fl::asin, &ref::asin},
                      {"tan", &fl::tan, &ref::tan}};
  std::mt19937_64 rng(kSeed + 200);
  std::vector<Word> args = {0,          0x41100000, 0xC1100000, 0x40FFFFFF, 0xC0FFFFFF, 0x41100001,
                            0x00100000, 0x80100000, 0x7FFFFFFF, 0x3B100000, 0x41323F4E};
  Draw draw(6, kSeed + 201);
  for (int i = 0; i < 20000; ++i) {
    // |x| < 8: characteristics 0x3A..0x41
    args.push_back((rng() & 0x80000000u) | (Word(0x3A + rng() % 8) << 24) |
                   (0x100000 + rng() % 0xF00000));
    if (i % 4 == 0) args.push_back(draw.pair().first);
  }
  for (fl::ConstantPolicy p : {fl::ConstantPolicy::truncate, fl::ConstantPolicy::round}) {
    const fl::PolicyScope scope({.constants = p});
    for (const Pair& f : fns) {
      Tally t{std::string(f.name) + " " + std::string(fl::name(p)), 6};
      for (Word a : args) {
        const hfp32 x = hfp32::raw(static_cast<std::uint32_t>(a));
        t.check(observe([&] { return f.fast(x); }), observe([&] { return f.reference(x); }), a, 0);
      }
      EXPECT_EQ(t.mismatches, 0) << t.name;
    }
  }
}

// Binary64 into either format by both constant policies, the direct path against frexp and
// from_scaled: every exponent (those beyond the formats' range overflow or underflow),
// mantissas rich in runs of 0s and 1s (ties for the short format's rounding), subnormals,
// zeros of both signs, infinities and NaN.
template <class H>
void compare_from_double(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> xs = {0.0,
                            -0.0,
                            1.0,
                            -1.0,
                            0x1p-1074,
                            -0x1p-1022,
                            0x1.fffffffffffffp1023,
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(),
                            0x1.fffffep-1,
                            0x1.0000008p0};
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t mant = rng() & ((std::uint64_t(1) << 52) - 1);
    if (i % 3 == 0) mant &= ~((std::uint64_t(1) << (rng() % 52)) - 1);  // low bits 0
    if (i % 3 == 1) mant |= (std::uint64_t(1) << (rng() % 52)) - 1;     // low bits 1
    const std::uint64_t biased = i % 8 == 0 ? rng() % 2048 : 1023 - 300 + rng() % 600;
    xs.push_back(std::bit_cast<double>((rng() & (std::uint64_t(1) << 63)) | (biased << 52) | mant));
  }
  for (fl::ConstantPolicy p : {fl::ConstantPolicy::truncate, fl::ConstantPolicy::round}) {
    const fl::PolicyScope scope({.constants = p});
    Tally t{std::string("from double ") + (H::digits == 6 ? "short " : "long ") +
                std::string(fl::name(p)),
            H::digits};
    for (double x : xs)
      t.check(observe([&] { return H(x); }),
              observe([&] { return ref::from_double<H::digits>(x); }),
              std::bit_cast<std::uint64_t>(x), 0);
    EXPECT_EQ(t.mismatches, 0) << t.name;
    EXPECT_GT(t.overflow, 0) << t.name;
    EXPECT_GT(t.underflow, 0) << t.name;
  }
}

TEST(HfpFastConversions, FromDoubleShort) { compare_from_double<hfp32>(kSeed + 300); }
TEST(HfpFastConversions, FromDoubleLong) { compare_from_double<hfp64>(kSeed + 301); }
#endif

}  // namespace
