#pragma once
// What the emulator's bit-exactness tests share: an operation's observed outcome (its word,
// or the exception it took, and the events it counted), a tally that prints replayable
// mismatches, and the operand pairs they draw (tests/flight/test_hfp_fast.cpp,
// test_hfp_lanes.cpp).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

#include "flight/hfp.hpp"

namespace dpcheck::flight::testing {

namespace fl = dpcheck::flight;
using Word = std::uint64_t;

/// What one operation did: its word, or the exception it took, and the events it counted.
struct Outcome {
  enum class Kind { value, overflow, divide_by_zero, invalid } kind = Kind::value;
  Word word = 0;
  std::uint64_t underflow = 0, significance = 0;
  bool operator==(const Outcome&) const = default;
};

template <class F>
inline Outcome observe(F&& f) {
  fl::events() = {};
  Outcome o;
  try {
    o.word = f().bits();
  } catch (const fl::ExponentOverflow&) {
    o.kind = Outcome::Kind::overflow;
  } catch (const fl::DivideByZero&) {
    o.kind = Outcome::Kind::divide_by_zero;
  } catch (const fl::InvalidOperand&) {
    o.kind = Outcome::Kind::invalid;
  }
  o.underflow = fl::events().underflow;
  o.significance = fl::events().significance;
  return o;
}

/// Whether this is a test's long run (DPCHECK_LONG=1 in the environment, as
/// dpcheck_add_long_run registers it): draw ten times as many operands.
inline bool long_run() {
  const char* v = std::getenv("DPCHECK_LONG");
  return v != nullptr && std::string(v) == "1";
}

inline std::string hex(Word w, int digits) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "X'%0*llX'", digits == 6 ? 8 : 16,
                static_cast<unsigned long long>(w));
  return buf;
}

inline std::string describe(const Outcome& o, int digits) {
  switch (o.kind) {
    case Outcome::Kind::overflow:
      return "ExponentOverflow";
    case Outcome::Kind::divide_by_zero:
      return "DivideByZero";
    case Outcome::Kind::invalid:
      return "InvalidOperand";
    case Outcome::Kind::value:
      break;
  }
  return hex(o.word, digits) + " (underflow " + std::to_string(o.underflow) + ", significance " +
         std::to_string(o.significance) + ")";
}

/// Counts of one run, and what it reached (so a run that never overflows says so).
struct Tally {
  std::string name;
  int digits;
  long n = 0, mismatches = 0, overflow = 0, underflow = 0, significance = 0, zero = 0;

  void check(const Outcome& fast, const Outcome& reference, Word a, Word b) {
    ++n;
    if (reference.kind == Outcome::Kind::overflow) ++overflow;
    underflow += reference.underflow != 0;
    significance += reference.significance != 0;
    zero += reference.kind == Outcome::Kind::value && reference.word == 0;
    if (fast == reference) return;
    if (++mismatches <= 10)
      std::printf("MISMATCH %s %s %s: fast %s, reference %s\n", name.c_str(),
                  hex(a, digits).c_str(), hex(b, digits).c_str(), describe(fast, digits).c_str(),
                  describe(reference, digits).c_str());
  }
  ~Tally() {
    std::printf(
        "%s: %ld compared, %ld mismatches (overflow %ld, underflow %ld, significance %ld, "
        "true zero %ld)\n",
        name.c_str(), n, mismatches, overflow, underflow, significance, zero);
    std::fflush(stdout);
  }
};

/// Operand pairs. Half the draws put both characteristics anywhere in 0..127; the rest
/// cluster them (equal, or apart by up to D + 3 digits, at the middle or the ends of the
/// range), a quarter of those with close fractions, so that sums cancel.
class Draw {
 public:
  Draw(int digits, std::uint64_t seed) : d_(digits), rng_(seed) {}

  Word fraction() {
    const Word limit = Word(1) << (4 * d_), min = limit >> 4;
    switch (below(4)) {
      case 0: {  // every digit 0, F or random
        Word f = 0;
        for (int i = 0; i < d_; ++i) {
          const unsigned pick = below(3);
          f = (f << 4) | (pick == 0 ? 0 : pick == 1 ? 15 : below(16));
        }
        return f < min ? f | (Word(1 + below(15)) << (4 * d_ - 4)) : f;
      }
      case 1: {  // within a few units of 1/16 or of 1
        const Word small = rng_() % (Word(1) << (4 * below(3)));
        return below(2) ? min + small : limit - 1 - small;
      }
      default:
        return min + rng_() % (limit - min);
    }
  }
  Word word(unsigned characteristic, Word fraction) {
    const Word sign = below(2) ? Word(1) << (d_ == 6 ? 31 : 63) : 0;
    return sign | (Word(characteristic & 0x7f) << (4 * d_)) | fraction;
  }
  std::pair<Word, Word> pair() {
    if (below(64) == 0) {  // a true zero operand
      const Word w = word(below(128), fraction());
      return below(2) ? std::pair<Word, Word>{0, w} : std::pair<Word, Word>{w, 0};
    }
    if (below(2)) return {word(below(128), fraction()), word(below(128), fraction())};
    const unsigned diff = below(static_cast<unsigned>(d_ + 4));
    unsigned ca = below(4) != 0 ? 0x30 + below(33)
                                : (below(2) ? below(static_cast<unsigned>(d_ + 4))
                                            : 127 - below(static_cast<unsigned>(d_ + 4)));
    if (ca < diff) ca = diff;
    const Word fa = fraction();
    Word fb = fraction();
    if (below(4) == 0) {  // close fractions: cancellation to a few digits or to zero
      const Word limit = Word(1) << (4 * d_);
      const Word delta = rng_() % (Word(1) << (4 * below(static_cast<unsigned>(d_))));
      fb = below(2) ? fa + delta : fa - delta;
      if (fb >= limit || fb < (limit >> 4)) fb = fa;
      if (below(2)) return {word(ca, fa), word(ca, fb)};
      // 0.1xxx 16^c against 0.Fyyy 16^(c-1): the carry-less borrow across a digit
      if (ca > 0)
        return {word(ca, (limit >> 4) + delta % (limit >> 4)), word(ca - 1, limit - 1 - delta)};
    }
    Word a = word(ca, fa), b = word(ca - diff, fb);
    if (below(2)) std::swap(a, b);
    return {a, b};
  }

 private:
  unsigned below(unsigned n) { return static_cast<unsigned>(rng_() % n); }
  int d_;
  std::mt19937_64 rng_;
};

}  // namespace dpcheck::flight::testing
