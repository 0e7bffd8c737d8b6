// The short add, subtract and multiply in AVX2 lanes (flight/hfp_lanes.hpp) held to the
// scalar loop of hfp32's own operators, itself held to the reference (test_hfp_fast.cpp):
// every word, the exception and the element it is taken at (with what was written before
// it), and the underflow and significance counts. Operands as test_hfp_fast draws them
// (the whole characteristic range, clustered characteristics, close fractions, true
// zeros), in arrays of 64 (eight blocks), 10^6 pairs an operation and policy (10^7 in
// the long run: tests named *.long, label flight-long); every pair of a list of edge cases; and operands
// that are neither normalized nor a true zero, which the lanes leave to the scalar operator.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flight/hfp.hpp"
#include "flight/hfp_lanes.hpp"
#include "tests/flight/hfp_pairs.hpp"

namespace {

namespace fl = dpcheck::flight;
namespace lanes = dpcheck::flight::lanes;
using dpcheck::flight::testing::Draw;
using dpcheck::flight::testing::hex;
using dpcheck::flight::testing::Word;
using fl::hfp32;

constexpr std::uint64_t kSeed = 0x4C414E4553485054ull;  // "LANESHPT"
const long kPairs = dpcheck::flight::testing::long_run() ? 10'000'000 : 1'000'000;
constexpr std::size_t kArray = 64;

enum class Op { add, sub, mul };
const char* name(Op op) { return op == Op::add ? "add" : op == Op::sub ? "sub" : "mul"; }

void apply(Op op, const std::vector<hfp32>& x, const std::vector<hfp32>& y, std::vector<hfp32>& out,
           lanes::Path path) {
  switch (op) {
    case Op::add:
      return lanes::add(x, y, out, path);
    case Op::sub:
      return lanes::sub(x, y, out, path);
    case Op::mul:
      return lanes::mul(x, y, out, path);
  }
}

/// What one call did to an array: every stored word (the rest keep a marker), whether it
/// took an exponent overflow, and the events.
struct ArrayOutcome {
  std::vector<std::uint32_t> words;
  bool overflow = false;
  std::uint64_t underflow = 0, significance = 0;
  bool operator==(const ArrayOutcome&) const = default;
};

ArrayOutcome observe_array(Op op, const std::vector<hfp32>& x, const std::vector<hfp32>& y,
                           lanes::Path path) {
  std::vector<hfp32> out(x.size(), hfp32::raw(0x7EADBEEFu));  // a marker: never a result here
  fl::events() = {};
  ArrayOutcome o;
  try {
    apply(op, x, y, out, path);
  } catch (const fl::ExponentOverflow&) {
    o.overflow = true;
  }
  o.underflow = fl::events().underflow;
  o.significance = fl::events().significance;
  for (const hfp32& h : out) o.words.push_back(h.bits());
  return o;
}

struct Totals {
  std::string name;
  long arrays = 0, mismatches = 0, overflowed = 0, lane_blocks = 0, scalar_blocks = 0;
  std::uint64_t underflow = 0, significance = 0;
};

/// Compares both paths on one array pair; prints the first differing element.
void compare(Op op, const std::vector<hfp32>& x, const std::vector<hfp32>& y, Totals& run) {
  const lanes::Counts before = lanes::counts();
  const ArrayOutcome got = observe_array(op, x, y, lanes::Path::automatic);
  const lanes::Counts after = lanes::counts();
  run.lane_blocks += static_cast<long>(after.lane_blocks - before.lane_blocks);
  run.scalar_blocks += static_cast<long>(after.scalar_blocks - before.scalar_blocks);
  const ArrayOutcome want = observe_array(op, x, y, lanes::Path::scalar);
  ++run.arrays;
  run.overflowed += want.overflow;
  run.underflow += want.underflow;
  run.significance += want.significance;
  if (got == want) return;
  if (++run.mismatches > 5) return;
  std::printf("MISMATCH %s: overflow %d/%d underflow %llu/%llu significance %llu/%llu\n",
              run.name.c_str(), got.overflow, want.overflow,
              static_cast<unsigned long long>(got.underflow),
              static_cast<unsigned long long>(want.underflow),
              static_cast<unsigned long long>(got.significance),
              static_cast<unsigned long long>(want.significance));
  for (std::size_t i = 0; i < got.words.size(); ++i)
    if (got.words[i] != want.words[i]) {
      std::printf("  element %zu: %s %s %s: lanes %s, scalar %s\n", i, hex(x[i].bits(), 6).c_str(),
                  name(op), hex(y[i].bits(), 6).c_str(), hex(got.words[i], 6).c_str(),
                  hex(want.words[i], 6).c_str());
      break;
    }
}

void report(const Totals& r) {
  std::printf(
      "%s: %ld arrays, %ld mismatches (overflowed %ld, underflow %llu, significance %llu; "
      "blocks in lanes %ld, redone scalar %ld)\n",
      r.name.c_str(), r.arrays, r.mismatches, r.overflowed,
      static_cast<unsigned long long>(r.underflow), static_cast<unsigned long long>(r.significance),
      r.lane_blocks, r.scalar_blocks);
  std::fflush(stdout);
}

class HfpLanes : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!lanes::avx2_available()) GTEST_SKIP() << "this processor has no AVX2: no lanes to test";
  }
};

TEST_F(HfpLanes, RandomPairs) {
  int seed = 0;
  for (fl::AddPolicy policy : {fl::AddPolicy::guard_digit, fl::AddPolicy::wide}) {
    const fl::PolicyScope scope({.add = policy});
    for (Op op : {Op::add, Op::sub, Op::mul}) {
      Totals run{std::string(name(op)) + " " + std::string(fl::name(policy))};
      Draw draw(6, kSeed + static_cast<std::uint64_t>(seed++));
      std::vector<hfp32> x(kArray), y(kArray);
      for (long done = 0; done < kPairs; done += static_cast<long>(kArray)) {
        // Half the product arrays keep both characteristics in 0x20 .. 0x5F, where the
        // product's exponent is in range (the draw alone overflows or underflows most
        // blocks of eight products, which the scalar operator then redoes).
        const bool in_range = op == Op::mul && (done / static_cast<long>(kArray)) % 2 == 1;
        for (std::size_t i = 0; i < kArray; ++i) {
          auto [a, b] = draw.pair();
          if (in_range) {
            for (Word* w : {&a, &b})
              if (*w != 0) *w = (*w & 0x80FFFFFFu) | (Word(0x20 + ((*w >> 24) & 0x3F)) << 24);
          }
          x[i] = hfp32::raw(static_cast<std::uint32_t>(a));
          y[i] = hfp32::raw(static_cast<std::uint32_t>(b));
        }
        compare(op, x, y, run);
      }
      report(run);
      EXPECT_EQ(run.mismatches, 0) << run.name;
      // The draw reaches what the contract is about: overflow, underflow and zero sums.
      EXPECT_GT(run.overflowed, 0) << run.name;
      EXPECT_GT(run.underflow, 0u) << run.name;
      if (op != Op::mul) {
        EXPECT_GT(run.significance, 0u) << run.name;
      }
      // The lanes did the work where they may, and left the rest to the scalar operator.
      if (op == Op::mul || policy == fl::AddPolicy::guard_digit) {
        // At least one block in lanes for every array (eight a 64-element array).
        EXPECT_GE(run.lane_blocks, run.arrays) << run.name;
        EXPECT_GT(run.scalar_blocks, 0) << run.name;
      } else {
        EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
      }
    }
  }
}

// Every pair of a list of edge cases (test_hfp_fast's directed values, short), and words
// that are neither normalized nor a true zero, each pair in every position of a block and
// in the tail.
TEST_F(HfpLanes, DirectedPairs) {
  const std::vector<std::uint32_t> edge = {
      0x00000000, 0x00100000, 0x80100000, 0x00FFFFFF, 0x7F100000, 0x7FFFFFFF,
      0xFFFFFFFF, 0x40100000, 0xC0100000, 0x40FFFFFF, 0xC0FFFFFF, 0x41100000,
      0xC1100000, 0x41100001, 0x3FFFFFFF, 0xBFFFFFFF, 0x40F00001, 0x46100000,
      0x39100000, 0x47FFFFFF, 0x38FFFFFF, 0x40800000, 0xC0800000, 0x41FFFFFF,
      0x3F100000, 0x80000000, 0x41000000, 0x4100FFFF, 0x000FFFFF};
  for (fl::AddPolicy policy : {fl::AddPolicy::guard_digit, fl::AddPolicy::wide}) {
    const fl::PolicyScope scope({.add = policy});
    for (Op op : {Op::add, Op::sub, Op::mul}) {
      Totals run{std::string("directed ") + name(op) + " " + std::string(fl::name(policy))};
      for (std::uint32_t a : edge)
        for (std::uint32_t b : edge)
          for (std::size_t at : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{19}}) {
            // The pair at `at` among 20 ordinary pairs (two blocks and a tail of four).
            std::vector<hfp32> x(20, hfp32::raw(0x41200000u)), y(20, hfp32::raw(0x40300000u));
            x[at] = hfp32::raw(a);
            y[at] = hfp32::raw(b);
            compare(op, x, y, run);
          }
      report(run);
      EXPECT_EQ(run.mismatches, 0) << run.name;
    }
  }
}

TEST(HfpLanesContract, ShortOperandsAreRefused) {
  std::vector<hfp32> x(4), y(3), out(4);
  EXPECT_THROW(lanes::add(x, y, out), std::invalid_argument);
  EXPECT_THROW(lanes::mul(y, x, out), std::invalid_argument);
  // Longer operands are fine: the result's length decides.
  std::vector<hfp32> shorter(2);
  EXPECT_NO_THROW(lanes::sub(x, x, shorter));
}

}  // namespace
