// What the bit-exact emulation of the flight computer's arithmetic costs: the same variant
// struct timed in IEEE float and in hfp32 (and double against hfp64), on one batch.
#include "bench/hfp_bench.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "bench/common.hpp"
#include "bench/los_inputs.hpp"
#include "flight/hfp_lanes.hpp"
#include "variants/all.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::bench {
namespace {

namespace vs = dpcheck::variants;

/// 2^14 pairs: the emulated loops take ~0.1 µs a pair, so a batch is a few ms; the branch
/// still straddles the threshold (half the pairs accepted).
constexpr std::size_t kHfpBatch = std::size_t{1} << 14;

template <class T>
struct Case {
  std::vector<vs::Vec3<T>> u, v;
  vs::Mat3<T> m;
  vs::Thresholds<T> th;
  mutable std::vector<std::uint8_t> decisions;
};

template <class V, class T>
std::shared_ptr<const Case<T>> make_case(const std::vector<PairD>& pairs) {
  auto c = std::make_shared<Case<T>>();
  for (const PairD& p : pairs) {
    c->u.emplace_back(T(p.u[0]), T(p.u[1]), T(p.u[2]));
    c->v.emplace_back(T(p.v[0]), T(p.v[1]), T(p.v[2]));
  }
  c->m = V::template dp<T>(vs::from_decimal<T>(kDelta));
  c->th = vs::make_thresholds<T>(kTol12);
  c->decisions.resize(c->u.size());
  return c;
}

/// The batch's decisions as the variant's Ops::decide forms them (in hfp32, the pieces'
/// lanes where they have them; in every other scalar, the loop over pairs, inlined), then
/// counted: the same call in every scalar.
template <class V, class T>
[[gnu::noinline]] std::size_t count(const Case<T>& c) {
  vs::decide_of<V, T>()(std::span(&c.m, 1), c.u, c.v, c.th, c.decisions);
  std::size_t n = 0;
  for (std::uint8_t d : c.decisions) n += d;
  return n;
}

template <class V, class T>
void member(const std::string& name, std::shared_ptr<const Case<T>> c) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [c](benchmark::State& s) {
    for (auto _ : s) {
      std::size_t n = count<V, T>(*c);
      benchmark::DoNotOptimize(n);
    }
    s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(c->u.size()));
  });
  add_min_statistic(b);
}

template <class V, class Ieee, class Hex>
Comparison group(const std::vector<PairD>& pairs, const char* ieee, const char* hex,
                 std::map<std::string, double> targets) {
  const std::string g = std::string("BM_LOS_HFP/") + std::string(V::name) + "/" + hex;
  member<V, Ieee>(g + "/" + ieee, make_case<V, Ieee>(pairs));
  member<V, Hex>(g + "/" + hex, make_case<V, Hex>(pairs));
  return Comparison{g, ieee, {ieee, hex}, double(pairs.size()), std::move(targets)};
}

template <class V>
void add(const std::vector<PairD>& pairs, std::vector<Comparison>& out) {
  // Issue 23's targets: the short format within 5x of float, the long within 5x of double
  // (issue 7's aim had been 15x for the short format).
  out.push_back(group<V, float, vs::hfp32>(pairs, "float", "hfp32", {{"hfp32", 5.0}}));
  out.push_back(group<V, double, vs::hfp64>(pairs, "double", "hfp64", {{"hfp64", 5.0}}));
}

/// The short add and multiply on their own, 4096 independent pairs an iteration: the scalar
/// operator in a loop against the AVX2 lanes (flight/hfp_lanes.hpp). Operands as the LOS
/// tests meet them: characteristics 0x3E .. 0x41 (16^-2 .. 16), either sign, no zeros.
constexpr std::size_t kOpsBatch = 4096;

struct OpsCase {
  std::vector<vs::hfp32> x, y;
  mutable std::vector<vs::hfp32> out;
};

std::shared_ptr<const OpsCase> make_ops_case(std::uint64_t seed) {
  auto c = std::make_shared<OpsCase>();
  std::mt19937_64 rng(seed);
  auto word = [&] {
    return vs::hfp32::raw(static_cast<std::uint32_t>(
        (rng() & 0x80000000u) | ((0x3E + rng() % 4) << 24) | (0x100000 + rng() % 0xF00000)));
  };
  for (std::size_t i = 0; i < kOpsBatch; ++i) {
    c->x.push_back(word());
    c->y.push_back(word());
  }
  c->out.resize(kOpsBatch);
  return c;
}

template <class F>
void ops_member(const std::string& name, std::shared_ptr<const OpsCase> c, F f) {
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [c, f](benchmark::State& s) {
    for (auto _ : s) {
      f(*c);
      benchmark::DoNotOptimize(c->out.data());
      benchmark::ClobberMemory();
    }
    s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(kOpsBatch));
  });
  add_min_statistic(b);
}

[[gnu::noinline]] void scalar_add(const OpsCase& c) {
  for (std::size_t i = 0; i < kOpsBatch; ++i) c.out[i] = c.x[i] + c.y[i];
}
[[gnu::noinline]] void scalar_mul(const OpsCase& c) {
  for (std::size_t i = 0; i < kOpsBatch; ++i) c.out[i] = c.x[i] * c.y[i];
}

void add_ops(std::uint64_t seed, std::vector<Comparison>& out) {
  if (!flight::lanes::avx2_available()) return;  // nothing to compare against
  const auto c = make_ops_case(seed);
  ops_member("BM_HfpOps/add/scalar", c, &scalar_add);
  ops_member("BM_HfpOps/add/lanes", c,
             [](const OpsCase& k) { flight::lanes::add(k.x, k.y, k.out); });
  ops_member("BM_HfpOps/mul/scalar", c, &scalar_mul);
  ops_member("BM_HfpOps/mul/lanes", c,
             [](const OpsCase& k) { flight::lanes::mul(k.x, k.y, k.out); });
  for (const char* op : {"add", "mul"})
    out.push_back(Comparison{
        std::string("BM_HfpOps/") + op, "scalar", {"scalar", "lanes"}, double(kOpsBatch), {}});
}

}  // namespace

std::vector<Comparison> register_hfp_benchmarks(std::uint64_t seed) {
  const double limit = std::acos(std::strtod(kTol12, nullptr));
  const std::vector<PairD> pairs = make_pairs(seed, kHfpBatch, 2.0 * limit);
  std::vector<Comparison> out;
  add<vs::ApproxDp>(pairs, out);
  add<vs::ExactDp>(pairs, out);
  add<vs::UnitizedEndpointsDp>(pairs, out);
  add<vs::CrossProduct>(pairs, out);
  add_ops(seed, out);
  return out;
}

}  // namespace dpcheck::bench
