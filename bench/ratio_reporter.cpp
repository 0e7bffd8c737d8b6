#include "bench/ratio_reporter.hpp"

#include <algorithm>
#include <cstdio>

namespace dpcheck::bench {
namespace {

double to_ns(double t, benchmark::TimeUnit unit) {
  switch (unit) {
    case benchmark::kNanosecond:
      return t;
    case benchmark::kMicrosecond:
      return t * 1e3;
    case benchmark::kMillisecond:
      return t * 1e6;
    case benchmark::kSecond:
      return t * 1e9;
  }
  return t;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

}  // namespace

void add_min_statistic(benchmark::internal::Benchmark* b) {
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

std::optional<double> RatioReporter::Times::best() const {
  if (!repetitions.empty()) return *std::min_element(repetitions.begin(), repetitions.end());
  return min;
}

std::optional<double> RatioReporter::Times::middle() const {
  if (!repetitions.empty()) return median_of(repetitions);
  return median;
}

bool RatioReporter::ReportContext(const Context& context) {
  return display_->ReportContext(context);
}

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  display_->ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.error_occurred) continue;
    // CPU time, not wall time: on a machine shared with other jobs a preempted
    // benchmark's wall time grows while its CPU time does not.
    const double ns = to_ns(r.GetAdjustedCPUTime(), r.time_unit);
    Times& t = times_[r.run_name.str()];
    if (r.run_type == Run::RT_Iteration) {
      t.repetitions.push_back(ns);
    } else if (r.aggregate_name == "min") {
      t.min = ns;
    } else if (r.aggregate_name == "median") {
      t.median = ns;
    }
  }
}

void RatioReporter::Finalize() { display_->Finalize(); }

const RatioReporter::Times* RatioReporter::find(const std::string& name) const {
  const auto it = times_.find(name);
  return it == times_.end() || !it->second.best() ? nullptr : &it->second;
}

int RatioReporter::print_tables(std::ostream& out,
                                const std::vector<Comparison>& comparisons) const {
  int misses = 0;
  std::string family;
  for (const Comparison& c : comparisons) {
    const std::string fam = c.group.substr(0, c.group.find('/'));
    const Times* ref = find(c.group + "/" + c.reference);
    for (const std::string& m : c.members) {
      const Times* t = find(c.group + "/" + m);
      if (t == nullptr) continue;  // filtered out by --benchmark_filter
      if (fam != family) {
        family = fam;
        out << "\n### " << family << "\n\n"
            << "| group | member | CPU ns/item (best) | ratio to reference (best) | ratio (median) "
               "| target |\n"
            << "|---|---|---|---|---|---|\n";
      }
      const double ns_per_item = *t->best() / c.items_per_iteration;
      out << "| " << c.group << " | " << m << " | " << format("%.4g", ns_per_item) << " | ";
      // A throughput target is judged on the member alone, like a ratio on the fastest
      // repetition.
      std::string throughput;
      if (const auto limit = c.max_ns_per_item.find(m); limit != c.max_ns_per_item.end()) {
        const bool met = ns_per_item <= limit->second;
        misses += met ? 0 : 1;
        throughput =
            "<= " + format("%.4g", limit->second) + " ns/item" + (met ? " met" : " **MISSED**");
      }
      if (ref == nullptr) {
        out << "(reference not run) | | " << throughput << " |\n";
        continue;
      }
      const double ratio_best = *t->best() / *ref->best();
      out << format("%.3f", ratio_best) << " | "
          << (t->middle() && ref->middle() ? format("%.3f", *t->middle() / *ref->middle()) : "")
          << " | ";
      const auto target = c.max_time_ratio.find(m);
      if (m == c.reference) {
        out << "reference";
      } else if (target != c.max_time_ratio.end()) {
        const bool met = ratio_best <= target->second;
        misses += met ? 0 : 1;
        out << "<= " << format("%.3g", target->second) << (met ? " met" : " **MISSED**");
      }
      if (!throughput.empty())
        out << (m == c.reference || target != c.max_time_ratio.end() ? "; " : "") << throughput;
      out << " |\n";
    }
  }
  return misses;
}

}  // namespace dpcheck::bench
