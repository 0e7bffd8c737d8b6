// The LOS test's two stages in AVX2 lanes (flight/hfp_lanes.hpp: matvec, dot_exceeds) held
// to the scalar loops they replace (Path::scalar: the emulator's own product, dot product
// and comparison): every stored word or decision, the exponent overflow and the element it
// is taken at (with what was written before it), and the underflow and significance counts.
//
// Draws, 10^6 vectors (pairs) a stage and add policy (10^7 in the long run, tests named *.long,
// label flight-long), in arrays of 64 (eight blocks), each draw family required to reach
// what it is for:
// - the variants' own operands: unit vectors, the small-angle and exact DP matrices for
//   delta in 10^-7 .. 10^-1, end points as the raw test sees them, limits near their cosine;
// - limits set on the decision's edge: t the stored-short dot product of a pair, or the value
//   below it, so that the answer turns on the last digit;
// - words from the whole characteristic range (test_hfp_fast's draw), true zeros among
//   them, which overflow, underflow, cancel to zero and fall outside the lanes' range;
// - directed sums that the binary64 decision cannot settle (exact sums on the limit, a long
//   sum truncated below the limit whose exact value lies above it), which the lanes must
//   leave to the scalar path: a lane margin B of zero gets these wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "flight/halsrt.hpp"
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
using lanes::Mat3s;
using lanes::Vec3s;

constexpr std::uint64_t kSeed = 0x4C414E45534C4F53ull;  // "LANESLOS"
const long kItems = dpcheck::flight::testing::long_run() ? 10'000'000 : 1'000'000;
constexpr std::size_t kArray = 64;

/// What one call did: the stored words (or decisions; untouched elements keep a marker),
/// whether it took an exponent overflow, and the events.
struct Outcome {
  std::vector<std::uint32_t> words;
  bool overflow = false;
  std::uint64_t underflow = 0, significance = 0;
  bool operator==(const Outcome&) const = default;
};

template <class F>
Outcome observe(F&& f) {
  fl::events() = {};
  Outcome o;
  try {
    f(o.words);
  } catch (const fl::ExponentOverflow&) {
    o.overflow = true;
  }
  o.underflow = fl::events().underflow;
  o.significance = fl::events().significance;
  return o;
}

constexpr std::uint32_t kMarker = 0x7EADBEEFu;  // never a result here

Outcome run_matvec(const Mat3s& m, const std::vector<Vec3s>& in, lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<Vec3s> out(in.size(), Vec3s::Constant(hfp32::raw(kMarker)));
    struct Dump {  // the words stored, whether the call returns or throws
      std::vector<Vec3s>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const Vec3s& v : out)
          for (int k = 0; k < 3; ++k) words.push_back(v(k).bits());
      }
    } dump{out, words};
    lanes::matvec(m, in, out, path);
  });
}

Outcome run_dot(const std::vector<Vec3s>& u, const std::vector<Vec3s>& v, hfp32 t,
                lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<std::uint8_t> out(u.size(), 0xA5);
    struct Dump {
      std::vector<std::uint8_t>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (std::uint8_t b : out) words.push_back(b);
      }
    } dump{out, words};
    lanes::dot_exceeds(u, v, t, out, path);
  });
}

struct Totals {
  std::string name;
  long arrays = 0, mismatches = 0, overflowed = 0, lane_blocks = 0, scalar_blocks = 0;
  bool decisions = false;  ///< the calls store decisions (0 or 1), not words
  long accepted = 0, decided = 0;
  std::uint64_t underflow = 0, significance = 0;

  template <class F>
  void compare(F&& call, const std::string& what) {
    const lanes::Counts before = lanes::counts();
    const Outcome got = call(lanes::Path::automatic);
    const lanes::Counts after = lanes::counts();
    lane_blocks += static_cast<long>(after.lane_blocks - before.lane_blocks);
    scalar_blocks += static_cast<long>(after.scalar_blocks - before.scalar_blocks);
    const Outcome want = call(lanes::Path::scalar);
    ++arrays;
    overflowed += want.overflow;
    underflow += want.underflow;
    significance += want.significance;
    for (std::uint32_t w : want.words)
      if (decisions && (w == 1 || w == 0)) {
        ++decided;
        accepted += w;
      }
    if (got == want) return;
    if (++mismatches > 5) return;
    std::printf("MISMATCH %s (%s): overflow %d/%d underflow %llu/%llu significance %llu/%llu\n",
                name.c_str(), what.c_str(), got.overflow, want.overflow,
                static_cast<unsigned long long>(got.underflow),
                static_cast<unsigned long long>(want.underflow),
                static_cast<unsigned long long>(got.significance),
                static_cast<unsigned long long>(want.significance));
    for (std::size_t i = 0; i < got.words.size() && i < want.words.size(); ++i)
      if (got.words[i] != want.words[i]) {
        std::printf("  word %zu: lanes %s, scalar %s\n", i, hex(got.words[i], 6).c_str(),
                    hex(want.words[i], 6).c_str());
        break;
      }
  }
  void report() const {
    std::printf(
        "%s: %ld arrays, %ld mismatches (overflowed %ld, underflow %llu, significance %llu, "
        "decisions %ld of which accepted %ld; blocks in lanes %ld, redone scalar %ld)\n",
        name.c_str(), arrays, mismatches, overflowed, static_cast<unsigned long long>(underflow),
        static_cast<unsigned long long>(significance), decided, accepted, lane_blocks,
        scalar_blocks);
    std::fflush(stdout);
  }
};

std::string words_of(const Vec3s& v) {
  return hex(v(0).bits(), 6) + " " + hex(v(1).bits(), 6) + " " + hex(v(2).bits(), 6);
}

/// A unit vector, uniform on the sphere, in hfp32.
Vec3s unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  double a[3];
  double r2 = 0;
  do {
    r2 = 0;
    for (double& x : a) {
      x = n(rng);
      r2 += x * x;
    }
  } while (r2 < 1e-6);
  const double r = std::sqrt(r2);
  return Vec3s(hfp32(a[0] / r), hfp32(a[1] / r), hfp32(a[2] / r));
}

/// A unit vector within `angle` radians of u.
Vec3s near(const Vec3s& u, double angle, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double a[3] = {static_cast<double>(u(0)) + angle * uni(rng),
                       static_cast<double>(u(1)) + angle * uni(rng),
                       static_cast<double>(u(2)) + angle * uni(rng)};
  const double r = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return Vec3s(hfp32(a[0] / r), hfp32(a[1] / r), hfp32(a[2] / r));
}

Mat3s dp_matrix(std::mt19937_64& rng, bool exact) {
  const double delta = std::pow(10.0, std::uniform_real_distribution<double>(-7, -1)(rng));
  const hfp32 d(delta);
  Mat3s m;
  if (exact) {
    const hfp32 c(std::cos(delta)), s(std::sin(delta));
    m << c, -s, hfp32(0), s, c, hfp32(0), hfp32(0), hfp32(0), hfp32(1);
  } else {
    m << hfp32(1), -d, hfp32(0), d, hfp32(1), hfp32(0), hfp32(0), hfp32(0), hfp32(1);
  }
  return m;
}

class HfpLanesLos : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!lanes::avx2_available()) GTEST_SKIP() << "this processor has no AVX2: no lanes to test";
  }
};

const fl::AddPolicy kPolicies[] = {fl::AddPolicy::guard_digit, fl::AddPolicy::wide};

// The variants' operands: the DP matrices on unit vectors.
TEST_F(HfpLanesLos, MatvecOnTheVariantsOperands) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"matvec, DP matrices, " + std::string(fl::name(policy))};
    std::mt19937_64 rng(kSeed + 1);
    std::vector<Vec3s> in(kArray);
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const Mat3s m = dp_matrix(rng, (done / static_cast<long>(kArray)) % 2 == 1);
      for (Vec3s& x : in) x = unit_vector(rng);
      run.compare([&](lanes::Path p) { return run_matvec(m, in, p); }, "a DP matrix");
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    // Either matrix's third row, (0 x + 0 y) + 1 z, sums two zero products first: one
    // significance event a product (z is never zero here).
    EXPECT_EQ(run.significance, static_cast<std::uint64_t>(kItems)) << run.name;
    if (policy == fl::AddPolicy::guard_digit) {
      EXPECT_EQ(run.lane_blocks, run.arrays * 8) << run.name << ": every block in lanes";
    } else {
      EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
    }
  }
}

// Words of the whole range in the matrix and the vectors: overflow, underflow, zero sums,
// and words that are neither normalized nor a true zero.
TEST_F(HfpLanesLos, MatvecOnWordsOfTheWholeRange) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"matvec, any words, " + std::string(fl::name(policy))};
    Draw draw(6, kSeed + 2);
    std::mt19937_64 rng(kSeed + 3);
    std::vector<Vec3s> in(kArray);
    auto word = [&](bool narrow) {
      Word w = draw.pair().first;
      // Narrow: characteristics 0x30 .. 0x4F, where products and sums stay in range.
      if (narrow && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x30 + ((w >> 24) & 0x1F)) << 24);
      return hfp32::raw(static_cast<std::uint32_t>(w));
    };
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      const bool narrow = k % 4 != 0;
      // A quarter of the entries zero and a quarter the unit, as in the DP matrices (the
      // lanes take their products by the identities 0 v = 0 and 1 v = v).
      Mat3s m;
      for (int i = 0; i < 9; ++i) {
        const unsigned r = rng() % 4;
        m(i / 3, i % 3) = r == 0 ? hfp32() : r == 1 ? hfp32(1) : word(narrow);
      }
      if (k % 16 == 5) m(1, 1) = hfp32::raw(0x40000001u);  // an unnormalized entry
      for (Vec3s& x : in) x = Vec3s(word(narrow), word(narrow), word(narrow));
      if (k % 8 == 3) in[rng() % kArray](rng() % 3) = hfp32::raw(0x00000001u);  // unnormalized
      run.compare([&](lanes::Path p) { return run_matvec(m, in, p); }, "words");
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.overflowed, 0) << run.name;
    EXPECT_GT(run.underflow, 0u) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    if (policy == fl::AddPolicy::guard_digit) {
      EXPECT_GT(run.lane_blocks, run.arrays) << run.name;
      EXPECT_GT(run.scalar_blocks, 0) << run.name;
    }
  }
}

// The raw test's dot products: end points of the DP matrices, a limit near their cosine,
// half the arrays with the limit on the edge of a pair's decision.
TEST_F(HfpLanesLos, DotOnTheVariantsOperands) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"dot_exceeds, end points, " + std::string(fl::name(policy))};
    run.decisions = true;
    std::mt19937_64 rng(kSeed + 4);
    std::vector<Vec3s> u(kArray), v(kArray);
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      const Mat3s m = dp_matrix(rng, k % 2 == 1);
      const double angle = std::pow(10.0, std::uniform_real_distribution<double>(-6, -1.5)(rng));
      for (std::size_t i = 0; i < kArray; ++i) {
        const Vec3s a = unit_vector(rng);
        u[i] = m * a;
        v[i] = m * near(a, angle, rng);
      }
      hfp32 t(std::cos(angle));
      if (k % 2 == 0) {
        // The limit on the edge: the stored dot product of one pair, or the value below it.
        const std::size_t j = rng() % kArray;
        const hfp32 dot = u[j].dot(v[j]);
        t = k % 4 == 0 ? dot : dot.next_down();
      }
      run.compare([&](lanes::Path p) { return run_dot(u, v, t, p); }, "t " + hex(t.bits(), 6));
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.accepted, run.decided / 10) << run.name;
    EXPECT_LT(run.accepted, run.decided - run.decided / 10) << run.name;
    // Nearly every block in lanes: undecided lanes lie within 2^-44 of the limit.
    EXPECT_GT(run.lane_blocks, run.arrays * 8 * 99 / 100) << run.name;
  }
}

// Words of the whole range: zero products and sums, overflowed products (left to the scalar
// path, which takes the interrupt), components outside the lanes' range.
TEST_F(HfpLanesLos, DotOnWordsOfTheWholeRange) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"dot_exceeds, any words, " + std::string(fl::name(policy))};
    run.decisions = true;
    Draw draw(6, kSeed + 5);
    std::mt19937_64 rng(kSeed + 6);
    std::vector<Vec3s> u(kArray), v(kArray);
    auto word = [&](int mode) {
      Word w = draw.pair().first;
      // Mode 1: characteristics 0x38 .. 0x47 (the lanes' range); mode 2: 0x40 .. 0x41.
      if (mode == 1 && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x38 + ((w >> 24) & 0xF)) << 24);
      if (mode == 2 && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x40 + ((w >> 24) & 0x1)) << 24);
      return hfp32::raw(static_cast<std::uint32_t>(w));
    };
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      const int mode = static_cast<int>(k % 3);
      for (std::size_t i = 0; i < kArray; ++i) {
        u[i] = Vec3s(word(mode), word(mode), word(mode));
        v[i] = Vec3s(word(mode), word(mode), word(mode));
        if (k % 5 == 1 && i % 9 == 0) v[i] = -u[i];       // a zero first sum, or a zero dot product
        if (k % 5 == 2 && i % 7 == 0) v[i](0) = hfp32();  // a zero product
      }
      hfp32 t = word(2);
      if (t.negative() || t.is_zero()) t = hfp32::raw(0x40800000u);
      if (k % 4 == 3) {
        try {
          const std::size_t j = rng() % kArray;
          const hfp32 dot = u[j].dot(v[j]);
          if (!dot.negative() && !dot.is_zero()) t = rng() % 2 ? dot : dot.next_down();
        } catch (const fl::ExponentOverflow&) {
        }
      }
      run.compare([&](lanes::Path p) { return run_dot(u, v, t, p); }, "t " + hex(t.bits(), 6));
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.overflowed, 0) << run.name;
    EXPECT_GT(run.underflow, 0u) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    EXPECT_GT(run.lane_blocks, run.arrays) << run.name;
    EXPECT_GT(run.scalar_blocks, run.arrays / 10) << run.name;
  }
}

// Sums the binary64 decision cannot settle, in every position of two blocks and a tail;
// v = (1, 1, 1), so the products are u's components.
TEST_F(HfpLanesLos, DotDirectedOnTheLimit) {
  const hfp32 t = hfp32::raw(0x40FFFFD4u);  // TOL12 in the short format
  const hfp32 tp = t.next_up();
  const hfp32 one(1);
  struct Case {
    const char* what;
    Vec3s u;
    bool accepted;  // the scalar path's answer, stated for the reader; checked too
    bool in_lanes;  // decided by the lanes (S at least B from t+ and from zero)
  };
  const Case cases[] = {
      // The long sum is t+ exactly: accepted (to_short gives t+ > t).
      {"exactly t+", Vec3s(tp, hfp32(), hfp32()), true, false},
      {"t+ from two parts", Vec3s(tp - hfp32::raw(0x3B100000u), hfp32::raw(0x3B100000u), hfp32()),
       true, false},
      // t+ - 16^-15 is truncated to t+ - 16^-14 by the first long add; adding 1.5 16^-15
      // keeps only its guard digit: L = t+ - 15 16^-15 < t+, rejected, while the exact sum
      // t+ + 0.5 16^-15 lies above t+.
      {"truncated below t+", Vec3s(tp, hfp32::raw(0xB2100000u), hfp32::raw(0x32180000u)), false,
       false},
      // The same with the guard digit's part lost entirely: L = t+, accepted.
      {"a part below the guard digit", Vec3s(tp, hfp32::raw(0x31100000u), hfp32()), true, false},
      // Cancellation to zero: two significance events in the scalar path (the first sum and
      // the second), rejected; left to it, as S is within B of zero.
      {"cancelling to zero", Vec3s(one, -one, hfp32()), false, false},
      // A zero first sum (its event counted by the lanes) and a sum far from zero and t+.
      {"cancelling to a small sum", Vec3s(one, -one, hfp32::raw(0x3A100000u)), false, true},
  };
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"dot_exceeds, directed, " + std::string(fl::name(policy))};
    run.decisions = true;
    long left_to_scalar = 0;
    for (const Case& c : cases) {
      left_to_scalar += c.in_lanes ? 0 : 3;  // three of the four positions are in blocks
      std::vector<std::uint8_t> one_out(1);
      const std::vector<Vec3s> u1{c.u}, v1{Vec3s(one, one, one)};
      lanes::dot_exceeds(u1, v1, t, one_out, lanes::Path::scalar);
      EXPECT_EQ(one_out[0] != 0, c.accepted) << c.what << " " << words_of(c.u);
      for (std::size_t at : {std::size_t{0}, std::size_t{5}, std::size_t{11}, std::size_t{17}}) {
        std::mt19937_64 rng(at);
        std::vector<Vec3s> u(19), v(19);
        for (std::size_t i = 0; i < u.size(); ++i) {
          u[i] = unit_vector(rng);
          v[i] = near(u[i], 0.005, rng);
        }
        u[at] = c.u;
        v[at] = Vec3s(one, one, one);
        run.compare([&](lanes::Path p) { return run_dot(u, v, t, p); }, c.what);
      }
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    // Each undecidable case's block left the lanes, and no other block did.
    EXPECT_EQ(run.scalar_blocks, left_to_scalar) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
  }
}

Outcome run_sqrt(const std::vector<hfp32>& x, lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<hfp32> out(x.size(), hfp32::raw(kMarker));
    struct Dump {
      std::vector<hfp32>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const hfp32& h : out) words.push_back(h.bits());
      }
    } dump{out, words};
    try {
      lanes::sqrt(x, out, path);
    } catch (const fl::InvalidOperand&) {
      words.push_back(0xBADu);  // recorded in the outcome: the argument was negative
    }
  });
}

// SQRT as coded over every argument that matters: all 15 * 2^20 normalized fractions with
// the characteristics X'40' and X'41' (the routine is homogeneous in powers of 16 apart
// from the characteristic's parity, tests/flight/test_halsrt.cpp), then every
// characteristic with drawn fractions (the exponent's extremes, where a divide could leave
// the range), true zeros, and negative and unnormalized arguments, which the lanes leave
// to the scalar routine.
TEST_F(HfpLanesLos, SqrtOverEveryFraction) {
  Totals run{"sqrt, every fraction"};
  std::vector<hfp32> x(4096);
  std::size_t k = 0;
  for (std::uint32_t c : {0x40u, 0x41u})
    for (std::uint32_t f = 0x100000u; f <= 0xFFFFFFu; ++f) {
      x[k++] = hfp32::raw((c << 24) | f);
      if (k == x.size() || (c == 0x41u && f == 0xFFFFFFu)) {
        x.resize(k);
        run.compare([&](lanes::Path p) { return run_sqrt(x, p); }, "fractions");
        x.resize(4096);
        k = 0;
      }
    }
  run.report();
  EXPECT_EQ(run.mismatches, 0);
  EXPECT_EQ(run.lane_blocks, 2L * 15 * (1L << 20) / 8) << "every block in lanes";
  // 158624 arguments raise a significance event ((y1 + unit) - q = 0), counted alike.
  EXPECT_GT(run.significance, 100000u);

  Totals edge{"sqrt, every characteristic, zeros, negatives, unnormalized"};
  std::mt19937_64 rng(kSeed + 7);
  std::vector<hfp32> y(64);
  for (std::uint32_t c = 0; c < 0x80; ++c)
    for (int rep = 0; rep < 64; ++rep) {
      for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = hfp32::raw((c << 24) | static_cast<std::uint32_t>(0x100000u + rng() % 0xF00000u));
      if (rep % 4 == 1) y[rng() % y.size()] = hfp32();
      if (rep % 8 == 2) y[rng() % y.size()] = hfp32::raw(0xC1200000u);  // negative: AERROR 5
      if (rep % 8 == 3) y[rng() % y.size()] = hfp32::raw((c << 24) | 0x000ABCu);  // unnormalized
      edge.compare([&](lanes::Path p) { return run_sqrt(y, p); }, "characteristic " + hex(c, 6));
    }
  edge.report();
  EXPECT_EQ(edge.mismatches, 0);
  EXPECT_GT(edge.lane_blocks, edge.arrays * 5);
  EXPECT_GT(edge.scalar_blocks, 0);
}

Outcome run_abval(const std::vector<Vec3s>& v, lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<hfp32> out(v.size(), hfp32::raw(kMarker));
    struct Dump {
      std::vector<hfp32>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const hfp32& h : out) words.push_back(h.bits());
      }
    } dump{out, words};
    lanes::abval(v, out, path);
  });
}

Outcome run_cross(const std::vector<Vec3s>& u, const std::vector<Vec3s>& v, lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<Vec3s> out(u.size(), Vec3s::Constant(hfp32::raw(kMarker)));
    struct Dump {
      std::vector<Vec3s>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const Vec3s& w : out)
          for (int k = 0; k < 3; ++k) words.push_back(w(k).bits());
      }
    } dump{out, words};
    lanes::cross(u, v, out, path);
  });
}

// ABVAL of the cross products the test forms (small vectors, |U x V| near sin rho), of unit
// vectors, and of words of the whole range (overflowing squares, zero components).
TEST_F(HfpLanesLos, AbvalOnTheTestsOperandsAndAnyWords) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"abval, " + std::string(fl::name(policy))};
    Draw draw(6, kSeed + 8);
    std::mt19937_64 rng(kSeed + 9);
    std::vector<Vec3s> v(kArray);
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      for (Vec3s& x : v) {
        if (k % 3 == 0) {
          const Vec3s a = unit_vector(rng);
          x = fl::hal_cross(a, near(a, 0.004, rng));
        } else if (k % 3 == 1) {
          x = unit_vector(rng);
        } else {
          x = Vec3s(hfp32::raw(static_cast<std::uint32_t>(draw.pair().first)),
                    hfp32::raw(static_cast<std::uint32_t>(draw.pair().first)),
                    hfp32::raw(static_cast<std::uint32_t>(draw.pair().first)));
        }
      }
      run.compare([&](lanes::Path p) { return run_abval(v, p); }, "vectors");
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.overflowed, 0) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    if (policy == fl::AddPolicy::guard_digit) {
      EXPECT_GT(run.lane_blocks, run.arrays * 8 * 6 / 10) << run.name;
      EXPECT_GT(run.scalar_blocks, 0) << run.name;
    } else {
      EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
    }
  }
}

// VX6S3 on near-parallel unit vectors (the test's, where the components cancel to sin rho),
// on independent ones, on words of the lanes' range with zeros and equal products, and on a
// directed pair whose long difference binary64 rounds across the sixth digit (see
// CrossTestOnTheTestsOperandsAndAnyWords): with a margin of zero the lanes store X'40FFFFFF'
// for the routine's X'40FFFFFE'.
TEST_F(HfpLanesLos, CrossOnTheTestsOperandsAndAnyWords) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"cross, " + std::string(fl::name(policy))};
    Draw draw(6, kSeed + 10);
    std::mt19937_64 rng(kSeed + 11);
    std::vector<Vec3s> u(kArray), v(kArray);
    auto word = [&] {
      Word w = draw.pair().first;
      if (w != 0 && rng() % 2) w = (w & 0x80FFFFFFu) | (Word(0x3C + ((w >> 24) & 0x7)) << 24);
      return hfp32::raw(static_cast<std::uint32_t>(w));
    };
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      for (std::size_t i = 0; i < kArray; ++i) {
        if (k % 3 == 0) {
          u[i] = unit_vector(rng);
          v[i] =
              near(u[i], std::pow(10.0, std::uniform_real_distribution<double>(-6, -1)(rng)), rng);
        } else if (k % 3 == 1) {
          u[i] = unit_vector(rng);
          v[i] = unit_vector(rng);
        } else {
          u[i] = Vec3s(word(), word(), word());
          v[i] = Vec3s(word(), word(), word());
          if (i % 5 == 0) v[i] = u[i];         // every product pair equal
          if (i % 7 == 0) v[i] = -u[i];        // antiparallel: equal products
          if (i % 11 == 0) v[i](1) = hfp32();  // zero products
        }
      }
      if (k % 5 == 0) {  // the directed pair of CrossTestOnTheTestsOperandsAndAnyWords
        const std::size_t j = rng() % kArray;
        u[j] = Vec3s(hfp32(), hfp32(1), hfp32::raw(0x3B281000u));
        v[j] = Vec3s(hfp32(1), hfp32::raw(0x40663D81u), hfp32(1));
      }
      run.compare([&](lanes::Path p) { return run_cross(u, v, p); }, "pairs");
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    // The whole-range third of the arrays and the directed pair's blocks go scalar.
    EXPECT_GT(run.lane_blocks, run.arrays * 8 * 3 / 10) << run.name;
    EXPECT_GT(run.scalar_blocks, 0) << run.name;
  }
}

Outcome run_unit(const std::vector<Vec3s>& v, lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<Vec3s> out(v.size(), Vec3s::Constant(hfp32::raw(kMarker)));
    struct Dump {
      std::vector<Vec3s>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const Vec3s& w : out)
          for (int k = 0; k < 3; ++k) words.push_back(w(k).bits());
      }
    } dump{out, words};
    try {
      lanes::unit(v, out, path);
    } catch (const fl::DivideByZero&) {
      words.push_back(0xD1Bu);  // recorded in the outcome: UNIT of a zero vector
    }
  });
}

// UNIT (VV10S3) of the unitized design's operands (DP-rotated unit vectors), of vectors of
// any length in the lanes' range with zero components (the long sum's zero events), of
// words of the whole range, and of a zero vector (AERROR 28, the scalar routine's).
TEST_F(HfpLanesLos, UnitOnTheVariantsOperandsAndAnyWords) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"unit, " + std::string(fl::name(policy))};
    Draw draw(6, kSeed + 12);
    std::mt19937_64 rng(kSeed + 13);
    std::vector<Vec3s> v(kArray);
    auto word = [&](bool narrow) {
      Word w = draw.pair().first;
      if (narrow && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x3C + ((w >> 24) & 0x7)) << 24);
      return hfp32::raw(static_cast<std::uint32_t>(w));
    };
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      const Mat3s m = dp_matrix(rng, k % 2 == 1);
      for (std::size_t i = 0; i < kArray; ++i) {
        if (k % 4 < 2) {
          v[i] = m * unit_vector(rng);
        } else {
          v[i] = Vec3s(word(k % 4 == 2), word(k % 4 == 2), word(k % 4 == 2));
          if (i % 9 == 0) v[i](2) = hfp32();
          if (i % 27 == 0) v[i](1) = hfp32();
        }
      }
      if (k % 64 == 3) v[rng() % kArray] = Vec3s::Zero();
      run.compare([&](lanes::Path p) { return run_unit(v, p); }, "vectors");
    }
    run.report();
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    if (policy == fl::AddPolicy::guard_digit) {
      EXPECT_GT(run.lane_blocks, run.arrays * 8 * 4 / 10) << run.name;
      EXPECT_GT(run.scalar_blocks, 0) << run.name;
    } else {
      EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
    }
  }
  // The idealized alternatives take the scalar routine, with the same results.
  for (fl::UnitModel model : {fl::UnitModel::vv6_dot}) {
    const fl::PolicyScope scope({.unit = model});
    Totals run{"unit, vv6-dot"};
    std::mt19937_64 rng(kSeed + 14);
    std::vector<Vec3s> v(kArray);
    for (int rep = 0; rep < 100; ++rep) {
      for (Vec3s& x : v) x = unit_vector(rng);
      run.compare([&](lanes::Path p) { return run_unit(v, p); }, "vv6-dot");
    }
    EXPECT_EQ(run.mismatches, 0);
    EXPECT_EQ(run.lane_blocks, 0);
  }
}

Outcome run_cross_test(const std::vector<Vec3s>& u, const std::vector<Vec3s>& v, hfp32 t,
                       lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<std::uint8_t> out(u.size(), 0xA5);
    struct Dump {
      std::vector<std::uint8_t>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (std::uint8_t b : out) words.push_back(b);
      }
    } dump{out, words};
    lanes::cross_test(u, v, t, out, path);
  });
}

// The cross-product test fused in lanes: the test's own pairs (end points at angles around
// the limit, a limit near their sine, half the arrays with the limit on a pair's edge), words
// of the whole range (antiparallel pairs, zero components, overflow), and directed pairs:
// VX6S3's long difference truncated where binary64 rounds across the digit (p = 1,
// q = 16^-6 + 16^-14: the long result X'40FFFFFE...', binary64's 1 - 2^-24), whose pair the
// lanes must leave to the scalar test (a margin of zero gets it wrong), and pairs whose
// U.V is zero or cancels.
TEST_F(HfpLanesLos, CrossTestOnTheTestsOperandsAndAnyWords) {
  const hfp32 one(1);
  // u x v's first component is u1 v2 - u2 v1 = 1 * 1 - X'3B281000' * X'40663D81'
  // = 1 - (641 * 6700417) 16^-14 = 1 - (16^8 + 1) 16^-14; the other two are zero, so the
  // sine is the root of that component's square, and a wrong last digit moves it.
  const Vec3s edge_u(hfp32(), one, hfp32::raw(0x3B281000u));
  const Vec3s edge_v(hfp32(), hfp32::raw(0x40663D81u), one);
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"cross_test, " + std::string(fl::name(policy))};
    run.decisions = true;
    Draw draw(6, kSeed + 15);
    std::mt19937_64 rng(kSeed + 16);
    std::vector<Vec3s> u(kArray), v(kArray);
    auto word = [&] {
      Word w = draw.pair().first;
      if (w != 0 && rng() % 2) w = (w & 0x80FFFFFFu) | (Word(0x3C + ((w >> 24) & 0x7)) << 24);
      return hfp32::raw(static_cast<std::uint32_t>(w));
    };
    const lanes::Counts before = lanes::counts();
    for (long done = 0; done < kItems; done += static_cast<long>(kArray)) {
      const long k = done / static_cast<long>(kArray);
      const double angle = std::pow(10.0, std::uniform_real_distribution<double>(-5, -1.5)(rng));
      for (std::size_t i = 0; i < kArray; ++i) {
        if (k % 3 != 2) {
          u[i] = unit_vector(rng);
          v[i] = near(u[i], angle, rng);
          if (i % 13 == 0) v[i] = -v[i];  // the antiparallel half-space
        } else {
          u[i] = Vec3s(word(), word(), word());
          v[i] = Vec3s(word(), word(), word());
          if (i % 7 == 0) v[i] = -u[i];
          if (i % 11 == 0) v[i](1) = hfp32();
        }
      }
      if (k % 5 == 0) {
        u[rng() % kArray] = edge_u;
        const std::size_t j = rng() % kArray;
        u[j] = edge_u;
        v[j] = edge_v;
      }
      hfp32 t(std::sin(angle));
      if (k % 5 == 0 && k % 2 == 1) {
        // The limit on the directed pair's edge: its sine as the routines give it, or the
        // value above.
        const hfp32 sine = fl::hal_abval(fl::hal_cross(edge_u, edge_v));
        t = k % 4 == 1 ? sine : sine.next_up();
      } else if (k % 2 == 0 && k % 3 != 2) {
        const std::size_t j = rng() % kArray;
        const hfp32 sine = fl::hal_abval(fl::hal_cross(u[j], v[j]));
        if (!sine.is_zero()) t = k % 4 == 0 ? sine : sine.next_up();
      }
      run.compare([&](lanes::Path p) { return run_cross_test(u, v, t, p); },
                  "t " + hex(t.bits(), 6));
    }
    const lanes::Counts after = lanes::counts();
    run.report();
    std::printf("  pairs patched by the scalar test: %llu\n",
                static_cast<unsigned long long>(after.patched - before.patched));
    EXPECT_EQ(run.mismatches, 0) << run.name;
    EXPECT_GT(run.accepted, run.decided / 20) << run.name;
    EXPECT_GT(run.significance, 0u) << run.name;
    EXPECT_GT(run.overflowed, 0) << run.name;
    if (policy == fl::AddPolicy::guard_digit) {
      EXPECT_GT(run.lane_blocks, run.arrays * 8 / 2) << run.name;
      EXPECT_GT(run.scalar_blocks, 0) << run.name;
      EXPECT_GE(after.patched - before.patched, static_cast<std::uint64_t>(kItems / 64 / 5))
          << run.name << ": every directed pair is patched";
    } else {
      EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
    }
  }
}

/// Vectors as three columns of words (flight/hfp_lanes.hpp, Columns), and back.
struct ColumnStore {
  std::vector<hfp32> x, y, z;
  explicit ColumnStore(const std::vector<Vec3s>& v) {
    for (const Vec3s& w : v) {
      x.push_back(w(0));
      y.push_back(w(1));
      z.push_back(w(2));
    }
  }
  explicit ColumnStore(std::size_t n) : x(n, hfp32::raw(kMarker)), y(x), z(x) {}
  lanes::Columns columns() { return {x.data(), y.data(), z.data()}; }
  std::vector<std::uint32_t> words() const {
    std::vector<std::uint32_t> w;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (const hfp32& h : {x[i], y[i], z[i]}) w.push_back(h.bits());
    return w;
  }
};

// The stages' column forms (what decide passes between them) against their Vec3s forms,
// which the tests above hold to the scalar routines: the same words or decisions, events and
// interrupt, on the variants' operands, words of the whole range, zeros and the directed pairs.
TEST_F(HfpLanesLos, ColumnFormsAreTheVectorForms) {
  Draw draw(6, kSeed + 17);
  std::mt19937_64 rng(kSeed + 18);
  auto word = [&](bool narrow) {
    Word w = draw.pair().first;
    if (narrow && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x3C + ((w >> 24) & 0x7)) << 24);
    return hfp32::raw(static_cast<std::uint32_t>(w));
  };
  long compared = 0, mismatches = 0;
  const lanes::Counts before = lanes::counts();
  for (int rep = 0; rep < 2000; ++rep) {
    const std::size_t n = 40 + rng() % 60;  // whole blocks and a tail
    std::vector<Vec3s> u(n), v(n);
    const Mat3s m = dp_matrix(rng, rep % 2 == 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (rep % 3 == 0) {
        u[i] = Vec3s(word(rep % 2 == 0), word(rep % 2 == 0), word(rep % 2 == 0));
        v[i] = i % 7 == 0 ? Vec3s(-u[i]) : Vec3s(word(true), word(true), word(true));
      } else {
        u[i] = unit_vector(rng);
        v[i] = near(u[i], 0.003, rng);
      }
    }
    const hfp32 t(rep % 2 ? 0.999997378244306 : 0.0022899);
    auto check = [&](const Outcome& a, const Outcome& b, const char* what) {
      ++compared;
      if (a == b) return;
      if (++mismatches <= 5) std::printf("MISMATCH %s (rep %d)\n", what, rep);
    };
    // matvec into columns.
    check(run_matvec(m, u, lanes::Path::automatic), observe([&](std::vector<std::uint32_t>& w) {
            ColumnStore out(n);
            struct Dump {
              ColumnStore& out;
              std::vector<std::uint32_t>& w;
              ~Dump() { w = out.words(); }
            } dump{out, w};
            lanes::matvec(m, u, out.columns());
          }),
          "matvec");
    // unit in place on columns, against the Vec3s form in place (an interrupt leaves the
    // elements after it as they were).
    const Outcome unit_in_place = observe([&](std::vector<std::uint32_t>& w) {
      std::vector<Vec3s> io = u;
      struct Dump {
        std::vector<Vec3s>& io;
        std::vector<std::uint32_t>& w;
        ~Dump() {  // before anything the call recorded (its DivideByZero)
          const auto words = ColumnStore(io).words();
          w.insert(w.begin(), words.begin(), words.end());
        }
      } dump{io, w};
      try {
        lanes::unit(io, io);
      } catch (const fl::DivideByZero&) {
        w.push_back(0xD1Bu);
      }
    });
    check(unit_in_place, observe([&](std::vector<std::uint32_t>& w) {
            ColumnStore io(u);
            struct Dump {
              ColumnStore& io;
              std::vector<std::uint32_t>& w;
              ~Dump() {
                const auto words = io.words();
                w.insert(w.begin(), words.begin(), words.end());
              }
            } dump{io, w};
            try {
              lanes::unit(io.columns(), n);
            } catch (const fl::DivideByZero&) {
              w.push_back(0xD1Bu);
            }
          }),
          "unit");
    // dot_exceeds and cross_test on columns.
    ColumnStore cu(u), cv(v);
    for (int stage = 0; stage < 2; ++stage) {
      const Outcome want = stage == 0 ? run_dot(u, v, t, lanes::Path::automatic)
                                      : run_cross_test(u, v, t, lanes::Path::automatic);
      const Outcome got = observe([&](std::vector<std::uint32_t>& w) {
        std::vector<std::uint8_t> out(n, 0xA5);
        struct Dump {
          std::vector<std::uint8_t>& out;
          std::vector<std::uint32_t>& w;
          ~Dump() {
            for (std::uint8_t b : out) w.push_back(b);
          }
        } dump{out, w};
        if (stage == 0)
          lanes::dot_exceeds(cu.columns(), cv.columns(), t, out);
        else
          lanes::cross_test(cu.columns(), cv.columns(), t, out);
      });
      check(want, got, stage == 0 ? "dot_exceeds" : "cross_test");
    }
  }
  const lanes::Counts after = lanes::counts();
  std::printf("column forms: %ld comparisons, %ld mismatches (blocks in lanes %llu)\n", compared,
              mismatches, static_cast<unsigned long long>(after.lane_blocks - before.lane_blocks));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(after.lane_blocks - before.lane_blocks, 10000u);
}

/// A chain as the Monte Carlo forms it: a DP matrix between rotations about random axes, in
/// hfp32 (its entries are any words in [-1, 1], with zeros only by chance).
Mat3s chain_matrix(std::mt19937_64& rng) {
  auto rotation = [&] {
    const Vec3s a = unit_vector(rng);
    const double t = std::uniform_real_distribution<double>(-3.2, 3.2)(rng);
    const double c = std::cos(t), s = std::sin(t), x = double(a(0)), y = double(a(1)),
                 z = double(a(2));
    Mat3s r;
    r << hfp32(c + x * x * (1 - c)), hfp32(x * y * (1 - c) - z * s), hfp32(x * z * (1 - c) + y * s),
        hfp32(y * x * (1 - c) + z * s), hfp32(c + y * y * (1 - c)), hfp32(y * z * (1 - c) - x * s),
        hfp32(z * x * (1 - c) - y * s), hfp32(z * y * (1 - c) + x * s), hfp32(c + z * z * (1 - c));
    return r;
  };
  return Mat3s(rotation() * Mat3s(dp_matrix(rng, rng() % 2 == 1) * rotation()));
}

/// A matrix an element for the per-element stages: chains (the Monte Carlo's operands), or
/// words of the whole range with zeros and units among them and, now and then, a word that is
/// neither normalized nor a true zero (so that a block is redone by the scalar product).
struct EachDraw {
  Draw draw;
  std::mt19937_64 rng;
  EachDraw(std::uint64_t seed) : draw(6, seed), rng(seed + 1) {}
  hfp32 word(bool narrow) {
    Word w = draw.pair().first;
    if (narrow && w != 0) w = (w & 0x80FFFFFFu) | (Word(0x30 + ((w >> 24) & 0x1F)) << 24);
    const unsigned r = rng() % 8;
    return r == 0 ? hfp32() : r == 1 ? hfp32(1) : hfp32::raw(static_cast<std::uint32_t>(w));
  }
  Mat3s matrix(long k) {
    if (k % 4 == 0) return chain_matrix(rng);
    Mat3s m;
    if (k % 4 == 2) {
      // Zeros and units in the same places through the array (as in the rotations about one
      // axis and the DP matrices, which the lanes take by the identities 0 v = 0, 1 v = v),
      // the places drawn per array.
      std::mt19937_64 places(static_cast<std::uint64_t>(k));
      for (int i = 0; i < 9; ++i) {
        const unsigned r = places() % 3;
        m(i / 3, i % 3) = r == 0 ? hfp32() : r == 1 ? hfp32(1) : word(true);
      }
      return m;
    }
    for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = word(k % 8 != 1);
    if (k % 32 == 3) m(rng() % 3, rng() % 3) = hfp32::raw(0x40000001u);  // unnormalized
    return m;
  }
  Vec3s vector(long k) {
    if (k % 2 == 0) return unit_vector(rng);
    if (k % 4 == 3) return Vec3s(word(true), word(true), word(true));
    return Vec3s(word(k % 8 != 1), word(k % 8 != 1), word(k % 8 != 1));
  }
};

Outcome run_matvec_each(const std::vector<Mat3s>& m, const std::vector<Vec3s>& in,
                        lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    ColumnStore out(in.size());
    struct Dump {
      ColumnStore& out;
      std::vector<std::uint32_t>& words;
      ~Dump() { words = out.words(); }
    } dump{out, words};
    lanes::matvec_each(m, in, out.columns(), path);
  });
}

Outcome run_matmul_each(const std::vector<Mat3s>& a, const std::vector<Mat3s>& b,
                        lanes::Path path) {
  return observe([&](std::vector<std::uint32_t>& words) {
    std::vector<Mat3s> out(a.size(), Mat3s::Constant(hfp32::raw(kMarker)));
    struct Dump {
      std::vector<Mat3s>& out;
      std::vector<std::uint32_t>& words;
      ~Dump() {
        for (const Mat3s& m : out)
          for (int k = 0; k < 9; ++k) words.push_back(m(k % 3, k / 3).bits());
      }
    } dump{out, words};
    lanes::matmul_each(a, b, out, path);
  });
}

/// What the per-element stages' draws must show: no mismatch, every kind of event, and under
/// the guard-digit add most blocks in lanes and some redone scalar (the wide add has none).
void expect_each(const Totals& run, fl::AddPolicy policy) {
  run.report();
  EXPECT_EQ(run.mismatches, 0) << run.name;
  EXPECT_GT(run.overflowed, 0) << run.name;
  EXPECT_GT(run.underflow, 0u) << run.name;
  EXPECT_GT(run.significance, 0u) << run.name;
  if (policy == fl::AddPolicy::guard_digit) {
    EXPECT_GT(run.lane_blocks, run.arrays * 8 / 2) << run.name;
    EXPECT_GT(run.scalar_blocks, 0) << run.name;
  } else {
    EXPECT_EQ(run.lane_blocks, 0) << run.name << ": the wide add has no lanes";
  }
}

// A matrix an element: the Monte Carlo's chains on unit vectors, and words of the whole
// range (overflow, underflow, zero sums, special words) in both.
TEST_F(HfpLanesLos, MatvecEachOnChainsAndAnyWords) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"matvec_each, " + std::string(fl::name(policy))};
    EachDraw d(kSeed + 21);
    const std::size_t n = kArray + 5;  // eight blocks and a tail
    std::vector<Mat3s> m(n);
    std::vector<Vec3s> in(n);
    for (long done = 0; done < kItems; done += static_cast<long>(n)) {
      const long k = done / static_cast<long>(n);
      for (std::size_t i = 0; i < n; ++i) {
        m[i] = d.matrix(k);
        in[i] = d.vector(k);
      }
      run.compare([&](lanes::Path p) { return run_matvec_each(m, in, p); }, "matrices");
    }
    expect_each(run, policy);
  }
}

TEST_F(HfpLanesLos, MatmulEachOnChainsAndAnyWords) {
  for (fl::AddPolicy policy : kPolicies) {
    const fl::PolicyScope scope({.add = policy});
    Totals run{"matmul_each, " + std::string(fl::name(policy))};
    EachDraw d(kSeed + 23);
    const std::size_t n = kArray + 5;
    std::vector<Mat3s> a(n), b(n);
    for (long done = 0; done < kItems; done += static_cast<long>(3 * n)) {  // 3 vectors each
      const long k = done / static_cast<long>(3 * n);
      for (std::size_t i = 0; i < n; ++i) {
        a[i] = d.matrix(k);
        b[i] = d.matrix(k);
      }
      run.compare([&](lanes::Path p) { return run_matmul_each(a, b, p); }, "matrices");
    }
    expect_each(run, policy);
  }
}

// In place: out the same array as a, then as b (every block reads its operands first).
TEST_F(HfpLanesLos, MatmulEachInPlace) {
  EachDraw d(kSeed + 25);
  std::vector<Mat3s> a(45), b(45);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = d.matrix(0);
    b[i] = d.matrix(0);
  }
  std::vector<Mat3s> want(a.size());
  lanes::matmul_each(a, b, want, lanes::Path::scalar);
  std::vector<Mat3s> x = a, y = b;
  lanes::matmul_each(x, b, x);
  lanes::matmul_each(a, y, y);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(words_of(x[i].col(0)) + words_of(x[i].col(1)) + words_of(x[i].col(2)),
              words_of(want[i].col(0)) + words_of(want[i].col(1)) + words_of(want[i].col(2)));
    EXPECT_EQ(words_of(y[i].col(0)) + words_of(y[i].col(1)) + words_of(y[i].col(2)),
              words_of(want[i].col(0)) + words_of(want[i].col(1)) + words_of(want[i].col(2)));
  }
}

TEST(HfpLanesLosContract, ShortArraysAreRefused) {
  std::vector<Vec3s> a(4), b(3), out(4);
  std::vector<std::uint8_t> decided(4);
  EXPECT_THROW(lanes::matvec(Mat3s::Identity(), b, out), std::invalid_argument);
  EXPECT_THROW(lanes::dot_exceeds(a, b, hfp32(1), decided), std::invalid_argument);
  std::vector<Mat3s> m3(3), m4(4);
  ColumnStore cols(4);
  EXPECT_THROW(lanes::matvec_each(m3, a, cols.columns()), std::invalid_argument);
  EXPECT_THROW(lanes::matmul_each(m3, m4, m4), std::invalid_argument);
}

}  // namespace
