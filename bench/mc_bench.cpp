#include "bench/mc_bench.hpp"

#include <benchmark/benchmark.h>

#include "analysis/monte_carlo.hpp"
#include "variants/registry.hpp"

namespace dpcheck::bench {

namespace {

constexpr std::int64_t kMcBatch = 1000;  // trials per iteration

analysis::McConfig config(std::uint64_t seed, properties::Scalar s) {
  analysis::McConfig c;
  c.seed = seed;
  c.tol12_decimal = "0.999997378244306";  // STS-1
  c.arithmetics = {s};
  for (const auto& e : variants::registry().entries()) c.variants.push_back(&e);
  return c;
}

}  // namespace

std::vector<Comparison> register_mc_benchmarks(std::uint64_t seed) {
  for (properties::Scalar s : {properties::Scalar::f64, properties::Scalar::h32}) {
    const std::string name = "BM_MonteCarlo/" + std::string(properties::name(s));
    auto* b = benchmark::RegisterBenchmark(name.c_str(), [seed, s](benchmark::State& state) {
      const analysis::McConfig c = config(seed, s);
      std::int64_t next = 0;
      for (auto _ : state) {
        // A fresh range each iteration: the trials differ, the work per trial does not.
        benchmark::DoNotOptimize(analysis::run_trials(c, next, next + kMcBatch));
        next += kMcBatch;
      }
      state.SetItemsProcessed(state.iterations() * kMcBatch);
    });
    b->Unit(benchmark::kMillisecond);
    add_min_statistic(b);
  }
  // Issue 23's target: 10^6 trials a second per core in hfp32, 1000 ns a trial.
  return {Comparison{
      "BM_MonteCarlo", "double", {"double", "hfp32"}, double(kMcBatch), {}, {{"hfp32", 1000.0}}}};
}

}  // namespace dpcheck::bench
