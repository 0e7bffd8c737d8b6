// The emulator (flight/hfp.hpp) held bit for bit against the independent exact model
// (hfp_model.hpp) of A22-6821's rules: >= 10^6 random operands per operation and format
// (and add policy where it matters), then directed cases at the places random draws reach
// rarely. Every comparison covers the stored word, the exception taken (overflow, divide by
// zero, invalid operand) and the underflow / significance counts.
//
// A mismatch prints one replayable line (operation, policy, operand words, both results);
// the seeds are fixed and printed, so a run is reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "flight/hfp.hpp"
#include "tests/flight/hfp_model.hpp"

namespace {

namespace fl = dpcheck::flight;
using fl::AddPolicy;
using fl::ConstantPolicy;
using fl::hfp32;
using fl::hfp64;
using fl::PolicyScope;
using hfpmodel::Kind;
using hfpmodel::Model;
using hfpmodel::Result;
using Word = std::uint64_t;

constexpr std::uint64_t kSeed = 0x5336304150313031ull;  // "S360AP101"
constexpr long kPairs = 1'000'000;

std::string hex(Word w, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "X'%0*llX'", digits == 6 ? 8 : 16,
                static_cast<unsigned long long>(w));
  return buf;
}

std::string describe(const Result& r, int digits) {
  switch (r.kind) {
    case Kind::overflow:
      return "ExponentOverflow";
    case Kind::divide_by_zero:
      return "DivideByZero";
    case Kind::invalid:
      return "InvalidOperand";
    case Kind::value:
      break;
  }
  return hex(r.word, digits) + " (underflow " + std::to_string(r.underflow) + ", significance " +
         std::to_string(r.significance) + ")";
}

/// Runs one emulator operation and records what it did, as the model states its result.
template <class F>
Result observe(F&& f) {
  fl::events() = {};
  Result r;
  try {
    r.word = f();
  } catch (const fl::ExponentOverflow&) {
    r.kind = Kind::overflow;
  } catch (const fl::DivideByZero&) {
    r.kind = Kind::divide_by_zero;
  } catch (const fl::InvalidOperand&) {
    r.kind = Kind::invalid;
  }
  r.underflow = fl::events().underflow;
  r.significance = fl::events().significance;
  return r;
}

/// Counts of one comparison run: the line it prints, and the coverage it can be asked for.
struct Tally {
  std::string name;
  int digits;
  long n = 0, mismatches = 0, overflow = 0, underflow = 0, significance = 0, zero = 0,
       divide_by_zero = 0, invalid = 0;

  /// `replay` builds the operation's description only when it is needed.
  void check(const Result& emulator, const Result& model,
             const std::function<std::string()>& replay) {
    ++n;
    switch (model.kind) {
      case Kind::overflow:
        ++overflow;
        break;
      case Kind::divide_by_zero:
        ++divide_by_zero;
        break;
      case Kind::invalid:
        ++invalid;
        break;
      case Kind::value:
        underflow += static_cast<long>(model.underflow);
        significance += static_cast<long>(model.significance);
        if (model.word == 0) ++zero;
    }
    if (emulator == model) return;
    if (++mismatches <= 10)
      std::printf("MISMATCH %s %s: emulator %s, model %s\n", name.c_str(), replay().c_str(),
                  describe(emulator, digits).c_str(), describe(model, digits).c_str());
  }
  ~Tally() {
    if (n == 0) return;
    std::printf(
        "%s: %ld compared, %ld mismatches (overflow %ld, underflow %ld, significance %ld, true "
        "zero %ld, divide by zero %ld, invalid %ld)\n",
        name.c_str(), n, mismatches, overflow, underflow, significance, zero, divide_by_zero,
        invalid);
    std::fflush(stdout);
  }
};

/// Operand words: exponent differences 0..D+3 densely, all characteristics sometimes, and
/// fractions rich in 0 and F digits and at the ends of [1/16, 1).
class Draw {
 public:
  Draw(int digits, std::uint64_t seed) : d_(digits), rng_(seed) {
    std::printf("seed 0x%016llX\n", static_cast<unsigned long long>(seed));
  }

  std::uint64_t bits() { return rng_(); }
  unsigned below(unsigned n) { return static_cast<unsigned>(rng_() % n); }
  Word limit() const { return Word(1) << (4 * d_); }
  Word min() const { return limit() >> 4; }

  Word fraction() {
    switch (below(8)) {
      case 0:
      case 1:
      case 2:
        return min() + rng_() % (limit() - min());
      case 3:
      case 4: {  // every digit 0, F or random
        Word f = 0;
        for (int i = 0; i < d_; ++i) f = (f << 4) | pick_digit();
        if (f < min()) f |= Word(below(2) ? 1 : 15) << (4 * d_ - 4);
        return f;
      }
      case 5: {  // a leading digit, a run of 0s or Fs, then random digits
        const Word run = below(2) ? 0 : 15;
        const int len = static_cast<int>(below(static_cast<unsigned>(d_)));
        Word f = 1 + below(15);
        for (int i = 1; i < d_; ++i) f = (f << 4) | (i <= len ? run : below(16));
        return f;
      }
      case 6: {  // within a few units of 1/16 or of 1
        const Word small = rng_() % (Word(1) << (4 * below(3)));
        return below(2) ? min() + small : limit() - 1 - small;
      }
      default: {  // leading 1 or F, then only 0s and Fs
        Word f = below(2) ? 1 : 15;
        for (int i = 1; i < d_; ++i) f = (f << 4) | (below(2) ? 0 : 15);
        return f;
      }
    }
  }

  Word word(long characteristic, bool negative, Word fraction) const {
    return (negative ? Word(1) << (d_ == 6 ? 31 : 63) : 0) | (Word(characteristic) << (4 * d_)) |
           fraction;
  }
  Word operand(long characteristic) { return word(characteristic, below(2), fraction()); }
  long middle() { return 0x38 + below(17); }
  long any() { return below(128); }
  long edge() {
    return below(2) ? below(static_cast<unsigned>(d_ + 4))
                    : 127 - below(static_cast<unsigned>(d_ + 4));
  }

  /// Add/subtract operands.
  std::pair<Word, Word> add_pair() {
    const unsigned r = below(16);
    if (r <= 8) {  // exponent difference 0..D+3
      const long diff = below(static_cast<unsigned>(d_ + 4));
      long ca = below(4) ? middle() : edge();
      if (ca < diff) ca = diff;
      Word a = operand(ca), b = operand(ca - diff);
      if (below(2)) std::swap(a, b);
      return {a, b};
    }
    if (r <= 11) {  // near cancellation: equal or adjacent characteristics, close fractions
      const long ca = below(4) ? middle() : edge();
      const Word fa = fraction();
      if (below(2) || ca == 0) {
        const Word delta = rng_() % (Word(1) << (4 * below(static_cast<unsigned>(d_ + 1))));
        Word fb = below(2) ? fa + delta : fa - delta;
        if (fb >= limit() || fb < min()) fb = fa;
        return {word(ca, below(2), fa), word(ca, below(2), fb)};
      }
      // 0.1xxx 16^c against 0.Fyyy 16^(c-1)
      const Word small = rng_() % (Word(1) << (4 * below(static_cast<unsigned>(d_))));
      return {word(ca, below(2), min() + small),
              word(ca - 1, below(2), limit() - 1 - (rng_() % (small + 1)))};
    }
    if (r <= 13) return {operand(any()), operand(any())};
    if (r == 14) {
      const unsigned z = below(3);  // a zero, b zero, both zero
      return {z != 1 ? 0 : operand(middle()), z == 0 ? operand(middle()) : 0};
    }
    const Word a = operand(below(4) ? middle() : edge());
    return {a, below(2) ? a : a ^ word(0, true, 0)};
  }

  /// Multiply/divide operands: moderate, result characteristic near 0 or 127, or anything.
  std::pair<Word, Word> mul_div_pair(bool divide) {
    const unsigned r = below(8);
    if (r <= 3) return {operand(0x30 + below(33)), operand(0x30 + below(33))};
    if (r <= 5) {
      const long ca = any();
      const long target =
          below(2) ? static_cast<long>(below(5)) - 2 : 125 + static_cast<long>(below(5));
      long cb = divide ? ca + 64 - target : target + 64 - ca;
      cb = cb < 0 ? 0 : (cb > 127 ? 127 : cb);
      return {operand(ca), operand(cb)};
    }
    if (r == 6) return {operand(any()), operand(any())};
    const Word a = operand(middle());
    switch (below(4)) {
      case 0:
        return {0, a};
      case 1:
        return {a, 0};
      case 2:  // equal fractions: quotient exactly a power of 16
        return {a, word(middle(), below(2), a & (limit() - 1))};
      default: {  // fractions one unit apart
        const Word f = a & (limit() - 1);
        const Word g = f + 1 < limit() ? f + 1 : f - 1;
        return below(2) ? std::pair<Word, Word>{a, word(middle(), below(2), g)}
                        : std::pair<Word, Word>{word(middle(), below(2), g), a};
      }
    }
  }

  Word sqrt_operand() {
    const unsigned r = below(8);
    if (r <= 4) return word(middle(), false, fraction());
    if (r <= 6) return word(any(), false, fraction());
    switch (below(3)) {
      case 0:
        return 0;
      case 1:
        return operand(any()) | word(0, true, 0);  // negative: no root
      default:
        return word(below(2) ? edge() : middle(), false, below(2) ? min() : limit() - 1);
    }
  }

 private:
  Word pick_digit() {
    const unsigned r = below(3);
    return r == 0 ? 0 : (r == 1 ? 15 : below(16));
  }

  int d_;
  std::mt19937_64 rng_;
};

/// The emulator's word for one format, as a function of the model's words.
template <class H>
H operand(Word w) {
  return H::from_bits(static_cast<typename H::Word>(w));
}

template <class H>
void compare_add(bool subtract, AddPolicy policy, std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  PolicyScope scope({policy, ConstantPolicy::truncate});
  const bool guard = policy == AddPolicy::guard_digit;
  Tally t{std::string(subtract ? "subtract " : "add ") + std::string(fl::name(policy)) +
              (D == 6 ? " short" : " long"),
          D};
  long policies_differ = 0;
  for (long i = 0; i < kPairs; ++i) {
    const auto [a, b] = draw.add_pair();
    const Result m = model.add(a, b, subtract, guard);
    const Result e = observe([&] {
      const H x = operand<H>(a), y = operand<H>(b);
      return Word((subtract ? x - y : x + y).bits());
    });
    t.check(e, m, [&] { return "a=" + hex(a, D) + " b=" + hex(b, D); });
    if (!(model.add(a, b, subtract, !guard) == m)) ++policies_differ;
  }
  std::printf("%s: the other add policy gives another result for %ld of the pairs\n",
              t.name.c_str(), policies_differ);
  EXPECT_EQ(t.mismatches, 0);
  // Coverage the draw must keep: a change that loses a class of cases fails here.
  EXPECT_GT(t.overflow, 100);
  EXPECT_GT(t.underflow, 100);
  EXPECT_GT(t.significance, 1000);
  EXPECT_GT(policies_differ, 1000);
}

TEST(HfpModel, AddGuardDigitShort) { compare_add<hfp32>(false, AddPolicy::guard_digit, kSeed + 1); }
TEST(HfpModel, AddWideShort) { compare_add<hfp32>(false, AddPolicy::wide, kSeed + 2); }
TEST(HfpModel, SubtractGuardDigitShort) {
  compare_add<hfp32>(true, AddPolicy::guard_digit, kSeed + 3);
}
TEST(HfpModel, SubtractWideShort) { compare_add<hfp32>(true, AddPolicy::wide, kSeed + 4); }
TEST(HfpModel, AddGuardDigitLong) { compare_add<hfp64>(false, AddPolicy::guard_digit, kSeed + 5); }
TEST(HfpModel, AddWideLong) { compare_add<hfp64>(false, AddPolicy::wide, kSeed + 6); }
TEST(HfpModel, SubtractGuardDigitLong) {
  compare_add<hfp64>(true, AddPolicy::guard_digit, kSeed + 7);
}
TEST(HfpModel, SubtractWideLong) { compare_add<hfp64>(true, AddPolicy::wide, kSeed + 8); }

/// Add and subtract of words of any form, through raw() (from_bits refuses them), against
/// the model's rule for any operands (Model::add_any). The flight code meets one: the HAL/S
/// SQRT adds a unit in the last digit with the seed's characteristic (flight/halsrt.cpp).
/// The words: either sign; the characteristic anywhere (a quarter of them at the ends of
/// the range), or within 2 of the other's; the fraction normalized, or with 0 .. D leading
/// zero digits (D: a zero fraction with a characteristic), or the word 0. First directed
/// pairs, some with the word A22-6821's rule gives written out.
template <class H>
void compare_add_any(bool subtract, AddPolicy policy, std::uint64_t seed) {
  constexpr int D = H::digits;
  constexpr Word frac_limit = Word(1) << (4 * D), frac_min = frac_limit >> 4;
  const auto w = [](Word c, bool neg, Word frac) {
    return (Word(neg) << (4 * D + 7)) | (c << (4 * D)) | frac;
  };
  Model model(D);
  PolicyScope scope({policy, ConstantPolicy::truncate});
  const bool guard = policy == AddPolicy::guard_digit;
  Tally t{std::string(subtract ? "subtract " : "add ") + std::string(fl::name(policy)) +
              (D == 6 ? " short" : " long") + ", operands of any form",
          D};
  const auto run = [&](Word a, Word b) {
    const Result m = model.add_any(a, b, subtract, guard);
    const Result e = observe([&] {
      const H x = H::raw(static_cast<typename H::Word>(a));
      const H y = H::raw(static_cast<typename H::Word>(b));
      return Word((subtract ? x - y : x + y).bits());
    });
    t.check(e, m, [&] { return "a=" + hex(a, D) + " b=" + hex(b, D); });
    return m;
  };
  // Opposite signs, the larger characteristic's fraction unnormalized and smaller than the
  // other's aligned one: the sum takes the sign of the operand with the smaller
  // characteristic (short, guard digit: X'40100000' - X'4100FFFF' = X'3C100000'; the
  // emulator shifted by a negative count here before, and stored the wrong sign).
  const Word low = frac_min >> 4;  // 16^(D-2): one leading zero digit
  const Result flipped = run(w(0x40, false, frac_min), w(0x41, !subtract, low - 1));
  if (guard && D == 6) {
    EXPECT_EQ(flipped.word, 0x3C100000u);
  }
  // A zero fraction with a characteristic D + 2 above the other's shifts all of it out under
  // the guard digit (a true zero and a significance event); wide, it is a zero.
  const Result wiped = run(w(0x40 + D + 2, false, 0), w(0x40, subtract, frac_min + 0x23456));
  EXPECT_EQ(wiped.significance, guard ? 1u : 0u);
  if (!guard) {
    EXPECT_EQ(wiped.word, w(0x40, false, frac_min + 0x23456));
  }
  // SQRT's case: y1 plus a unit in the last digit with the seed's characteristic, one
  // above y1's, the same or one below.
  for (const Word c : {0x3FULL, 0x40ULL, 0x41ULL})
    run(w(0x40, false, frac_limit - 1), w(c, subtract, 1));
  // Both words unnormalized, equal magnitudes of opposite sign, and the word 0.
  run(w(0x41, false, low), w(0x41, !subtract, low));
  run(w(0x00, true, 0), w(0x41, false, low));
  run(0, w(0x7F, subtract, 1));

  std::mt19937_64 rng(seed);
  const auto fraction = [&] {
    const int lead = static_cast<int>(rng() % (D + 2));
    if (lead == D + 1) return frac_min + rng() % (frac_limit - frac_min);
    return (rng() % frac_limit) >> (4 * lead);
  };
  long unnormalized = 0, smaller_wins = 0;
  for (long i = 0; i < kPairs; ++i) {
    // A quarter at the ends of the range, where overflow and underflow are.
    const Word ca = rng() % 4 == 0 ? (rng() % 2 ? 0x7F - rng() % 2 : rng() % 2) : rng() % 128;
    const long near = static_cast<long>(ca) + static_cast<long>(rng() % 5) - 2;
    const Word cb = rng() % 2 ? Word(std::clamp(near, 0L, 127L)) : rng() % 128;
    const Word a = rng() % 16 == 0 ? 0 : w(ca, rng() % 2, fraction());
    const Word b = rng() % 16 == 0 ? 0 : w(cb, rng() % 2, fraction());
    const Result m = run(a, b);
    const auto odd = [&](Word x) { return x != 0 && (x & (frac_limit - 1)) < frac_min; };
    if (odd(a) || odd(b)) ++unnormalized;
    // The operand with the larger characteristic lost to the other's aligned fraction.
    const bool neg_a = (a >> (4 * D + 7)) != 0, neg_b = ((b >> (4 * D + 7)) != 0) != subtract;
    const bool neg_r = (m.word >> (4 * D + 7)) != 0;
    if (m.kind == Kind::value && m.word != 0 && neg_a != neg_b && ca > cb && neg_r != neg_a)
      ++smaller_wins;
  }
  EXPECT_EQ(t.mismatches, 0);
  // Coverage the draw must keep.
  EXPECT_GT(unnormalized, kPairs / 2);
  EXPECT_GT(smaller_wins, 1000);
  EXPECT_GT(t.significance, 1000);
  EXPECT_GT(t.underflow, 100);
  EXPECT_GT(t.overflow, 20);  // a carry at characteristic X'7F': 75 .. 370 a run
}

TEST(HfpModel, AnyOperandsAddGuardDigitShort) {
  compare_add_any<hfp32>(false, AddPolicy::guard_digit, kSeed + 61);
}
TEST(HfpModel, AnyOperandsSubtractGuardDigitShort) {
  compare_add_any<hfp32>(true, AddPolicy::guard_digit, kSeed + 62);
}
TEST(HfpModel, AnyOperandsAddWideShort) {
  compare_add_any<hfp32>(false, AddPolicy::wide, kSeed + 63);
}
TEST(HfpModel, AnyOperandsSubtractWideShort) {
  compare_add_any<hfp32>(true, AddPolicy::wide, kSeed + 64);
}
TEST(HfpModel, AnyOperandsAddGuardDigitLong) {
  compare_add_any<hfp64>(false, AddPolicy::guard_digit, kSeed + 65);
}
TEST(HfpModel, AnyOperandsSubtractGuardDigitLong) {
  compare_add_any<hfp64>(true, AddPolicy::guard_digit, kSeed + 66);
}
TEST(HfpModel, AnyOperandsAddWideLong) {
  compare_add_any<hfp64>(false, AddPolicy::wide, kSeed + 67);
}
TEST(HfpModel, AnyOperandsSubtractWideLong) {
  compare_add_any<hfp64>(true, AddPolicy::wide, kSeed + 68);
}

/// Multiply and divide do not depend on the add policy: 10^6 pairs under the default, and a
/// tenth of that under `wide` to show that the policy leaves them alone.
template <class H>
void compare_mul_div(bool divide, std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  for (const AddPolicy policy : {AddPolicy::guard_digit, AddPolicy::wide}) {
    PolicyScope scope({policy, ConstantPolicy::truncate});
    Tally t{std::string(divide ? "divide " : "multiply ") + std::string(fl::name(policy)) +
                (D == 6 ? " short" : " long"),
            D};
    const long pairs = policy == AddPolicy::guard_digit ? kPairs : kPairs / 10;
    for (long i = 0; i < pairs; ++i) {
      const auto [a, b] = draw.mul_div_pair(divide);
      const Result m = divide ? model.divide(a, b) : model.multiply(a, b);
      const Result e = observe([&] {
        const H x = operand<H>(a), y = operand<H>(b);
        return Word((divide ? x / y : x * y).bits());
      });
      t.check(e, m, [&] { return "a=" + hex(a, D) + " b=" + hex(b, D); });
    }
    EXPECT_EQ(t.mismatches, 0);
    EXPECT_GT(t.overflow, pairs / 100);
    EXPECT_GT(t.underflow, pairs / 100);
    EXPECT_EQ(t.significance, 0);  // multiply and divide never signal significance
    if (divide) {
      EXPECT_GT(t.divide_by_zero, pairs / 100);
    }
  }
}

TEST(HfpModel, MultiplyShort) { compare_mul_div<hfp32>(false, kSeed + 11); }
TEST(HfpModel, MultiplyLong) { compare_mul_div<hfp64>(false, kSeed + 12); }
TEST(HfpModel, DivideShort) { compare_mul_div<hfp32>(true, kSeed + 13); }
TEST(HfpModel, DivideLong) { compare_mul_div<hfp64>(true, kSeed + 14); }

template <class H>
void compare_sqrt(std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  Tally t{std::string("sqrt") + (D == 6 ? " short" : " long"), D};
  for (long i = 0; i < kPairs; ++i) {
    const Word a = draw.sqrt_operand();
    const Result m = model.sqrt(a);
    const Result e = observe([&] { return Word(fl::sqrt_exact_truncated(operand<H>(a)).bits()); });
    t.check(e, m, [&] { return "a=" + hex(a, D); });
  }
  EXPECT_EQ(t.mismatches, 0);
  EXPECT_GT(t.invalid, 1000);  // negative operands
  EXPECT_GT(t.zero, 1000);
}

TEST(HfpModel, SqrtShort) { compare_sqrt<hfp32>(kSeed + 21); }
TEST(HfpModel, SqrtLong) { compare_sqrt<hfp64>(kSeed + 22); }

template <class H>
void compare_order(std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  long n = 0, mismatches = 0, equal = 0;
  mpz_t v;
  mpz_init(v);
  for (long i = 0; i < kPairs; ++i) {
    const auto [a, b] = draw.add_pair();
    const int c = model.compare(a, b);
    const H x = operand<H>(a), y = operand<H>(b);
    const bool ok = (x < y) == (c < 0) && (x > y) == (c > 0) && (x <= y) == (c <= 0) &&
                    (x >= y) == (c >= 0) && (x == y) == (c == 0);
    // Negation and abs are exact: the words of -a and |a| from a's exact value.
    const long k = model.value_of(a, v);
    mpz_neg(v, v);
    const Word negated = model.encode(v, k, false).word;
    mpz_abs(v, v);
    const Word absolute = model.encode(v, k, false).word;
    const bool sign_ok = Word((-x).bits()) == negated && Word(abs(x).bits()) == absolute;
    ++n;
    equal += c == 0;
    if ((!ok || !sign_ok) && ++mismatches <= 10)
      std::printf("MISMATCH compare/negate/abs a=%s b=%s: model sign %d, -a %s, |a| %s\n",
                  hex(a, D).c_str(), hex(b, D).c_str(), c, hex(negated, D).c_str(),
                  hex(absolute, D).c_str());
  }
  mpz_clear(v);
  std::printf("compare, negate, abs %s: %ld compared, %ld mismatches (%ld equal)\n",
              D == 6 ? "short" : "long", n, mismatches, equal);
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(equal, 1000);
}

/// Integers (the variants' T(0), T(1), ...): exact in the format, or rejected.
template <class H>
void compare_integers(std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  long n = 0, mismatches = 0, exact = 0;
  mpz_t v, back;
  mpz_inits(v, back, nullptr);
  for (long i = 0; i < kPairs; ++i) {
    const std::uint64_t r = draw.bits();
    long long x = 0;
    switch (draw.below(4)) {
      case 0:
        x = static_cast<long long>(r % 2001) - 1000;
        break;
      case 1:
        x = static_cast<std::int32_t>(r);
        break;
      case 2:  // few significant digits, anywhere in the word: exact
        x = static_cast<long long>((r >> (4 * draw.below(16))) << (4 * draw.below(16)));
        break;
      default:
        x = static_cast<long long>(r);
    }
    mpz_set_si(v, x);
    const Result m = model.encode(v, 0, false);
    const long k = model.value_of(m.word, back);
    // Exact iff the truncated word's value back 2^k is x itself.
    if (k >= 0)
      mpz_mul_2exp(back, back, static_cast<mp_bitcnt_t>(k));
    else
      mpz_mul_2exp(v, v, static_cast<mp_bitcnt_t>(-k));
    const bool representable = mpz_cmp(back, v) == 0;
    bool rejected = false;
    Word word = 0;
    try {
      word = Word(H(x).bits());
    } catch (const std::invalid_argument&) {
      rejected = true;
    }
    ++n;
    exact += representable;
    const bool ok = representable ? (!rejected && word == m.word) : rejected;
    if (!ok && ++mismatches <= 10)
      std::printf("MISMATCH integer %lld: emulator %s, model %s\n", x,
                  rejected ? "rejected" : hex(word, D).c_str(),
                  representable ? hex(m.word, D).c_str() : "not exact");
  }
  mpz_clears(v, back, nullptr);
  std::printf("integers %s: %ld compared, %ld mismatches (%ld exact)\n", D == 6 ? "short" : "long",
              n, mismatches, exact);
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(exact, kPairs / 4);
  EXPECT_LT(exact, kPairs);
}

TEST(HfpModel, IntegersShort) { compare_integers<hfp32>(kSeed + 35); }
TEST(HfpModel, IntegersLong) { compare_integers<hfp64>(kSeed + 36); }

TEST(HfpModel, CompareShort) { compare_order<hfp32>(kSeed + 31); }
TEST(HfpModel, CompareLong) { compare_order<hfp64>(kSeed + 32); }

/// Doubles: the HFP range and beyond, every bit pattern sometimes, and values at and next
/// to the short format's ties (a double holds every short tie exactly).
double draw_double(Draw& draw) {
  const unsigned r = draw.below(4);
  std::uint64_t bits = draw.bits();
  if (r == 0) {
    const std::uint64_t field = 1023 - 270 + draw.below(531);
    bits = (bits & 0x800FFFFFFFFFFFFFull) | (field << 52);
  } else if (r == 2 || r == 3) {
    Draw& d = draw;
    const std::uint64_t f = (std::uint64_t(1) << 20) + d.bits() % (std::uint64_t(15) << 20);
    const int k = 4 * (static_cast<int>(d.below(128)) - 64 - 6);
    double x = r == 2 ? std::ldexp(static_cast<double>(2 * f + 1), k - 1)
                      : std::ldexp(static_cast<double>(f), k);
    const unsigned nudge = d.below(3);
    if (nudge == 1) x = std::nextafter(x, 0.0);
    if (nudge == 2) x = std::nextafter(x, 1e300);
    return d.below(2) ? -x : x;
  }
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

/// Long doubles likewise, at and next to the long format's ties (57 bits fit in 64).
long double draw_long_double(Draw& draw) {
  const unsigned r = draw.below(4);
  if (r <= 1) {
    const std::uint64_t mant = draw.bits() | (std::uint64_t(1) << 63);
    const int e = r == 0 ? static_cast<int>(draw.below(531)) - 270
                         : static_cast<int>(draw.below(32760)) - 16380;
    const long double x = std::ldexp(static_cast<long double>(mant), e - 63);
    return draw.below(2) ? -x : x;
  }
  const std::uint64_t f = (std::uint64_t(1) << 52) + draw.bits() % (std::uint64_t(15) << 52);
  const int k = 4 * (static_cast<int>(draw.below(128)) - 64 - 14);
  long double x = r == 2 ? std::ldexp(static_cast<long double>(2 * f + 1), k - 1)
                         : std::ldexp(static_cast<long double>(f), k);
  const unsigned nudge = draw.below(3);
  if (nudge == 1) x = std::nextafter(x, 0.0L);
  if (nudge == 2) x = std::nextafter(x, 1e300L);
  return draw.below(2) ? -x : x;
}

std::string print_bits(const void* p, std::size_t n) {
  std::string s = "bits=";
  char buf[4];
  for (std::size_t i = n; i-- > 0;) {
    std::snprintf(buf, sizeof buf, "%02X", static_cast<const unsigned char*>(p)[i]);
    s += buf;
  }
  return s;
}

template <class H>
void compare_binary(std::uint64_t seed) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  for (const ConstantPolicy policy : {ConstantPolicy::truncate, ConstantPolicy::round}) {
    PolicyScope scope({AddPolicy::guard_digit, policy});
    const bool round = policy == ConstantPolicy::round;
    const std::string suffix =
        std::string(" ") + std::string(fl::name(policy)) + (D == 6 ? " short" : " long");
    {
      Tally t{"from double" + suffix, D};
      for (long i = 0; i < kPairs / 2; ++i) {
        const double x = draw_double(draw);
        const Result m = model.from_double(x, round);
        const Result e = observe([&] { return Word(H(x).bits()); });
        t.check(e, m, [&] { return print_bits(&x, sizeof x); });
      }
      EXPECT_EQ(t.mismatches, 0);
      EXPECT_GT(t.overflow, 1000);
      EXPECT_GT(t.underflow, 1000);
    }
    {
      Tally t{"from long double" + suffix, D};
      for (long i = 0; i < kPairs / 2; ++i) {
        const long double x = draw_long_double(draw);
        const Result m = model.from_long_double(x, round);
        const Result e = observe([&] { return Word(H(x).bits()); });
        t.check(e, m, [&] { return print_bits(&x, 10); });
      }
      EXPECT_EQ(t.mismatches, 0);
      EXPECT_GT(t.overflow, 1000);
      EXPECT_GT(t.underflow, 1000);
    }
  }
}

TEST(HfpModel, FromBinaryShort) { compare_binary<hfp32>(kSeed + 41); }
TEST(HfpModel, FromBinaryLong) { compare_binary<hfp64>(kSeed + 42); }

/// Decimal literals: random digit strings over and past the HFP range, exact values of
/// words, exact ties between adjacent words, and a far decimal digit either side of a tie.
std::string draw_decimal(Draw& draw, Model& model) {
  const int D = model.digits();
  const unsigned r = draw.below(4);
  std::string s = draw.below(2) ? "-" : "";
  if (r == 0) {
    const int n = 1 + static_cast<int>(draw.below(40));
    const int point = static_cast<int>(draw.below(static_cast<unsigned>(n + 1)));
    const unsigned style = draw.below(3);
    for (int i = 0; i < n; ++i) {
      if (i == point && i > 0) s += '.';
      s += static_cast<char>('0' + (style == 0   ? draw.below(10)
                                    : style == 1 ? (draw.below(4) ? 9 : draw.below(10))
                                                 : (draw.below(4) ? 0 : draw.below(10))));
    }
    if (draw.below(2)) s += "e" + std::to_string(static_cast<int>(draw.below(180)) - 95);
    return s;
  }
  Draw& d = draw;
  const Word f = d.min() + d.bits() % (d.limit() - d.min());
  const long k = 4 * (static_cast<long>(d.below(128)) - 64 - D);
  mpz_t n;
  mpz_init_set_ui(n, static_cast<unsigned long>(r == 1 ? f : 2 * f + 1));
  const long kk = r == 1 ? k : k - 1;
  if (r == 3) {  // (tie * 10^5 +- 1) * 10^-5: a far digit either side of the tie
    std::string tie = Model::decimal(n, kk);
    const std::size_t e = tie.find('e');
    const long exp10 = std::stol(tie.substr(e + 1));
    mpz_set_str(n, tie.substr(0, e).c_str(), 10);
    mpz_mul_ui(n, n, 100000);
    if (d.below(2))
      mpz_add_ui(n, n, 1);
    else
      mpz_sub_ui(n, n, 1);
    std::string digits(mpz_sizeinbase(n, 10) + 2, '\0');
    mpz_get_str(digits.data(), 10, n);
    digits.resize(std::strlen(digits.c_str()));
    mpz_clear(n);
    return s + digits + "e" + std::to_string(exp10 - 5);
  }
  s += Model::decimal(n, kk);
  mpz_clear(n);
  return s;
}

template <class H>
void compare_decimal(std::uint64_t seed, long count) {
  constexpr int D = H::digits;
  Model model(D);
  Draw draw(D, seed);
  for (const ConstantPolicy policy : {ConstantPolicy::truncate, ConstantPolicy::round}) {
    PolicyScope scope({AddPolicy::guard_digit, policy});
    Tally t{std::string("from decimal ") + std::string(fl::name(policy)) +
                (D == 6 ? " short" : " long"),
            D};
    for (long i = 0; i < count; ++i) {
      const std::string text = draw_decimal(draw, model);
      const Result m = model.from_decimal(text, policy == ConstantPolicy::round);
      const Result e = observe([&] { return Word(H(text).bits()); });
      t.check(e, m, [&] { return "\"" + text + "\""; });
    }
    EXPECT_EQ(t.mismatches, 0);
    EXPECT_GT(t.overflow, count / 200);
    EXPECT_GT(t.underflow, count / 500);
  }
}

TEST(HfpModel, FromDecimalShort) { compare_decimal<hfp32>(kSeed + 51, kPairs / 2); }
TEST(HfpModel, FromDecimalLong) { compare_decimal<hfp64>(kSeed + 52, kPairs / 2); }

TEST(HfpModel, ShortLongConversions) {
  Model short_model(6), long_model(14);
  Draw s(6, kSeed + 61), l(14, kSeed + 62);
  {
    Tally t{"to_long", 14};
    for (long i = 0; i < kPairs; ++i) {
      const Word a = s.below(64) ? s.operand(s.any()) : 0;
      const Result m = long_model.convert(short_model, a);
      const Result e = observe([&] { return Word(fl::to_long(operand<hfp32>(a)).bits()); });
      t.check(e, m, [&] { return "a=" + hex(a, 6); });
    }
    EXPECT_EQ(t.mismatches, 0);
  }
  {
    Tally t{"to_short", 6};
    for (long i = 0; i < kPairs; ++i) {
      const Word a = l.below(64) ? l.operand(l.any()) : 0;
      const Result m = short_model.convert(long_model, a);
      const Result e = observe([&] { return Word(fl::to_short(operand<hfp64>(a)).bits()); });
      t.check(e, m, [&] { return "a=" + hex(a, 14); });
    }
    EXPECT_EQ(t.mismatches, 0);
  }
}

/// Directed cases: each runs through the same comparison as the random ones, under every
/// policy that could matter, and the fixed vectors hold the model and the emulator to the
/// words FACTS.md gives.
template <class H>
class Directed {
 public:
  static constexpr int D = H::digits;
  Directed() : t_{std::string("directed ") + (D == 6 ? "short" : "long"), D} {}
  ~Directed() { EXPECT_EQ(t_.mismatches, 0); }

  static Word w(long characteristic, bool negative, Word fraction) {
    return (negative ? Word(1) << (D == 6 ? 31 : 63) : 0) | (Word(characteristic) << (4 * D)) |
           fraction;
  }
  static constexpr Word M = Word(1) << (4 * D - 4);    ///< fraction 1/16
  static constexpr Word F = (Word(1) << (4 * D)) - 1;  ///< fraction 1 - 16^-D

  /// a + b, a - b, b + a, b - a, under both add policies.
  void add(Word a, Word b) {
    for (const AddPolicy policy : {AddPolicy::guard_digit, AddPolicy::wide}) {
      PolicyScope scope({policy, ConstantPolicy::truncate});
      for (const bool subtract : {false, true}) {
        for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
          const Result m = model_.add(x, y, subtract, policy == AddPolicy::guard_digit);
          const Result e = observe([&, x = x, y = y] {
            const H p = operand<H>(x), q = operand<H>(y);
            return Word((subtract ? p - q : p + q).bits());
          });
          t_.check(e, m, [&, x = x, y = y] {
            return std::string(subtract ? "subtract " : "add ") + std::string(fl::name(policy)) +
                   " a=" + hex(x, D) + " b=" + hex(y, D);
          });
        }
      }
    }
  }
  void mul_div(Word a, Word b) {
    for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      t_.check(observe([&, x = x, y = y] { return Word((operand<H>(x) * operand<H>(y)).bits()); }),
               model_.multiply(x, y),
               [&, x = x, y = y] { return "multiply a=" + hex(x, D) + " b=" + hex(y, D); });
      t_.check(observe([&, x = x, y = y] { return Word((operand<H>(x) / operand<H>(y)).bits()); }),
               model_.divide(x, y),
               [&, x = x, y = y] { return "divide a=" + hex(x, D) + " b=" + hex(y, D); });
    }
  }
  void root(Word a) {
    t_.check(observe([&] { return Word(fl::sqrt_exact_truncated(operand<H>(a)).bits()); }),
             model_.sqrt(a), [&] { return "sqrt a=" + hex(a, D); });
  }
  void decimal(const std::string& text) {
    for (const ConstantPolicy policy : {ConstantPolicy::truncate, ConstantPolicy::round}) {
      PolicyScope scope({AddPolicy::guard_digit, policy});
      t_.check(observe([&] { return Word(H(text).bits()); }),
               model_.from_decimal(text, policy == ConstantPolicy::round),
               [&] { return "decimal " + std::string(fl::name(policy)) + " \"" + text + "\""; });
    }
  }
  void binary(double x) {
    for (const ConstantPolicy policy : {ConstantPolicy::truncate, ConstantPolicy::round}) {
      PolicyScope scope({AddPolicy::guard_digit, policy});
      t_.check(observe([&] { return Word(H(x).bits()); }),
               model_.from_double(x, policy == ConstantPolicy::round), [&] {
                 return "double " + std::string(fl::name(policy)) + " " + print_bits(&x, sizeof x);
               });
    }
  }
  /// A fixed vector: model and emulator must both give `expected`.
  void vector(const std::string& what, const Result& model, const Result& emulator, Word expected) {
    EXPECT_EQ(model.kind, Kind::value) << what;
    EXPECT_EQ(hex(model.word, D), hex(expected, D)) << "model: " << what;
    EXPECT_EQ(hex(emulator.word, D), hex(expected, D)) << "emulator: " << what;
  }
  Model& model() { return model_; }

 private:
  Model model_{D};
  Tally t_;
};

template <class H>
void directed_arithmetic() {
  using T = Directed<H>;
  constexpr int D = T::D;
  constexpr Word M = T::M, F = T::F;
  auto w = T::w;
  T d;
  const Word one = w(0x41, false, M);
  // Carry out of the leading digit, at mid range and at the top characteristic.
  for (const long c : {0x41L, 0x7FL, 0x00L}) {
    d.add(w(c, false, F), w(c, false, F));
    d.add(w(c, false, M), w(c, false, M));
    d.add(w(c, false, F / 2 + 1), w(c, false, F / 2 + 1));  // 0.8 + 0.8 = 1.0: carry, exact
    for (long s = 0; s <= D + 3; ++s) {  // shifts around the guard digit: D - 1, D, D + 1
      if (c - s < 0) break;
      d.add(w(c, false, F), w(c - s, false, M));
      d.add(w(c, false, F), w(c - s, false, F));
      d.add(w(c, false, M), w(c - s, true, F));  // the guard-digit vector's family
      d.add(w(c, false, M), w(c - s, true, M));
      d.add(w(c, true, M + 1), w(c - s, false, F));
    }
  }
  // Cancellation to zero, and zero operands.
  for (const Word x : {one, w(0x00, false, M), w(0x7F, false, F), w(0x40, false, F - 0x2B),
                       w(0x20, true, M + 0x12345)}) {
    d.add(x, x);
    d.add(x, x ^ w(0, true, 0));
    d.add(x, 0);
  }
  d.add(0, 0);
  // Normalization by 1 .. D-1 digits: (1/16 + 16^(j-D)) - 1/16 at several characteristics,
  // down to where the result's characteristic goes below zero (underflow).
  for (const long c : {0x41L, long(D) - 1, long(D) - 2, 0L, 0x7FL}) {
    for (int j = 0; j < D - 1; ++j) {
      d.add(w(c, false, M + (Word(1) << (4 * j))), w(c, false, M));
      d.add(w(c, false, F), w(c, false, F - (Word(1) << (4 * j))));
    }
    if (c >= 1) d.add(w(c, false, M), w(c - 1, false, F));  // 1/16 - (1/16 - 16^-D-1)
  }
  // Fraction boundaries at 1/16 and 1 against each other.
  for (const Word f : {M, M + 1, F - 1, F})
    for (const Word g : {M, M + 1, F - 1, F}) {
      d.add(w(0x41, false, f), w(0x41, false, g));
      d.add(w(0x41, false, f), w(0x40, false, g));
      d.mul_div(w(0x41, false, f), w(0x41, true, g));
    }
  // Multiply/divide at the exponent limits: 0x60 x 0x60 gives characteristic 128 before
  // normalization; 1/16 x 1/16 normalizes by one digit (127); the smallest value times and
  // over values near 1.
  for (const long c : {0x00L, 0x01L, 0x20L, 0x40L, 0x41L, 0x60L, 0x61L, 0x7EL, 0x7FL})
    for (const long e : {0x00L, 0x40L, 0x41L, 0x42L, 0x5FL, 0x60L, 0x7FL})
      for (const Word f : {M, F})
        for (const Word g : {M, F}) d.mul_div(w(c, false, f), w(e, false, g));
  d.mul_div(one, 0);
  d.mul_div(0, 0);
  d.mul_div(w(0x40, false, 0x5), one);  // not normalized: an invalid operand
  d.add(w(0x40, false, 0x5), one);
  d.add(w(0x00, true, 0), one);  // negative zero is not a true zero
  // Roots at the fraction ends and the exponent limits, and perfect squares.
  for (const long c : {0x00L, 0x01L, 0x02L, 0x40L, 0x41L, 0x42L, 0x7EL, 0x7FL})
    for (const Word f : {M, M + 1, F / 4, F / 4 + 1, F - 1, F}) d.root(w(c, false, f));
  d.root(0);
  d.root(one ^ w(0, true, 0));
  for (const int n : {1, 2, 4, 9, 16, 225, 256, 65536}) d.root(Word(H(n).bits()));
}

TEST(HfpModelDirected, ArithmeticShort) { directed_arithmetic<hfp32>(); }
TEST(HfpModelDirected, ArithmeticLong) { directed_arithmetic<hfp64>(); }

template <class H>
void directed_conversions() {
  using T = Directed<H>;
  constexpr Word M = T::M, F = T::F;
  T d;
  for (const char* text : {"0",
                           "-0",
                           "0.0",
                           "1",
                           "-1",
                           "+1",
                           ".5",
                           "5.",
                           "0.1",
                           "1e-79",
                           "5.4e-79",
                           "5.3e-79",
                           "7.2e75",
                           "7.3e75",
                           "1E5",
                           "3.14159265358979323846264338327950288",
                           "0.999997378244306374181477265823049585",
                           "",
                           "-",
                           "1.2.3",
                           "1e",
                           "x1",
                           "1 ",
                           " 1",
                           "1e+5",
                           "0x10",
                           "1@5",
                           "1e-",
                           ".",
                           "1.e5",
                           "-.5",
                           "e5",
                           "1e5e",
                           "1e5 ",
                           "inf",
                           "nan"})
    d.decimal(text);
  // The largest and smallest values, and the ties just inside and outside them: truncation
  // stays in range, rounding half up can overflow or rise out of underflow.
  mpz_t n;
  mpz_init(n);
  for (const Word edge : {T::w(0x7F, false, F), T::w(0x00, false, M), T::w(0x00, false, F)}) {
    const long k = d.model().value_of(edge, n);
    d.decimal(Model::decimal(n, k));
    mpz_mul_2exp(n, n, 1);
    mpz_add_ui(n, n, 1);
    d.decimal(Model::decimal(n, k - 1));  // edge + half a unit
    mpz_sub_ui(n, n, 2);
    d.decimal(Model::decimal(n, k - 1));  // edge - half a unit
  }
  mpz_clear(n);
  for (const double x :
       {0.0, -0.0, 1.0, 0.1, -0.1, 1e300, -1e-300, 4.9e-324, std::ldexp(1.0, 252),
        std::ldexp(1.0 - std::ldexp(1.0, -25), 252), std::ldexp(1.0 - std::ldexp(1.0, -57), 252),
        std::ldexp(1.0, -260), std::ldexp(1.0, -261), std::ldexp(1.0 - std::ldexp(1.0, -30), -260),
        std::ldexp(1.0 + std::ldexp(1.0, -24), 0), std::ldexp(1.0 + std::ldexp(1.0, -21), 0),
        HUGE_VAL, -HUGE_VAL, std::nan("")})
    d.binary(x);
}

TEST(HfpModelDirected, ConversionsShort) { directed_conversions<hfp32>(); }
TEST(HfpModelDirected, ConversionsLong) { directed_conversions<hfp64>(); }

TEST(HfpModelDirected, FixedVectors) {
  Directed<hfp32> s;
  Directed<hfp64> l;
  auto dec32 = [&](const std::string& text, ConstantPolicy p, Word expected) {
    PolicyScope scope({AddPolicy::guard_digit, p});
    s.vector(text, s.model().from_decimal(text, p == ConstantPolicy::round),
             observe([&] { return Word(hfp32(text).bits()); }), expected);
  };
  const ConstantPolicy trunc = ConstantPolicy::truncate, round = ConstantPolicy::round;
  dec32("1", trunc, 0x41100000);
  dec32("3.14159265358979323846264338327950288", trunc, 0x413243F6);
  dec32("3.14159265358979323846264338327950288", round, 0x413243F7);
  dec32("0.1", trunc, 0x40199999);
  dec32("0.1", round, 0x4019999A);
  dec32("1.41421356237309504880168872420969808", trunc, 0x4116A09E);
  dec32("0.999997378244306374181477265823049585", trunc, 0x40FFFFD4);  // TOL12(STS-1)
  s.vector("sqrt 2", s.model().sqrt(0x41200000),
           observe([] { return Word(fl::sqrt_exact_truncated(hfp32(2)).bits()); }), 0x4116A09E);
  s.vector("1/3", s.model().divide(0x41100000, 0x41300000),
           observe([] { return Word((hfp32(1) / hfp32(3)).bits()); }), 0x40555555);
  // The guard-digit example: X'41100000' - X'3FFFFFFF'.
  s.vector("guard digit", s.model().add(0x41100000, 0x3FFFFFFF, true, true), observe([] {
             return Word((hfp32::from_bits(0x41100000) - hfp32::from_bits(0x3FFFFFFF)).bits());
           }),
           0x40F00001);
  {
    PolicyScope wide({AddPolicy::wide, ConstantPolicy::truncate});
    s.vector("wide", s.model().add(0x41100000, 0x3FFFFFFF, true, false), observe([] {
               return Word((hfp32::from_bits(0x41100000) - hfp32::from_bits(0x3FFFFFFF)).bits());
             }),
             0x40F00000);
    l.vector(
        "wide long", l.model().add(0x4110000000000000, 0x3FFFFFFFFFFFFFFF, true, false),
        observe([] {
          return Word(
              (hfp64::from_bits(0x4110000000000000) - hfp64::from_bits(0x3FFFFFFFFFFFFFFF)).bits());
        }),
        0x40F0000000000000);
  }
  l.vector(
      "guard digit long", l.model().add(0x4110000000000000, 0x3FFFFFFFFFFFFFFF, true, true),
      observe([] {
        return Word(
            (hfp64::from_bits(0x4110000000000000) - hfp64::from_bits(0x3FFFFFFFFFFFFFFF)).bits());
      }),
      0x40F0000000000001);
  {
    PolicyScope p({AddPolicy::guard_digit, trunc});
    l.vector("0.1 long", l.model().from_decimal("0.1", false),
             observe([] { return Word(hfp64("0.1").bits()); }), 0x4019999999999999);
  }
  {
    PolicyScope p({AddPolicy::guard_digit, round});
    l.vector("0.1 long rounded", l.model().from_decimal("0.1", true),
             observe([] { return Word(hfp64("0.1").bits()); }), 0x401999999999999A);
  }
}

}  // namespace
