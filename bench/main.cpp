// dpcheck_bench: each figure next to its own reference, measured in the same run, then a
// table of ratios. Usage: dpcheck_bench [Google Benchmark flags]. Defaults, overridden by
// the same flag on the command line: --benchmark_min_time=0.1 --benchmark_repetitions=5
// --benchmark_enable_random_interleaving=true --benchmark_display_aggregates_only=true.
// Interleaving the repetitions of all benchmarks at random spreads a change in machine load
// (other jobs on a shared machine) over the members of a ratio instead of onto one of them.
// Example: dpcheck_bench --benchmark_filter=BM_LOS --benchmark_repetitions=9
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench/angle_bench.hpp"
#include "bench/certify_bench.hpp"
#include "bench/hfp_bench.hpp"
#include "bench/los_bench.hpp"
#include "bench/mc_bench.hpp"
#include "bench/ratio_reporter.hpp"
#include "bench/truth_bench.hpp"

#ifndef DPCHECK_BENCH_BUILD_TYPE
#define DPCHECK_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef DPCHECK_BENCH_FLAGS
#define DPCHECK_BENCH_FLAGS "unknown"
#endif

namespace {

/// The seed of every generated input; logged in the context block so a figure can be
/// reproduced. "16238" is the memo's report number.
constexpr std::uint64_t kSeed = 0x16238;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

/// argv with the defaults inserted before the user's flags; Google Benchmark lets the last
/// occurrence of a flag win, so the user's own value overrides a default.
std::vector<char*> with_defaults(int argc, char** argv) {
  static std::string defaults[] = {"--benchmark_min_time=0.1", "--benchmark_repetitions=5",
                                   "--benchmark_enable_random_interleaving=true",
                                   "--benchmark_display_aggregates_only=true"};
  std::vector<char*> args{argv[0]};
  for (std::string& d : defaults) args.push_back(d.data());
  args.insert(args.end(), argv + 1, argv + argc);
  args.push_back(nullptr);
  return args;
}

}  // namespace

int main(int user_argc, char** user_argv) {
  std::vector<char*> args = with_defaults(user_argc, user_argv);
  int argc = static_cast<int>(args.size()) - 1;
  char** argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("compiler", "GCC " __VERSION__);
  benchmark::AddCustomContext("build_type", DPCHECK_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("compiler_flags", DPCHECK_BENCH_FLAGS);
  char seed[32];
  std::snprintf(seed, sizeof seed, "0x%llx", static_cast<unsigned long long>(kSeed));
  benchmark::AddCustomContext("seed", seed);

  std::vector<dpcheck::bench::Comparison> comparisons;
  for (auto* family :
       {&dpcheck::bench::register_los_benchmarks, &dpcheck::bench::register_angle_benchmarks,
        &dpcheck::bench::register_certify_benchmarks, &dpcheck::bench::register_hfp_benchmarks,
        &dpcheck::bench::register_mc_benchmarks, &dpcheck::bench::register_truth_benchmarks}) {
    const auto c = family(kSeed);
    comparisons.insert(comparisons.end(), c.begin(), c.end());
  }

  std::unique_ptr<benchmark::BenchmarkReporter> display(benchmark::CreateDefaultDisplayReporter());
  dpcheck::bench::RatioReporter reporter(display.get());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::cout << "\n## Ratios (time member / time reference; below 1 is faster)\n";
  const int misses = reporter.print_tables(std::cout, comparisons);
  std::cout << "\ntargets missed: " << misses << "\n";
  benchmark::Shutdown();
  return 0;
}
