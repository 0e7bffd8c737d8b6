#include "bench/certify_bench.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "bench/common.hpp"
#include "bench/los_inputs.hpp"
#include "oracle/backends.hpp"
#include "oracle/certify.hpp"
#include "oracle/memo_equations.hpp"
#include "oracle/oracle.hpp"
#include "oracle/real_vec.hpp"

namespace dpcheck::bench {
namespace {

namespace orc = dpcheck::oracle;
namespace eq = dpcheck::oracle::eq;

/// 154 decimal digits: Boost's smallest fixed MPFR size of at least 512 bits (513).
using Fixed = orc::MpfrReal<154>;

constexpr std::size_t kPairs = 32;
/// The oracle's default request, and the report's.
constexpr int kDigitCounts[] = {30, 45};
constexpr const char* kInterval = "3.2";
constexpr const char* kLambdaIdeal = "0.041";

orc::Exact dec(const char* s) { return *orc::Exact::parse_decimal(s); }

template <class R>
orc::RVec3<R> vec(const std::array<orc::Exact, 3>& v) {
  return {v[0].to<R>(), v[1].to<R>(), v[2].to<R>()};
}

std::array<orc::Exact, 3> exact(const std::array<double, 3>& v) {
  return {orc::Exact::from_double(v[0]), orc::Exact::from_double(v[1]),
          orc::Exact::from_double(v[2])};
}

/// A certified decimal rounded to d significant digits differs from the true value by at
/// most half a unit in its last digit (5e-d relative) plus what its certification left
/// open (< 1e-d); the 513-bit value is ~1e-150 off. Together that is below 1e-(d-1).
void expect_same(const std::string& what, const orc::Certified& c, const Fixed& fixed) {
  const int d = c.requested_digits;
  if (!c.certified) fail(what + ": not certified (" + c.note + ")");
  if (!c.backends_agree) fail(what + ": backends disagree (" + c.backends_note + ")");
  const Fixed rel = fixed == 0 ? abs(Fixed(c.decimal)) : abs(Fixed(c.decimal) - fixed) / abs(fixed);
  if (rel > Fixed("1e-" + std::to_string(d - 1)))
    fail(what + ": certified " + c.decimal + " differs from fixed 513-bit " +
         fixed.str(d, std::ios_base::scientific));
}

template <class F>
void register_timed(const std::string& name, std::int64_t items, F loop) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [items, loop](benchmark::State& s) {
    for (auto _ : s) loop();
    s.SetItemsProcessed(s.iterations() * items);
  });
  add_min_statistic(b);
}

/// Members of every group: the ball proof, today's agreement escalation (the reference the
/// issue compares against), and one fixed 513-bit evaluation for scale.
const std::vector<std::string> kMembers{"ball", "agreement", "fixed512"};

Comparison pair_family(const std::vector<orc::PairQuery>& qs, bool whole_pair, int digits) {
  const std::string group = std::string(whole_pair ? "BM_Certify/pair" : "BM_Certify/angle") +
                            "/d" + std::to_string(digits);
  const auto queries = std::make_shared<const std::vector<orc::PairQuery>>(qs);
  // The oracle's angle lambda (oracle.cpp), rebuilt on the public templates so that
  // certify itself is timed without the rest of oracle::pair.
  auto angle = [](const orc::PairQuery& q) {
    return [&q](auto r) {
      using R = decltype(r);
      return orc::angle_between(vec<R>(q.u), vec<R>(q.v));
    };
  };
  // oracle::pair's three quantities at one fixed precision: angle, rate, accept margin.
  struct Fixed3 {
    Fixed angle, rate, margin;
  };
  auto fixed3 = [](const orc::PairQuery& q) {
    const Fixed a = orc::angle_between(vec<Fixed>(q.u), vec<Fixed>(q.v));
    const auto t = eq::tol_from_tol12(q.tolerance.tol12->to<Fixed>());
    return Fixed3{a, eq::rad_to_deg(a / q.interval_s.to<Fixed>()),
                  eq::acos_from_complement(t.one_minus_t) - a};
  };

  for (std::size_t i = 0; i < qs.size(); ++i) {
    const std::string id = group + " pair " + std::to_string(i);
    const Fixed3 f = fixed3(qs[i]);
    if (whole_pair) {
      for (const orc::Proof proof : {orc::Proof::ball, orc::Proof::agreement}) {
        const orc::PairAnswer a = orc::pair(qs[i], proof);
        expect_same(id + " angle", a.true_angle_rad, f.angle);
        expect_same(id + " rate", a.true_rate_deg_s, f.rate);
        if (a.accepted && *a.accepted != (f.margin > 0)) fail(id + ": verdicts differ");
      }
    } else {
      expect_same(id, orc::certify(angle(qs[i]), digits), f.angle);
      expect_same(id, orc::certify_by_agreement(angle(qs[i]), digits), f.angle);
    }
  }

  const auto items = static_cast<std::int64_t>(qs.size());
  if (whole_pair) {
    for (const orc::Proof proof : {orc::Proof::ball, orc::Proof::agreement})
      register_timed(group + (proof == orc::Proof::ball ? "/ball" : "/agreement"), items,
                     [queries, proof] {
                       for (const orc::PairQuery& q : *queries) {
                         orc::PairAnswer a = orc::pair(q, proof);
                         benchmark::DoNotOptimize(a);
                       }
                     });
    register_timed(group + "/fixed512", items, [queries, fixed3] {
      for (const orc::PairQuery& q : *queries) {
        auto f = fixed3(q);
        benchmark::DoNotOptimize(f);
      }
    });
  } else {
    register_timed(group + "/ball", items, [queries, angle, digits] {
      for (const orc::PairQuery& q : *queries) {
        orc::Certified c = orc::certify(angle(q), digits);
        benchmark::DoNotOptimize(c);
      }
    });
    register_timed(group + "/agreement", items, [queries, angle, digits] {
      for (const orc::PairQuery& q : *queries) {
        orc::Certified c = orc::certify_by_agreement(angle(q), digits);
        benchmark::DoNotOptimize(c);
      }
    });
    register_timed(group + "/fixed512", items, [queries] {
      for (const orc::PairQuery& q : *queries) {
        Fixed a = orc::angle_between(vec<Fixed>(q.u), vec<Fixed>(q.v));
        benchmark::DoNotOptimize(a);
      }
    });
  }
  return Comparison{group, "agreement", kMembers, double(items), {}};
}

/// The eleven quantities oracle::memo certifies (its stable and memo forms), at 513 bits.
std::vector<Fixed> memo_fixed(const orc::MemoQuery& q) {
  const Fixed d = q.delta_rad.to<Fixed>();
  const Fixed iv = q.interval_s.to<Fixed>();
  const auto t = eq::tol_from_lambda(q.tolerance.lambda_ideal_deg_s->to<Fixed>(), iv);
  const Fixed ideal = eq::eq4(t, iv);
  return {t.t,
          eq::eq1(d),
          eq::direction_error_sphere_max(d),
          eq::eq3(d),
          eq::rad_to_deg(ideal),
          eq::rad_to_deg(eq::eq5(d, t, iv)),
          eq::eq5(d, t, iv) / ideal - Fixed(1),
          eq::eq1_memo(d),
          eq::eq3_memo(d),
          eq::rad_to_deg(eq::eq4_memo(t, iv)),
          eq::rad_to_deg(eq::eq5_memo(d, t, iv))};
}

Comparison memo_family(int digits) {
  const std::string group = "BM_Certify/memo/d" + std::to_string(digits);
  const orc::MemoQuery q{dec(kDelta), orc::Tolerance{std::nullopt, dec(kLambdaIdeal)},
                         dec(kInterval), digits};
  const std::vector<Fixed> f = memo_fixed(q);
  for (const orc::Proof proof : {orc::Proof::ball, orc::Proof::agreement}) {
    const orc::MemoAnswer a = orc::memo(q, proof);
    expect_same(group + " tol12", a.tol12, f[0]);
    expect_same(group + " eq1", a.eps_direction_max_rad, f[1]);
    expect_same(group + " eq3", a.eps_los_max_rad, f[3]);
    expect_same(group + " eq5", a.lambda_approx_deg_s, f[5]);
    expect_same(group + " degradation", a.degradation, f[6]);
    register_timed(group + (proof == orc::Proof::ball ? "/ball" : "/agreement"), 1, [q, proof] {
      orc::MemoAnswer r = orc::memo(q, proof);
      benchmark::DoNotOptimize(r);
    });
  }
  register_timed(group + "/fixed512", 1, [q] {
    std::vector<Fixed> r = memo_fixed(q);
    benchmark::DoNotOptimize(r);
  });
  return Comparison{group, "agreement", kMembers, 1.0, {}};
}

}  // namespace

std::vector<Comparison> register_certify_benchmarks(std::uint64_t seed) {
  const std::vector<PairD> pairs = make_pairs(seed + 2, kPairs, 2 * 2.2898e-3);
  std::vector<Comparison> out;
  for (const int digits : kDigitCounts) {
    std::vector<orc::PairQuery> qs;
    for (const PairD& p : pairs)
      qs.push_back(orc::PairQuery{dec(kDelta), orc::Tolerance{dec(kTol12), std::nullopt},
                                  dec(kInterval), exact(p.u), exact(p.v), digits});
    out.push_back(pair_family(qs, false, digits));
    out.push_back(pair_family(qs, true, digits));
    out.push_back(memo_family(digits));
  }
  return out;
}

}  // namespace dpcheck::bench
