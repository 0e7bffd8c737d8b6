// The long format's LOS decisions in lanes (flight/hfp_long_lanes.hpp) held to the scalar
// routines, on both widths (AVX-512 where the processor has it, and Path::avx2):
// - every enclosure an element is settled with contains the scalar routine's value, component
//   by component, exactly (compared in binary128);
// - every settled decision, and the pair's significance and underflow events, are the scalar
//   pipeline's, and no settled pair takes an interrupt there;
// for the four LOS pipelines (raw or unitized end points, inner- or cross-product test), under
// both add policies, both square roots and both UNIT models: LOS pairs through the DP matrices
// (10^6 pairs a pipeline in the default policy, 10^5 in each other; 10^7 and 10^6 in the long
// run), one matrix a pair, words over the whole range around the lanes' window (zeros,
// unnormalized words, characteristics X'2C'..X'54'), and directed cases: thresholds equal to the
// scalar value (where deciding by the binary64 value alone is wrong, counted), zero components,
// equal vectors (a zero cross product), and DSQRT arguments whose residual is zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "flight/halsrt.hpp"
#include "flight/hfp_long_lanes.hpp"
#include "tests/flight/hfp_pairs.hpp"

namespace {

namespace fl = dpcheck::flight;
namespace ln = dpcheck::flight::lanes;
using fl::hfp64;
using ln::Mat3d;
using ln::Vec3d;
__extension__ typedef __float128 Quad;

const long kPairs = fl::testing::long_run() ? 10'000'000 : 1'000'000;
constexpr const char* kTol12 = "0.999997378244306";

enum class Ends { raw, unitized };
enum class LosTest { inner, cross };

const char* name(Ends e) { return e == Ends::raw ? "raw" : "unitized"; }
const char* name(LosTest t) { return t == LosTest::inner ? "inner" : "cross"; }

/// Pairs and their matrices: one for every pair, or one a pair.
struct Data {
  std::vector<Mat3d> m;
  std::vector<Vec3d> u, v;
};

Mat3d dp_matrix(double delta, bool exact) {
  Mat3d m;
  const hfp64 c = exact ? hfp64(std::cos(delta)) : hfp64(1);
  const hfp64 s = exact ? hfp64(std::sin(delta)) : hfp64(delta);
  m << c, -s, hfp64(0), s, c, hfp64(0), hfp64(0), hfp64(0), hfp64(1);
  return m;
}

/// Unit vectors and partners moved by up to 1.45 acos(TOL12) a component (about half of them
/// accepted by either test); `each`: a matrix a pair, the DP matrix times a rotation about z.
Data los_pairs(std::size_t n, std::uint64_t seed, bool exact, bool each) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double spread = 1.45 * std::acos(std::stod(kTol12));
  Data d;
  const double deltas[] = {0.002, 0.00001, 0.05};
  d.m.push_back(dp_matrix(0.002, exact));
  for (std::size_t i = 0; i < n; ++i) {
    double a[3] = {g(rng), g(rng), g(rng)}, b[3];
    const double r = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& x : a) x /= r;
    for (int k = 0; k < 3; ++k) b[k] = a[k] + spread * uni(rng);
    const double s = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    d.u.emplace_back(hfp64(a[0]), hfp64(a[1]), hfp64(a[2]));
    d.v.emplace_back(hfp64(b[0] / s), hfp64(b[1] / s), hfp64(b[2] / s));
    if (each) {
      const double t = uni(rng);
      Mat3d rz;
      rz << hfp64(std::cos(t)), hfp64(-std::sin(t)), hfp64(0), hfp64(std::sin(t)),
          hfp64(std::cos(t)), hfp64(0), hfp64(0), hfp64(0), hfp64(1);
      const Mat3d chain = dp_matrix(deltas[i % 3], exact) * rz;
      if (i == 0) d.m.clear();
      d.m.push_back(chain);
    }
  }
  return d;
}

/// Words around and beyond the lanes' window: characteristics X'2C'..X'54', either sign, a
/// fraction whose first digit may be zero (unnormalized), a true zero one word in 16 and a
/// negative zero (X'80..0') one in 64; a matrix a pair of the same words, or the DP matrix.
Data wild_pairs(std::size_t n, std::uint64_t seed, bool each) {
  std::mt19937_64 rng(seed);
  auto word = [&] {
    const std::uint64_t r = rng();
    if (r % 16 == 0) return hfp64();
    if (r % 64 == 1) return hfp64::raw(std::uint64_t{1} << 63);
    const std::uint64_t c = 0x2C + (rng() % 41);
    std::uint64_t f = rng() & 0x00FFFFFFFFFFFFFFull;
    if (rng() % 8 != 0) f |= std::uint64_t{1} << 52;  // mostly normalized
    return hfp64::raw((rng() & (std::uint64_t{1} << 63)) | c << 56 | f);
  };
  Data d;
  d.m.push_back(dp_matrix(0.002, false));
  for (std::size_t i = 0; i < n; ++i) {
    d.u.emplace_back(word(), word(), word());
    d.v.emplace_back(word(), word(), word());
    if (each) {
      if (i == 0) d.m.clear();
      Mat3d m;
      for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = word();
      d.m.push_back(m);
    }
  }
  return d;
}

/// One pair through the scalar routines, as the variants compose them: its decision, events
/// and interrupt, and its end points.
struct Scalar {
  bool accepted = false, interrupted = false;
  std::uint64_t significance = 0, underflow = 0;
  Vec3d a, b;
};

Scalar scalar(const Mat3d& m, const Vec3d& u, const Vec3d& v, Ends ends, LosTest test, hfp64 t) {
  Scalar s;
  fl::events() = {};
  try {
    s.a = m * u;
    s.b = m * v;
    if (ends == Ends::unitized) s.a = fl::hal_unit(s.a), s.b = fl::hal_unit(s.b);
    s.accepted = test == LosTest::inner
                     ? s.a.dot(s.b) > t
                     : fl::hal_abval(fl::hal_cross(s.a, s.b)) < t && s.a.dot(s.b) > hfp64();
  } catch (const fl::ExponentOverflow&) {
    s.interrupted = true;
  } catch (const fl::DivideByZero&) {
    s.interrupted = true;
  }
  s.significance = fl::events().significance;
  s.underflow = fl::events().underflow;
  return s;
}

/// What the lanes did with a set of pairs against the scalar routines.
struct Tally {
  long pairs = 0, settled = 0, wrong_decision = 0, wrong_events = 0, interrupted = 0, outside = 0,
       events = 0;
  double widest = 0;  ///< the largest radius, relative to its vector's largest component
};

bool contains(hfp64 h, double f, double r) {
  const Quad d = static_cast<Quad>(static_cast<long double>(h)) - static_cast<Quad>(f);
  return (d < 0 ? -d : d) <= static_cast<Quad>(r);
}

constexpr std::size_t kChunk = 4096;

/// One width's lanes over a chunk of pairs: the enclosures, decisions, events and open marks.
struct Lanes {
  std::vector<double> col = std::vector<double>(12 * kChunk);
  std::vector<std::uint8_t> events = std::vector<std::uint8_t>(kChunk),
                            open = std::vector<std::uint8_t>(kChunk),
                            decided = std::vector<std::uint8_t>(kChunk);
  ln::Enclosures eu{}, ev{};

  /// The stages on pairs [at, at + n) of d (n <= kChunk).
  void run(const Data& d, std::size_t at, std::size_t n, Ends ends, LosTest test, hfp64 t,
           ln::Path path) {
    std::fill_n(events.begin(), n, std::uint8_t{0});
    std::fill_n(open.begin(), n, std::uint8_t{0});
    auto c = [&](int k) { return col.data() + static_cast<std::size_t>(k) * kChunk; };
    eu = {c(0), c(1), c(2), c(3), c(4), c(5), events.data(), open.data()};
    ev = {c(6), c(7), c(8), c(9), c(10), c(11), events.data(), open.data()};
    const auto m = matrices(d, at, n);
    const std::span<const Vec3d> u = std::span<const Vec3d>(d.u).subspan(at, n);
    const std::span<const Vec3d> v = std::span<const Vec3d>(d.v).subspan(at, n);
    ln::enclose_matvec(m, u, eu, path);
    ln::enclose_matvec(m, v, ev, path);
    if (ends == Ends::unitized) ln::enclose_unit(eu, n, path), ln::enclose_unit(ev, n, path);
    const std::span<std::uint8_t> out = std::span(decided).first(n);
    if (test == LosTest::inner)
      ln::decide_dot(eu, ev, t, out, events.data(), open.data(), path);
    else
      ln::decide_cross(eu, ev, t, out, events.data(), open.data(), path);
  }

  static std::span<const Mat3d> matrices(const Data& d, std::size_t at, std::size_t n) {
    return d.m.size() == 1 ? std::span<const Mat3d>(d.m)
                           : std::span<const Mat3d>(d.m).subspan(at, n);
  }

  /// Pair i of the chunk, settled, against its scalar outcome.
  void compare(std::size_t i, const Scalar& s, Tally& tally) const {
    ++tally.settled;
    tally.interrupted += s.interrupted ? 1 : 0;
    tally.wrong_decision += s.accepted != (decided[i] != 0) ? 1 : 0;
    tally.wrong_events += s.significance != events[i] || s.underflow != 0 ? 1 : 0;
    tally.events += static_cast<long>(events[i]);
    const ln::Enclosures* e[2] = {&eu, &ev};
    const Vec3d* h[2] = {&s.a, &s.b};
    for (int w = 0; w < 2; ++w) {
      const double f[3] = {e[w]->x[i], e[w]->y[i], e[w]->z[i]};
      const double r[3] = {e[w]->rx[i], e[w]->ry[i], e[w]->rz[i]};
      const double size = std::max({std::fabs(f[0]), std::fabs(f[1]), std::fabs(f[2])});
      for (int k = 0; k < 3; ++k) {
        tally.outside += contains((*h[w])(k), f[k], r[k]) ? 0 : 1;
        if (size > 0) tally.widest = std::max(tally.widest, r[k] / size);
      }
    }
  }

  /// The binary64 value the test compares, from the enclosures' centres alone (no radius).
  double centre(std::size_t i, LosTest test) const {
    const double a[3] = {eu.x[i], eu.y[i], eu.z[i]}, b[3] = {ev.x[i], ev.y[i], ev.z[i]};
    if (test == LosTest::inner) return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
    const double c[3] = {b[2] * a[1] - b[1] * a[2], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]};
    return std::sqrt((c[2] * c[2] + c[1] * c[1]) + c[0] * c[0]);
  }
};

/// Every width of `paths` over d, each settled pair against the scalar routines (formed once a
/// pair for all widths): a tally a width.
std::vector<Tally> run(const Data& d, Ends ends, LosTest test, hfp64 t,
                       const std::vector<ln::Path>& paths) {
  std::vector<Tally> tallies(paths.size());
  std::vector<Lanes> lanes(paths.size());
  for (std::size_t at = 0; at < d.u.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, d.u.size() - at);
    for (std::size_t p = 0; p < paths.size(); ++p) lanes[p].run(d, at, n, ends, test, t, paths[p]);
    const auto m = Lanes::matrices(d, at, n);
    for (std::size_t i = 0; i < n; ++i) {
      bool any = false;
      for (std::size_t p = 0; p < paths.size(); ++p) {
        ++tallies[p].pairs;
        any = any || lanes[p].open[i] == 0;
      }
      if (!any) continue;
      const Scalar s = scalar(m.size() == 1 ? m[0] : m[i], d.u[at + i], d.v[at + i], ends, test, t);
      for (std::size_t p = 0; p < paths.size(); ++p)
        if (lanes[p].open[i] == 0) lanes[p].compare(i, s, tallies[p]);
    }
  }
  return tallies;
}

/// One width over all of d (at most kChunk pairs), its lanes kept for the caller to read.
Tally run_one(const Data& d, Ends ends, LosTest test, hfp64 t, ln::Path path, Lanes& lanes) {
  Tally tally;
  lanes.run(d, 0, d.u.size(), ends, test, t, path);
  for (std::size_t i = 0; i < d.u.size(); ++i) {
    ++tally.pairs;
    if (lanes.open[i] == 0)
      lanes.compare(i,
                    scalar(Lanes::matrices(d, 0, d.u.size())[d.m.size() == 1 ? 0 : i], d.u[i],
                           d.v[i], ends, test, t),
                    tally);
  }
  return tally;
}

hfp64 threshold(LosTest test) {
  const hfp64 c(kTol12);
  return test == LosTest::inner ? c : fl::sqrt_exact_truncated(hfp64(1) - c * c);
}

std::string label(Ends e, LosTest t, ln::Path p, const fl::Policy& pol) {
  return std::string(name(e)) + "/" + name(t) + (p == ln::Path::avx2 ? " avx2" : " widest") +
         ", add " + std::string(fl::name(pol.add)) + ", sqrt " + std::string(fl::name(pol.sqrt)) +
         ", unit " + std::string(fl::name(pol.unit));
}

void expect_clean(const Tally& t, const std::string& what) {
  std::printf("%s: %ld pairs, %ld settled (%.3f %%), %ld events counted, widest radius 2^%.1f\n",
              what.c_str(), t.pairs, t.settled, 100.0 * t.settled / std::max(1L, t.pairs), t.events,
              t.widest > 0 ? std::log2(t.widest) : -1074.0);
  EXPECT_EQ(t.wrong_decision, 0) << what;
  EXPECT_EQ(t.wrong_events, 0) << what;
  EXPECT_EQ(t.interrupted, 0) << what;
  EXPECT_EQ(t.outside, 0) << what;
}

/// Unitized end points with the cross-product test, under DSQRT as coded: the unit vectors'
/// 2^-30 carries into the cross product's sum of squares as about 2^-19 of it, wider than the
/// short format's spacing (2^-24), so the check for a zero DSQRT residual leaves nearly every pair
/// to the scalar routines (a combination of pieces no memo design uses; correct, and slow).
bool settles_few(Ends ends, LosTest test) {
  return ends == Ends::unitized && test == LosTest::cross &&
         fl::policy().sqrt == fl::SqrtModel::as_coded;
}

/// The widths this processor has: automatic (the widest), and AVX2 where that is narrower.
std::vector<ln::Path> paths() {
  std::vector<ln::Path> p;
  if (ln::long_lanes_width(ln::Path::automatic) > 0) p.push_back(ln::Path::automatic);
  if (ln::long_lanes_width(ln::Path::avx2) > 0 &&
      ln::long_lanes_width(ln::Path::avx2) != ln::long_lanes_width(ln::Path::automatic))
    p.push_back(ln::Path::avx2);
  return p;
}

// The dispatch: the widest lanes the processor has run under Path::automatic, AVX2 under
// Path::avx2, none under Path::scalar (so a width capped by mistake, or a path that quietly runs
// no lanes, fails here).
TEST(HfpLongLanes, TheWidestLanesRun) {
#if defined(__x86_64__)
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  const bool avx512 = false, avx2 = false;
#endif
  EXPECT_EQ(ln::long_lanes_width(ln::Path::automatic), avx512 ? 8 : avx2 ? 4 : 0);
  EXPECT_EQ(ln::long_lanes_width(ln::Path::avx2), avx2 ? 4 : 0);
  EXPECT_EQ(ln::long_lanes_width(ln::Path::scalar), 0);
  std::printf("long lanes: %d wide (automatic), %d (avx2)\n",
              ln::long_lanes_width(ln::Path::automatic), ln::long_lanes_width(ln::Path::avx2));
}

/// The four pipelines: (end points, test).
struct Pipeline {
  Ends ends;
  LosTest test;
};
std::vector<Pipeline> pipelines() {
  std::vector<Pipeline> out;
  for (Ends ends : {Ends::raw, Ends::unitized})
    for (LosTest test : {LosTest::inner, LosTest::cross}) out.push_back({ends, test});
  return out;
}

#define DPCHECK_NEEDS_LONG_LANES(ps) \
  if ((ps).empty()) GTEST_SKIP() << "this processor has no long lanes (AVX2 with FMA)"

TEST(HfpLongLanes, LosPairsAreTheScalarRoutines) {
  const auto ps = paths();
  DPCHECK_NEEDS_LONG_LANES(ps);
  const std::vector<fl::Policy> policies = {
      {},
      {.add = fl::AddPolicy::wide},
      {.sqrt = fl::SqrtModel::exact_truncated},
      {.unit = fl::UnitModel::vv6_dot},
  };
  for (const auto& [ends, test] : pipelines())
    for (std::size_t k = 0; k < policies.size(); ++k) {
      if (ends == Ends::raw && policies[k].unit == fl::UnitModel::vv6_dot) continue;
      const fl::PolicyScope scope(policies[k]);
      const std::size_t n = static_cast<std::size_t>(k == 0 ? kPairs : kPairs / 10);
      // The exact matrix in every other policy for raw end points; unitized ones take the
      // small-angle matrix, as the memo's fix 2 does (under an orthogonal matrix an exactly
      // unit vector's squares may sum to 1 exactly, which DSQRT's check leaves open).
      const bool exact = (k % 2) == 1 && ends == Ends::raw;
      const Data d = los_pairs(n, 0x4C4F4E47 + k, exact, false);
      const std::vector<Tally> tallies = run(d, ends, test, threshold(test), ps);
      for (std::size_t p = 0; p < ps.size(); ++p) {
        const Tally& t = tallies[p];
        const std::string what = label(ends, test, ps[p], policies[k]);
        expect_clean(t, what);
        if (policies[k].unit == fl::UnitModel::vv6_dot && ends == Ends::unitized) {
          EXPECT_EQ(t.settled, 0) << what << ": the idealized UNIT is the scalar routine's";
          continue;
        }
        // The bound is not vacuous: each radius is a small multiple of the format's last digit
        // (DSQRT's 2^-30 under unitized end points), and the lanes settle almost every LOS
        // pair, except where settling would take DSQRT's argument to a few units of the short
        // format (the check for a zero residual).
        EXPECT_LT(t.widest, ends == Ends::raw ? 0x1p-44 : 0x1p-28) << what;
        if (!settles_few(ends, test)) {
          EXPECT_GE(t.settled, t.pairs * 99 / 100) << what;
        }
      }
    }
}

TEST(HfpLongLanes, AMatrixAPairIsTheScalarRoutines) {
  const auto ps = paths();
  DPCHECK_NEEDS_LONG_LANES(ps);
  for (const auto& [ends, test] : pipelines()) {
    // The exact matrix with raw end points, the small-angle one with unitized end points (an
    // orthogonal chain keeps an exactly unit vector's squares at 1, open: see above).
    const Data d =
        los_pairs(static_cast<std::size_t>(kPairs / 10), 0x45414348, ends == Ends::raw, true);
    const std::vector<Tally> tallies = run(d, ends, test, threshold(test), ps);
    for (std::size_t p = 0; p < ps.size(); ++p) {
      const std::string what = std::string("a matrix a pair, ") + label(ends, test, ps[p], {});
      expect_clean(tallies[p], what);
      if (!settles_few(ends, test)) {
        EXPECT_GE(tallies[p].settled, tallies[p].pairs * 99 / 100) << what;
      }
    }
  }
}

/// Whether a word is outside the lanes' window (X'30'..X'50' normalized, or a true zero).
bool outside_window(hfp64 w) {
  const std::uint64_t c = (w.bits() >> 56) & 0x7F;
  return !w.is_zero() && (c < 0x30 || c > 0x50 || w.fraction() < (std::uint64_t{1} << 52));
}

// Words of the whole range around the window: whatever the lanes settle is the scalar
// routines', and they settle nothing with a word outside it.
TEST(HfpLongLanes, WordsAroundTheWindowAreTheScalarRoutines) {
  const auto ps = paths();
  DPCHECK_NEEDS_LONG_LANES(ps);
  for (bool each : {false, true})
    for (const auto& [ends, test] : pipelines()) {
      const Data d = wild_pairs(static_cast<std::size_t>(kPairs / 10), 0x57494C44 + each, each);
      // A threshold in the middle of the values these pairs give.
      const hfp64 t = test == LosTest::inner ? hfp64(0.0) : hfp64(1.0);
      const std::vector<Tally> tallies = run(d, ends, test, t, ps);
      for (std::size_t p = 0; p < ps.size(); ++p) {
        const std::string what = std::string("wild words") + (each ? ", a matrix a pair, " : ", ") +
                                 label(ends, test, ps[p], {});
        expect_clean(tallies[p], what);
        EXPECT_GT(tallies[p].settled, 0) << what;
        long outside = 0;
        Lanes lanes;
        for (std::size_t at = 0; at < d.u.size(); at += kChunk) {
          const std::size_t n = std::min(kChunk, d.u.size() - at);
          lanes.run(d, at, n, ends, test, t, ps[p]);
          for (std::size_t i = 0; i < n; ++i) {
            if (lanes.open[i] != 0) continue;
            for (int k = 0; k < 3; ++k)
              outside += outside_window(d.u[at + i](k)) || outside_window(d.v[at + i](k)) ? 1 : 0;
            if (d.m.size() > 1)
              for (int k = 0; k < 9; ++k) outside += outside_window(d.m[at + i](k / 3, k % 3));
          }
        }
        EXPECT_EQ(outside, 0) << what << ": settled pairs with a word outside the window";
      }
    }
}

// A threshold equal to the scalar value (H > H is false; so is H < H) must not be settled the
// other way: the lanes either decide it as the scalar routines do or leave it open. Deciding by
// the binary64 value alone (no radius) is wrong for some of these, counted and required, so the
// radius is what decides them right.
TEST(HfpLongLanes, ThresholdsAtTheScalarValue) {
  const auto ps = paths();
  DPCHECK_NEEDS_LONG_LANES(ps);
  const Data all = los_pairs(2000, 0x54485245, false, false);
  for (ln::Path path : ps)
    for (const auto& [ends, test] : pipelines()) {
      long wrong_by_centre = 0, settled = 0;
      Tally tally;
      Lanes lanes;
      for (std::size_t i = 0; i < all.u.size(); ++i) {
        // Eight copies of pair i (a whole block at either width), at its own scalar value.
        Data d;
        d.m = all.m;
        d.u.assign(8, all.u[i]);
        d.v.assign(8, all.v[i]);
        const Scalar s = scalar(all.m[0], all.u[i], all.v[i], ends, test, threshold(test));
        const hfp64 h =
            test == LosTest::inner ? s.a.dot(s.b) : fl::hal_abval(fl::hal_cross(s.a, s.b));
        const Tally one = run_one(d, ends, test, h, path, lanes);
        tally.pairs += one.pairs, tally.settled += one.settled;
        tally.wrong_decision += one.wrong_decision, tally.wrong_events += one.wrong_events;
        tally.interrupted += one.interrupted, tally.outside += one.outside;
        settled += lanes.open[0] == 0 ? 1 : 0;
        const double c = lanes.centre(0, test);
        const bool by_centre =
            test == LosTest::inner ? c > static_cast<double>(h) : c < static_cast<double>(h);
        wrong_by_centre += by_centre ? 1 : 0;  // the scalar decision is false
      }
      const std::string what =
          std::string("thresholds at the value, ") + label(ends, test, path, {});
      std::printf("%s: %ld of %ld settled; the binary64 value alone decides %ld wrongly\n",
                  what.c_str(), settled, static_cast<long>(all.u.size()), wrong_by_centre);
      expect_clean(tally, what);
      EXPECT_GT(wrong_by_centre, 0) << what;
    }
}

// Directed events: zero components (the rows' 0 + 0), a zero end point (UNIT's AERROR 28),
// equal vectors (a zero cross product), end points whose DSQRT residual is zero (DSQRT counts a
// significance event the lanes cannot see: such an element must be open), and a dot product
// whose first sum underflows.
TEST(HfpLongLanes, DirectedEvents) {
  const auto ps = paths();
  DPCHECK_NEEDS_LONG_LANES(ps);
  // DSQRT of X'40B86F68' squared: X2 is X'40B86F68' itself, the residual zero, one significance
  // event. (0.25 and 1 are not such arguments: their X2 is off by a few units.)
  const hfp64 root = fl::to_long(fl::hfp32::raw(0x40B86F68u));
  fl::events() = {};
  const fl::DsqrtSteps steps = fl::dsqrt_steps(root * root);
  EXPECT_EQ(steps.x2, 0x40B86F68u);
  EXPECT_EQ(steps.residual, 0u);
  EXPECT_EQ(fl::events().significance, 1u) << "DSQRT's zero residual";
  Lanes lanes;
  // A dot product whose first sum underflows: end points 2^-68 (p, q, 0) and 2^-68 (c, d, 0)
  // (the matrix 16^-17 I), near 2^-119 a component, with p c + q d = 2^-40 p c: the sum is near
  // 2^-278, below the format's 16^-65 = 2^-260. The scalar routine counts an underflow; the
  // lanes leave it open (their sums must stay above 2^-120).
  {
    const hfp64 e = hfp64::raw(0x3010000000000000ull);  // 16^-17 = 2^-68
    const Mat3d tiny = Mat3d::Identity() * e;
    Data d;
    d.m.push_back(tiny);
    const hfp64 p(std::ldexp(1 + 0x1p-40, -51)), q(std::ldexp(1.0, -51));
    d.u.assign(8, Vec3d(p, q, hfp64()));
    d.v.assign(8, Vec3d(q, -q, hfp64()));
    const Scalar s = scalar(tiny, d.u[0], d.v[0], Ends::raw, LosTest::inner, hfp64());
    EXPECT_EQ(s.underflow, 1u) << "the dot product's first sum underflows";
    for (ln::Path path : ps) {
      expect_clean(run_one(d, Ends::raw, LosTest::inner, hfp64(), path, lanes),
                   "a dot product that underflows");
      EXPECT_NE(lanes.open[0], 0) << "an underflowing sum is open";
    }
  }
  const Vec3d zero{hfp64(), hfp64(), hfp64()};
  const Vec3d square_z{hfp64(), hfp64(), root};
  const Vec3d x_only{hfp64(0.6), hfp64(), hfp64()};
  const Vec3d los{hfp64(0.48), hfp64(0.6), hfp64(0.64)};
  const Vec3d near{hfp64(0.4801), hfp64(0.5999), hfp64(0.6399)};
  // Which pipelines must leave the pair open, and whether an ordinary pair must be settled.
  enum class Want { open_unitized, open_cross, settled, any };
  struct Case {
    Vec3d u, v;
    Want want;
    const char* what;
  };
  const Case cases[] = {
      {square_z, los, Want::open_unitized, "U = (0, 0, X'40B86F68'): DSQRT's residual zero"},
      {zero, los, Want::open_unitized, "U = 0"},
      {los, los, Want::open_cross, "U = V"},
      {x_only, near, Want::any, "U = (0.6, 0, 0)"},
      {los, near, Want::settled, "nothing special"}};
  for (ln::Path path : ps)
    for (const auto& [ends, test] : pipelines())
      for (const Case& c : cases) {
        Data d;
        d.m.push_back(dp_matrix(0.002, false));
        d.u.assign(9, c.u);  // a whole block and a tail
        d.v.assign(9, c.v);
        const std::string what = std::string(c.what) + ", " + label(ends, test, path, {});
        expect_clean(run_one(d, ends, test, threshold(test), path, lanes), what);
        for (std::size_t k : {std::size_t{0}, std::size_t{8}}) {  // in the block and in the tail
          if (c.want == Want::open_unitized && ends == Ends::unitized) {
            EXPECT_NE(lanes.open[k], 0) << what;
          }
          if (c.want == Want::open_cross && test == LosTest::cross) {
            EXPECT_NE(lanes.open[k], 0) << what;
          }
          if (c.want == Want::settled && !settles_few(ends, test)) {
            EXPECT_EQ(lanes.open[k], 0) << what;
          }
        }
      }
}

}  // namespace
