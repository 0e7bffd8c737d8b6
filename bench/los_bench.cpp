#include "bench/los_bench.hpp"

#include <benchmark/benchmark.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "bench/common.hpp"
#include "bench/los_inputs.hpp"
#include "bench/los_plain.hpp"
#include "variants/all.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::bench {
namespace {

namespace vs = dpcheck::variants;

/// Pairs per iteration. The accept branch depends on the data; with a few thousand pairs
/// repeated every iteration the branch predictor learns the batch (4096 and 16384 pairs
/// gave per-pair times that differed 3x between loops of the same arithmetic), so the batch
/// is made too long to learn: 2^18 pairs, 6 MiB (float) or 12 MiB (double) per layout,
/// streamed sequentially. The loops stay compute-bound: approx_dp takes the same time per
/// pair on this batch as on 4096 pairs that fit in L2.
constexpr std::size_t kLosBatch = std::size_t{1} << 18;

/// The measured pairs in T, in the layouts the three paths read (the same bytes: three
/// contiguous T per vector), shared by every variant.
template <class T>
struct Inputs {
  std::vector<vs::Vec3<T>> u, v;
  std::vector<plain::Vec<T>> pu, pv;
};

/// Everything one benchmark triple reads.
template <class T>
struct LosCase {
  std::shared_ptr<const Inputs<T>> in;
  vs::Mat3<T> m;
  plain::Mat<T> pm;
  vs::Thresholds<T> th;
};

template <class T>
const char* scalar_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

template <class T>
std::shared_ptr<const Inputs<T>> make_inputs(const std::vector<PairD>& pairs) {
  auto in = std::make_shared<Inputs<T>>();
  for (const PairD& p : pairs) {
    const plain::Vec<T> u{T(p.u[0]), T(p.u[1]), T(p.u[2])};
    const plain::Vec<T> v{T(p.v[0]), T(p.v[1]), T(p.v[2])};
    in->pu.push_back(u);
    in->pv.push_back(v);
    in->u.emplace_back(u[0], u[1], u[2]);
    in->v.emplace_back(v[0], v[1], v[2]);
  }
  return in;
}

template <class V, class T>
std::shared_ptr<const LosCase<T>> make_case(std::shared_ptr<const Inputs<T>> in) {
  auto c = std::make_shared<LosCase<T>>();
  c->in = std::move(in);
  c->m = V::template dp<T>(vs::from_decimal<T>(kDelta));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c->pm[i][j] = c->m(i, j);
  c->th = vs::make_thresholds<T>(kTol12);
  return c;
}

// The three timed loops. noinline keeps each a separate function compiled on its own,
// so no loop is specialised on constants visible only at its call site.

template <class V, class T>
[[gnu::noinline]] std::size_t count_eigen(const LosCase<T>& c) {
  const auto& u = c.in->u;
  const auto& v = c.in->v;
  std::size_t n = 0;
  for (std::size_t i = 0; i < u.size(); ++i)
    n += V::template accepts<T>(V::template endpoint<T>(c.m, u[i]),
                                V::template endpoint<T>(c.m, v[i]), c.th);
  return n;
}

template <class T>
[[gnu::noinline]] std::size_t count_registry(const vs::Ops<T>& o, const LosCase<T>& c) {
  const auto& u = c.in->u;
  const auto& v = c.in->v;
  std::size_t n = 0;
  for (std::size_t i = 0; i < u.size(); ++i)
    n += o.accepts(o.endpoint(c.m, u[i]), o.endpoint(c.m, v[i]), c.th);
  return n;
}

template <class K, class T>
[[gnu::noinline]] std::size_t count_plain(const LosCase<T>& c) {
  const auto& u = c.in->pu;
  const auto& v = c.in->pv;
  std::size_t n = 0;
  for (std::size_t i = 0; i < u.size(); ++i)
    n += K::accepts(c.pm, u[i], v[i], c.th.tol12, c.th.sin_tol);
  return n;
}

/// The ratio is only meaningful if the three paths compute the same thing: every pair's
/// LOS value bit for bit, and so the same decisions.
template <class V, class K, class T>
void check_identical(const vs::Ops<T>& o, const LosCase<T>& c) {
  const std::string id = std::string(V::name) + "/" + scalar_name<T>();
  const Inputs<T>& in = *c.in;
  for (std::size_t i = 0; i < in.u.size(); ++i) {
    const T e = V::template los_value<T>(V::template endpoint<T>(c.m, in.u[i]),
                                         V::template endpoint<T>(c.m, in.v[i]));
    const T r = o.los_value(o.endpoint(c.m, in.u[i]), o.endpoint(c.m, in.v[i]));
    const T p = K::los(c.pm, in.pu[i], in.pv[i]);
    if (std::bit_cast<std::array<unsigned char, sizeof(T)>>(e) !=
            std::bit_cast<std::array<unsigned char, sizeof(T)>>(p) ||
        std::bit_cast<std::array<unsigned char, sizeof(T)>>(r) !=
            std::bit_cast<std::array<unsigned char, sizeof(T)>>(p)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s pair %zu: LOS value eigen %a, registry %a, plain %a",
                    id.c_str(), i, double(e), double(r), double(p));
      fail(std::string(buf) + " differ; the plain loop no longer mirrors the variant");
    }
  }
  const std::size_t ne = count_eigen<V, T>(c);
  const std::size_t nr = count_registry<T>(o, c);
  const std::size_t np = count_plain<K, T>(c);
  if (ne != np || nr != np)
    fail(id + ": accepted count eigen " + std::to_string(ne) + ", registry " + std::to_string(nr) +
         ", plain " + std::to_string(np) + " differ");
  // A batch accepting all or nothing would time a perfectly predicted branch only.
  if (np == 0 || np == in.u.size())
    fail(id + ": batch accepts " + std::to_string(np) + " of " + std::to_string(in.u.size()) +
         " pairs; inputs do not straddle the threshold");
}

/// Registers one timed loop; every member of a group runs the same batch.
template <class F>
void register_member(const std::string& name, std::int64_t items, F loop) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [items, loop](benchmark::State& s) {
    for (auto _ : s) {
      std::size_t n = loop();
      benchmark::DoNotOptimize(n);
    }
    s.SetItemsProcessed(s.iterations() * items);
  });
  add_min_statistic(b);
}

/// Registers eigen, registry and plain for variant V in T.
template <class V, class K, class T>
Comparison register_group(std::shared_ptr<const Inputs<T>> in) {
  const vs::Entry* entry = vs::registry().find(V::name);
  if (entry == nullptr) fail(std::string(V::name) + " is not in the variant registry");
  const vs::Ops<T>* ops = &entry->ops<T>();
  const auto c = make_case<V, T>(std::move(in));
  check_identical<V, K, T>(*ops, *c);

  const std::string group = std::string("BM_LOS/") + std::string(V::name) + "/" + scalar_name<T>();
  const auto items = static_cast<std::int64_t>(c->in->u.size());
  register_member(group + "/eigen", items, [c] { return count_eigen<V, T>(*c); });
  register_member(group + "/registry", items, [c, ops] { return count_registry<T>(*ops, *c); });
  register_member(group + "/plain", items, [c] { return count_plain<K, T>(*c); });
  // The target is for the variant structs themselves; the registry's function
  // pointers are timed to show what the indirection costs, with no target.
  Comparison cmp{group, "plain", {"eigen", "registry", "plain"}, double(items), {{"eigen", 1.1}}};
  return cmp;
}

template <class V, class K>
void register_variant(const std::shared_ptr<const Inputs<float>>& f,
                      const std::shared_ptr<const Inputs<double>>& d,
                      std::vector<Comparison>& out) {
  out.push_back(register_group<V, K, float>(f));
  out.push_back(register_group<V, K, double>(d));
}

}  // namespace

std::vector<Comparison> register_los_benchmarks(std::uint64_t seed) {
  // Angles up to twice the acceptance limit acos(TOL12) ~ 2.29e-3 rad, so about half the
  // pairs are accepted and the decision branch is not predictable.
  const double limit = std::acos(std::strtod(kTol12, nullptr));
  const std::vector<PairD> pairs = make_pairs(seed, kLosBatch, 2.0 * limit);
  const auto f = make_inputs<float>(pairs);
  const auto d = make_inputs<double>(pairs);
  std::vector<Comparison> out;
  register_variant<vs::ApproxDp, plain::RawInner>(f, d, out);
  register_variant<vs::ExactDp, plain::RawInner>(f, d, out);
  register_variant<vs::UnitizedEndpointsDp, plain::UnitizedInner>(f, d, out);
  register_variant<vs::CrossProduct, plain::RawCross>(f, d, out);
  return out;
}

}  // namespace dpcheck::bench
