#include "bench/truth_bench.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bench/common.hpp"
#include "bench/los_inputs.hpp"
#include "oracle/backends.hpp"
#include "oracle/memo_equations.hpp"
#include "oracle/real_vec.hpp"
#include "properties/truth.hpp"

namespace dpcheck::bench {
namespace {

namespace orc = dpcheck::oracle;
namespace tr = dpcheck::properties::truth;

constexpr std::size_t kTruthPairs = 64;

/// The pair truth's quantities in real type R, as properties/truth.cpp evaluated them at
/// each of its two MPFR rungs before issue 23.
template <class R>
struct Quantities {
  R theta, cos_theta, sin_theta, theta_tol, sin_tol, theta_eq5, theta_max5, nu, nv;
};
template <class R>
Quantities<R> quantities(const properties::PassCase& c) {
  using std::sqrt;
  const orc::RVec3<R> u{R(c.u[0]), R(c.u[1]), R(c.u[2])}, v{R(c.v[0]), R(c.v[1]), R(c.v[2])};
  const R d2 = R(c.delta) * R(c.delta), t(c.tol12), omt = R(1) - t;
  Quantities<R> q;
  q.nu = orc::norm(u);
  q.nv = orc::norm(v);
  q.theta = orc::angle_between(u, v);
  q.cos_theta = orc::dot(u, v) / (q.nu * q.nv);
  q.sin_theta = orc::norm(orc::cross(u, v)) / (q.nu * q.nv);
  q.theta_tol = orc::eq::acos_from_complement(omt);
  q.sin_tol = sqrt(omt * (R(1) + t));
  q.theta_eq5 = orc::eq::acos_from_complement((omt + d2) / (R(1) + d2));
  q.theta_max5 = orc::eq::acos_from_complement((omt + d2) / (R(1) + d2 / R(2)));
  return q;
}

using Lo = orc::MpfrRung<1>;
using Hi = orc::MpfrRung<2>;

/// The former certification: both rungs, and their agreement to 1e-60 on every quantity.
bool agreement(const properties::PassCase& c) {
  const auto a = quantities<Lo>(c);
  const auto b = quantities<Hi>(c);
  const Hi tol(tr::kProofRadius);
  auto near = [&](const Lo& x, const Hi& y) { return abs(Hi(x) - y) <= tol; };
  return near(a.theta, b.theta) && near(a.cos_theta, b.cos_theta) &&
         near(a.sin_theta, b.sin_theta) && near(a.theta_tol, b.theta_tol) &&
         near(a.sin_tol, b.sin_tol) && near(a.theta_eq5, b.theta_eq5) &&
         near(a.theta_max5, b.theta_max5) && near(a.nu, b.nu) && near(a.nv, b.nv);
}

}  // namespace

std::vector<Comparison> register_truth_benchmarks(std::uint64_t seed) {
  auto cases = std::make_shared<std::vector<properties::PassCase>>();
  for (const PairD& p : make_pairs(seed + 5, kTruthPairs, 2 * 2.2898e-3)) {
    properties::PassCase c;
    c.delta = 0.002;
    c.tol12 = std::stod(kTol12);
    c.u = p.u;
    c.v = p.v;
    // Both methods must certify, and the ball's midpoints must lie within 1e-60 of the
    // 160-digit values: a figure timed on different answers is not printed.
    const tr::PairTruth t = tr::pair_at(c, tr::kProofBits);
    if (!t.certified) fail("BM_Truth: a pair not certified on balls (" + t.note + ")");
    if (!agreement(c)) fail("BM_Truth: a pair whose two MPFR rungs do not agree");
    const auto h = quantities<Hi>(c);
    if (abs(Hi(t.theta) - h.theta) > Hi(tr::kProofRadius) ||
        abs(Hi(t.theta_max5) - h.theta_max5) > Hi(tr::kProofRadius))
      fail("BM_Truth: the ball's truth is not the 160-digit value");
    cases->push_back(c);
  }
  const std::string group = "BM_Truth/pair";
  const auto items = static_cast<std::int64_t>(cases->size());
  auto timed = [items](const std::string& name, auto loop) {
    auto* b = benchmark::RegisterBenchmark(name.c_str(), [items, loop](benchmark::State& s) {
      for (auto _ : s) loop();
      s.SetItemsProcessed(s.iterations() * items);
    });
    add_min_statistic(b);
  };
  timed(group + "/ball", [cases] {
    for (const auto& c : *cases) {
      tr::PairTruth t = tr::pair_at(c, tr::kProofBits);
      benchmark::DoNotOptimize(t);
    }
  });
  timed(group + "/agreement", [cases] {
    for (const auto& c : *cases) {
      bool ok = agreement(c);
      benchmark::DoNotOptimize(ok);
    }
  });
  return {Comparison{group, "agreement", {"ball", "agreement"}, double(items), {}}};
}

}  // namespace dpcheck::bench
