// Ops::decide, the batched accept decision, held to the loop over pairs through the same
// entry's endpoint and accepts, for every production variant, mutant and benign candidate in
// every scalar type, with one matrix for every pair and with one a pair: every decision, the event
// counts, and, in the flight arithmetic, the program interrupt at the same pair with the decisions
// before it (a DP matrix with an entry of 16^62 and one pair whose end point overflows), under both
// add policies. And the lanes do the work where the pieces have them: in hfp32 the raw end points
// and the inner-product test (flight/hfp_lanes.hpp, whose own tests hold them bit for bit to the
// scalar stages), in hfp64 the long format's enclosures (flight/hfp_long_lanes.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "flight/hfp_lanes.hpp"
#include "flight/hfp_long_lanes.hpp"
#include "mutants/registry.hpp"
#include "variants/all.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "variants/thresholds.hpp"

namespace {

namespace vs = dpcheck::variants;
namespace fl = dpcheck::flight;
using vs::Entry;
using vs::Vec3;

constexpr const char* kTol12 = "0.999997378244306";
constexpr std::uint8_t kMarker = 0xA5;

/// Unit vectors and partners moved by up to 1.45 acos(TOL12) in each component, so that about
/// half the pairs are accepted.
struct Pairs {
  std::vector<std::array<double, 3>> u, v;
};

Pairs make_pairs(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const double spread = 1.45 * std::acos(0.999997378244306);
  Pairs p;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> a{g(rng), g(rng), g(rng)}, b{};
    const double r = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& x : a) x /= r;
    for (int k = 0; k < 3; ++k) b[k] = a[k] + spread * uni(rng);
    const double s = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    for (double& x : b) x /= s;
    p.u.push_back(a);
    p.v.push_back(b);
  }
  return p;
}

template <class T>
std::vector<Vec3<T>> in_t(const std::vector<std::array<double, 3>>& a) {
  std::vector<Vec3<T>> out;
  for (const auto& x : a) out.emplace_back(T(x[0]), T(x[1]), T(x[2]));
  return out;
}

/// What a call did: the decisions stored (kMarker where none was), whether it took a
/// program interrupt, and the events.
struct Outcome {
  std::vector<std::uint8_t> decisions;
  bool interrupted = false;
  fl::Events events;
  bool operator==(const Outcome& o) const {
    return decisions == o.decisions && interrupted == o.interrupted &&
           events.underflow == o.events.underflow && events.significance == o.events.significance;
  }
};

template <class T, class F>
Outcome observe(std::size_t n, F&& f) {
  Outcome o;
  o.decisions.assign(n, kMarker);
  fl::events() = {};
  try {
    f(std::span<std::uint8_t>(o.decisions));
  } catch (const fl::ExponentOverflow&) {
    o.interrupted = true;
  } catch (const fl::DivideByZero&) {
    o.interrupted = true;
  }
  o.events = fl::events();
  return o;
}

/// The loop over pairs through the entry's own endpoint and accepts.
/// dp: one matrix for every pair, or one a pair.
template <class T>
Outcome by_pairs(const Entry& e, const std::vector<vs::Mat3<T>>& dp, const std::vector<Vec3<T>>& u,
                 const std::vector<Vec3<T>>& v, const vs::Thresholds<T>& th) {
  const vs::Ops<T>& o = e.ops<T>();
  return observe<T>(u.size(), [&](std::span<std::uint8_t> out) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      const vs::Mat3<T>& m = dp.size() == 1 ? dp[0] : dp[i];
      out[i] = o.accepts(o.endpoint(m, u[i]), o.endpoint(m, v[i]), th) ? 1 : 0;
    }
  });
}

template <class T>
Outcome batched(const Entry& e, const std::vector<vs::Mat3<T>>& dp, const std::vector<Vec3<T>>& u,
                const std::vector<Vec3<T>>& v, const vs::Thresholds<T>& th) {
  return observe<T>(u.size(),
                    [&](std::span<std::uint8_t> out) { e.ops<T>().decide(dp, u, v, th, out); });
}

long count_accepted(const Outcome& o) {
  long n = 0;
  for (std::uint8_t d : o.decisions) n += d == 1;
  return n;
}

/// 4096 + 19 pairs (64 chunks of 64 and a tail); 64 + 19 in the 50-digit type.
template <class T>
std::size_t pairs_for() {
  return std::is_same_v<T, vs::Mp> ? 83 : 4115;
}

template <class T>
void check_entry(const Entry& e, long& compared) {
  const Pairs p = make_pairs(pairs_for<T>(), 0x44454349444531ull);  // "DECIDE1"
  const std::vector<Vec3<T>> u = in_t<T>(p.u), v = in_t<T>(p.v);
  const vs::Thresholds<T> th = vs::make_thresholds<T>(kTol12);
  // One matrix for every pair, then one a pair: the variant's DP matrix at one of the three
  // angles by turns, times a rotation about z of i / 1000 rad (a chain, as the Monte Carlo
  // gives each trial its own).
  std::vector<vs::Mat3<T>> each;
  const char* const deltas[] = {"0.002", "0.00001", "0.05"};
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double a = static_cast<double>(i) / 1000;
    vs::Mat3<T> rz;
    rz << T(std::cos(a)), T(-std::sin(a)), T(0), T(std::sin(a)), T(std::cos(a)), T(0), T(0), T(0),
        T(1);
    each.push_back(vs::Mat3<T>(e.ops<T>().dp(vs::from_decimal<T>(deltas[i % 3])) * rz));
  }
  for (const char* delta : {"0.002", "0.00001", "0.05", "each"}) {
    const std::vector<vs::Mat3<T>> dp =
        std::string(delta) == "each"
            ? each
            : std::vector<vs::Mat3<T>>{e.ops<T>().dp(vs::from_decimal<T>(delta))};
    const Outcome want = by_pairs<T>(e, dp, u, v, th);
    const Outcome got = batched<T>(e, dp, u, v, th);
    ++compared;
    EXPECT_TRUE(got == want) << e.name << " in " << typeid(T).name() << ", delta " << delta
                             << ": accepted " << count_accepted(got) << " against "
                             << count_accepted(want) << "; significance events "
                             << got.events.significance << " against " << want.events.significance
                             << ", underflows " << got.events.underflow << " against "
                             << want.events.underflow;
    // The draw splits the decisions (a fifth to four fifths accepted) for the memo's designs
    // (the 83 pairs of the 50-digit type excepted: approx_dp's stretch accepts 82 % there).
    if (e.design() != vs::Design::generic && e.name == e.role && std::string(delta) == "0.002" &&
        u.size() > 1000) {
      EXPECT_GT(count_accepted(want), static_cast<long>(u.size() / 5)) << e.name;
      EXPECT_LT(count_accepted(want), static_cast<long>(4 * u.size() / 5)) << e.name;
    }
  }
  if constexpr (vs::is_hfp_v<T>) {
    // An entry of 16^30 in the matrix (end points near 16^30, their squares and products near
    // 16^60, in range), and pair 1000's U with a component of 16^40: its end point
    // overflows (16^70).
    // Both with one matrix and with one a pair.
    vs::Mat3<T> dp = e.ops<T>().dp(vs::from_decimal<T>("0.002"));
    const T big = T::raw(typename T::Word(0x5F1) << (T::word_bits - 12));
    dp(0, 0) = big;
    for (vs::Mat3<T>& m : each) m(0, 0) = big;
    std::vector<Vec3<T>> ux = u;
    ux[1000](0) = T::raw(typename T::Word(0x691) << (T::word_bits - 12));
    for (const auto& m : {std::vector<vs::Mat3<T>>{dp}, each}) {
      const Outcome want = by_pairs<T>(e, m, ux, v, th);
      const Outcome got = batched<T>(e, m, ux, v, th);
      ++compared;
      EXPECT_TRUE(want.interrupted) << e.name << ": the overflowing pair takes the interrupt";
      EXPECT_NE(want.decisions[999], kMarker) << e.name << ": the pairs before it are decided";
      EXPECT_EQ(want.decisions[1000], kMarker) << e.name;
      EXPECT_TRUE(got == want) << e.name << " in " << typeid(T).name() << " with an overflow"
                               << (m.size() > 1 ? ", a matrix a pair" : "");
    }
  }
}

template <class T>
void check_all(long& compared) {
  for (const auto* reg :
       {&vs::registry(), &dpcheck::mutants::registry(), &dpcheck::mutants::benign_registry()})
    for (const Entry& e : reg->entries()) check_entry<T>(e, compared);
}

template <class... T>
void check_every_scalar(vs::TypeList<T...>, long& compared) {
  (check_all<T>(compared), ...);
}

TEST(Decide, IsTheLoopOverPairsForEveryEntryAndScalar) {
  ASSERT_GE(vs::registry().entries().size(), 4u);
  ASSERT_GT(dpcheck::mutants::registry().entries().size(), 0u);
  ASSERT_GT(dpcheck::mutants::benign_registry().entries().size(), 0u);
  for (fl::AddPolicy policy : {fl::AddPolicy::guard_digit, fl::AddPolicy::wide}) {
    const fl::PolicyScope scope({.add = policy});
    long compared = 0;
    check_every_scalar(vs::ScalarTypes{}, compared);
    std::printf("%s: %ld comparisons\n", std::string(fl::name(policy)).c_str(), compared);
  }
}

// In hfp32 each of the memo's designs goes through the lanes for its end points and its
// test. Measured by the lanes' own
// block counts, so a decide that quietly fell back to the loop fails here.
TEST(Decide, TheFlightArithmeticUsesTheLanes) {
  if (!fl::lanes::avx2_available()) GTEST_SKIP() << "this processor has no AVX2";
  const Pairs p = make_pairs(4096, 7);
  const std::vector<Vec3<vs::hfp32>> u = in_t<vs::hfp32>(p.u), v = in_t<vs::hfp32>(p.v);
  const auto th = vs::make_thresholds<vs::hfp32>(kTol12);
  for (vs::Design d : {vs::Design::approx_dp, vs::Design::exact_dp, vs::Design::unitized_endpoints,
                       vs::Design::cross_product}) {
    const Entry* e = vs::registry().first_of(d);
    ASSERT_NE(e, nullptr);
    const auto dp = e->ops<vs::hfp32>().dp(vs::from_decimal<vs::hfp32>("0.002"));
    for (std::size_t matrices : {std::size_t{1}, u.size()}) {  // one, or one a pair
      const std::vector<vs::Mat3<vs::hfp32>> m(matrices, dp);
      const fl::lanes::Counts before = fl::lanes::counts();
      std::vector<std::uint8_t> out(u.size());
      e->ops<vs::hfp32>().decide(m, u, v, th, out);
      const fl::lanes::Counts after = fl::lanes::counts();
      // Blocks of eight: the end points' products, 512 blocks for U and as many for V, and
      // for unitized end points UNIT as well (as many again); the test, 512 (the cross-product
      // test's routines fused in one stage).
      const bool raw = e->traits.endpoints == vs::EndpointForm::raw;
      const std::uint64_t want = (raw ? 1024 : 2048) + 512;
      const std::uint64_t blocks =
          after.lane_blocks - before.lane_blocks + after.scalar_blocks - before.scalar_blocks;
      std::printf("%s: %llu blocks in lanes, %llu redone scalar, %llu pairs patched\n",
                  std::string(e->name).c_str(),
                  static_cast<unsigned long long>(after.lane_blocks - before.lane_blocks),
                  static_cast<unsigned long long>(after.scalar_blocks - before.scalar_blocks),
                  static_cast<unsigned long long>(after.patched - before.patched));
      EXPECT_EQ(blocks, want) << e->name << ", matrices " << matrices;
      EXPECT_GE(after.lane_blocks - before.lane_blocks, blocks * 99 / 100)
          << e->name << ", matrices " << matrices;
    }
  }
}

// In hfp64 each of the memo's designs decides in the long format's lanes (enclosures in
// binary64, flight/hfp_long_lanes.hpp), the pairs they leave open by the loop: counted by the
// lanes' own tally, so a decide that quietly fell back to the loop fails here.
TEST(Decide, TheLongFormatUsesItsLanes) {
  if (fl::lanes::long_lanes_width() == 0) GTEST_SKIP() << "this processor has no long lanes";
  const Pairs p = make_pairs(4096, 8);
  const std::vector<Vec3<vs::hfp64>> u = in_t<vs::hfp64>(p.u), v = in_t<vs::hfp64>(p.v);
  const auto th = vs::make_thresholds<vs::hfp64>(kTol12);
  for (vs::Design d : {vs::Design::approx_dp, vs::Design::exact_dp, vs::Design::unitized_endpoints,
                       vs::Design::cross_product}) {
    const Entry* e = vs::registry().first_of(d);
    ASSERT_NE(e, nullptr);
    const auto dp = e->ops<vs::hfp64>().dp(vs::from_decimal<vs::hfp64>("0.002"));
    for (std::size_t matrices : {std::size_t{1}, u.size()}) {  // one, or one a pair
      const std::vector<vs::Mat3<vs::hfp64>> m(matrices, dp);
      const fl::lanes::Counts before = fl::lanes::counts();
      std::vector<std::uint8_t> out(u.size());
      e->ops<vs::hfp64>().decide(m, u, v, th, out);
      const fl::lanes::Counts after = fl::lanes::counts();
      const std::uint64_t settled = after.long_settled - before.long_settled;
      const std::uint64_t open = after.long_open - before.long_open;
      std::printf("%s in hfp64: %llu pairs settled in lanes, %llu open\n",
                  std::string(e->name).c_str(), static_cast<unsigned long long>(settled),
                  static_cast<unsigned long long>(open));
      EXPECT_EQ(settled + open, u.size()) << e->name << ", matrices " << matrices;
      EXPECT_GE(settled, u.size() * 99 / 100) << e->name << ", matrices " << matrices;
    }
  }
}

TEST(Decide, RefusesFewerPairsThanDecisions) {
  const Entry* e = vs::registry().first_of(vs::Design::approx_dp);
  ASSERT_NE(e, nullptr);
  std::vector<Vec3<vs::hfp32>> u(3), v(2), w(3);
  std::vector<std::uint8_t> out(3);
  const auto th = vs::make_thresholds<vs::hfp32>(kTol12);
  const std::vector<vs::Mat3<vs::hfp32>> one{vs::Mat3<vs::hfp32>::Identity()};
  const std::vector<vs::Mat3<vs::hfp32>> two(2, vs::Mat3<vs::hfp32>::Identity()), none;
  EXPECT_THROW(e->ops<vs::hfp32>().decide(one, u, v, th, out), std::invalid_argument);
  // Matrices: one, or one a pair; two for three pairs (or none) is refused.
  EXPECT_THROW(e->ops<vs::hfp32>().decide(two, u, w, th, out), std::invalid_argument);
  EXPECT_THROW(e->ops<vs::hfp32>().decide(none, u, w, th, out), std::invalid_argument);
  std::vector<Vec3<double>> ud(3), vd(2);
  const auto thd = vs::make_thresholds<double>(kTol12);
  const std::vector<vs::Mat3<double>> oned{vs::Mat3<double>::Identity()};
  EXPECT_THROW(e->ops<double>().decide(oned, ud, vd, thd, out), std::invalid_argument);
}

}  // namespace
