#pragma once
// Ratios taken in one run: benchmarks are registered in comparison groups named
// "<group>/<member>", one member being the group's reference, and this reporter, wrapped
// around the normal display reporter, keeps each run's time so the ratio table printed at
// the end compares figures measured seconds apart, on the same machine state.
#include <benchmark/benchmark.h>

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace dpcheck::bench {

/// What a group's members are compared against, and the target the ratio should meet.
struct Comparison {
  std::string group;      ///< benchmark name without its last "/member" component
  std::string reference;  ///< member every other member is divided by
  std::vector<std::string> members;
  double items_per_iteration = 1;  ///< work items one iteration of every member processes
  /// Largest acceptable time ratio member/reference per member; absent means no target.
  std::map<std::string, double> max_time_ratio;
  /// Largest acceptable CPU nanoseconds per item per member (a throughput target, such as
  /// 10^6 Monte Carlo trials a second per core = 1000 ns a trial); absent means none.
  std::map<std::string, double> max_ns_per_item = {};
};

/// Adds the "min" statistic a ratio table needs when only aggregates are reported
/// (--benchmark_report_aggregates_only=true).
void add_min_statistic(benchmark::internal::Benchmark* b);

class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  /// display keeps printing the usual per-benchmark lines; it is not owned.
  explicit RatioReporter(benchmark::BenchmarkReporter* display) : display_(display) {}

  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

  /// Markdown tables, one per family (text before the first '/'), of every member's CPU
  /// time per item and its ratio to the reference, by the fastest repetition and by the
  /// median one. Targets are judged on the fastest repetition, the figure least disturbed
  /// by other load. Returns the number of targets missed.
  int print_tables(std::ostream& out, const std::vector<Comparison>& comparisons) const;

 private:
  struct Times {
    std::vector<double> repetitions;    ///< CPU ns per iteration of each repetition
    std::optional<double> min, median;  ///< from aggregates, when repetitions are not shown
    std::optional<double> best() const;
    std::optional<double> middle() const;
  };
  const Times* find(const std::string& name) const;

  benchmark::BenchmarkReporter* display_;
  std::map<std::string, Times> times_;
};

}  // namespace dpcheck::bench
