#include "verify/unit_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>
#include <vector>

#include "mutants/judge.hpp"
#include "properties/outcome_codec.hpp"
#include "properties/scalar.hpp"
#include "reports/json_writer.hpp"
#include "reports/metric_keys.hpp"
#include "verify/unit_results.hpp"

namespace dpcheck::verify {

namespace {

namespace dp = properties;

std::string cut(const std::string& s) { return s.size() > 60 ? s.substr(0, 57) + "..." : s; }

template <class T>
std::string is_not(const char* field, const T& got, const T& want) {
  return fmt::format("{} is '{}', this run's is '{}'", field, cut(fmt::format("{}", got)),
                     cut(fmt::format("{}", want)));
}

// "field is N, outside [lo, hi] (why)", or empty.
std::string within(const std::string& field, std::int64_t v, std::int64_t lo, std::int64_t hi,
                   const std::string& why) {
  if (v >= lo && v <= hi) return "";
  return fmt::format("{} is {}, outside [{}, {}] ({})", field, v, lo, hi, why);
}

}  // namespace

std::string property_unit_fault(const std::string& result, const dp::PropertyDef& def,
                                const variants::Entry& e, dp::Scalar s,
                                const dp::RunSettings& settings, const dp::Domain& domain) {
  dp::Outcome o;
  try {
    o = dp::decode_outcome(result);
  } catch (const std::exception& ex) {
    return ex.what();
  }
  const dp::Outcome want = dp::outcome_header(def, e, s, settings, domain);
  if (o.property_id != want.property_id)
    return is_not("property_id", o.property_id, want.property_id);
  if (o.variant != want.variant) return is_not("variant", o.variant, want.variant);
  if (o.scalar != want.scalar) return is_not("scalar", dp::name(o.scalar), dp::name(want.scalar));
  if (o.expectation != want.expectation)
    return is_not("expectation", dp::name(o.expectation), dp::name(want.expectation));
  if (o.note != want.note) return is_not("note", o.note, want.note);
  if (o.seed != want.seed) return is_not("seed", o.seed, want.seed);
  if (o.cases_requested != want.cases_requested)
    return is_not("cases_requested", o.cases_requested, want.cases_requested);
  if (o.domain != want.domain) return is_not("domain", o.domain, want.domain);
  if (o.gating != want.gating) return is_not("gating", o.gating, want.gating);

  using S = dp::Outcome::Status;
  const int n = o.cases_requested;
  if ((o.status == S::passed || o.status == S::not_resolvable) && o.cases_run != n)
    return fmt::format("cases_run is {}, but a {} run judged every case requested ({})",
                       o.cases_run, dp::name(o.status), n);
  // Whether the run resolved what it tests follows from the property and the counts.
  const std::string unresolved = dp::unresolved_reason(def, s, o.cases_run, o.discards);
  if ((o.status == S::passed && !unresolved.empty()) ||
      (o.status == S::not_resolvable && o.unresolved != unresolved))
    return fmt::format("status {} with unresolved '{}', but the property and counts give '{}'",
                       dp::name(o.status), cut(o.unresolved), cut(unresolved));
  if (o.status != S::not_resolvable && !o.unresolved.empty())
    return is_not("unresolved", o.unresolved, std::string());
  std::string f = within(
      "cases_run", o.cases_run, o.status == S::failed ? 1 : 0, o.status == S::error ? 0 : n,
      "cases_requested " + std::to_string(n) + ", status " + std::string(dp::name(o.status)));
  if (f.empty()) f = within("discards", o.discards, 0, INT32_MAX, "a count");
  if (f.empty()) f = within("outside", o.outside, 0, o.cases_run, "within cases_run");
  if (f.empty()) f = within("outside_failed", o.outside_failed, 0, o.outside, "within outside");
  if (!f.empty()) return f;
  // Every judged case is counted once, in its region (a case outside the domain too).
  std::int64_t counted = 0;
  for (const auto& [region, count] : o.distribution) {
    if (count < 0)
      return fmt::format("distribution '{}' is {}, a negative count", cut(region), count);
    counted += count;
  }
  if (o.status != S::error && counted != o.cases_run)
    return fmt::format("distribution counts {} cases, cases_run is {}", counted, o.cases_run);
  const bool as_expected = dp::expected_status(o.expectation, o.status);
  if (o.as_expected != as_expected)
    return fmt::format("as_expected is {}, but the status is {} and the expectation {}",
                       o.as_expected, dp::name(o.status), dp::name(o.expectation));
  if (o.counterexample.has_value() != (o.status == S::failed))
    return fmt::format("counterexample {}, but the status is {}",
                       o.counterexample ? "present" : "absent", dp::name(o.status));
  return "";
}

std::string mutant_unit_fault(const std::string& result, const variants::Entry& candidate,
                              int cases) {
  std::vector<mutants::Row> rows;
  try {
    rows = mutants::deserialize(result);
  } catch (const std::exception& ex) {
    return std::string("row: not a serialized self-check row: ") + ex.what();
  }
  // The text is exactly what serialize writes for the row it holds: no line dropped.
  if (rows.size() != 1 || mutants::serialize(rows.front()) != result)
    return "row: not one serialized self-check row";
  const mutants::Row& r = rows.front();
  if (r.variant != candidate.name) return is_not("variant", r.variant, std::string(candidate.name));
  if (r.role != candidate.role) return is_not("role", r.role, std::string(candidate.role));
  // Judged in the arithmetics the catalogue declares for it, in kAllScalars order.
  const auto& declared = mutants::judged_in(candidate.name).scalars;
  std::vector<std::string> judged;
  for (dp::Scalar s : dp::kAllScalars)
    if (std::find(declared.begin(), declared.end(), s) != declared.end())
      judged.emplace_back(dp::name(s));
  if (r.judged_in != judged)
    return std::string("judged_in: not the arithmetics declared for ") +
           std::string(candidate.name);
  const auto& props = dp::catalogue();
  if (r.cells.size() != props.size())
    return fmt::format("cells: {} cells, the catalogue has {} properties", r.cells.size(),
                       props.size());
  for (std::size_t i = 0; i < props.size(); ++i) {
    const mutants::Cell& c = r.cells[i];
    const dp::PropertyDef& def = props[i];
    const std::string where = "cell " + def.id;
    if (c.property_id != def.id) return is_not("cell property_id", c.property_id, def.id);
    if (c.applies != def.applies(candidate))
      return is_not((where + " applies").c_str(), c.applies, !c.applies);
    const auto runs_in = [&](const std::string& scalar) {
      return c.applies && std::any_of(def.scalars.begin(), def.scalars.end(),
                                      [&](dp::Scalar s) { return dp::name(s) == scalar; });
    };
    for (const auto* list : {&c.caught_in, &c.inconclusive_in})
      for (const std::string& scalar : *list)
        if (!runs_in(scalar))
          return fmt::format("{}: scalar '{}' is not one the property ran in", where, cut(scalar));
    const std::string f = within(where + " cases_to_catch", c.cases_to_catch, 0,
                                 c.caught_in.empty() ? 0 : mutants::most_self_check_cases(cases),
                                 "the self-check's cases, 0 when not caught");
    if (!f.empty()) return f;
  }
  return "";
}

std::string monte_carlo_unit_fault(const std::string& result, const analysis::McConfig& mc,
                                   std::int64_t begin, std::int64_t end) {
  analysis::McCounts c;
  try {
    c = decode_counts(result);
  } catch (const std::exception& ex) {
    return ex.what();
  }
  const int variants = static_cast<int>(mc.variants.size());
  const int arithmetics = static_cast<int>(mc.arithmetics.size());
  if (c.bins != mc.rate_bins) return is_not("bins", c.bins, mc.rate_bins);
  if (c.variants != variants) return is_not("variants", c.variants, variants);
  if (c.arithmetics != arithmetics) return is_not("arithmetics", c.arithmetics, arithmetics);
  const std::size_t bins = static_cast<std::size_t>(c.bins);
  const std::size_t per_bin = static_cast<std::size_t>(analysis::cells_per_bin(c.bins));
  const std::size_t cells = bins * per_bin;
  const std::size_t curves = static_cast<std::size_t>(variants) * arithmetics;
  for (const auto& [field, v, size] :
       {std::tuple<const char*, const std::vector<std::int64_t>*, std::size_t>{"trials", &c.trials,
                                                                               cells},
        {"ideal", &c.ideal, cells},
        {"near_limit", &c.near_limit, bins},
        {"accepted", &c.accepted, curves * cells},
        {"excess", &c.excess, curves * bins},
        {"missed", &c.missed, curves * bins},
        {"far_excess", &c.far_excess, curves * bins},
        {"far_missed", &c.far_missed, curves * bins},
        {"interrupted", &c.interrupted, curves * bins}})
    if (v->size() != size)
      return fmt::format("{}: {} entries, the run has {}", field, v->size(), size);
  // Trial i falls in bin i mod bins: the trials of [0, n) in bin b number ceil((n - b) / bins).
  const auto before = [&](std::int64_t n, std::int64_t b) {
    return n > b ? (n - b + c.bins - 1) / c.bins : 0;
  };
  for (std::size_t b = 0; b < bins; ++b) {
    std::int64_t t = 0, ideal = 0;
    std::string f;
    for (std::size_t j = b * per_bin; j < (b + 1) * per_bin; ++j) {
      if (c.trials[j] < 0) return fmt::format("trials[{}] is {}; accepted: >= 0", j, c.trials[j]);
      if (f.empty())
        f = within(fmt::format("ideal[{}]", j), c.ideal[j], 0, c.trials[j],
                   "within the cell's trials");
      t += c.trials[j];
      ideal += c.ideal[j];
    }
    if (!f.empty()) return f;
    const auto bin = static_cast<std::int64_t>(b);
    const std::int64_t want = before(end, bin) - before(begin, bin);
    if (t != want)
      return fmt::format("trials of bin {} sum to {}, trials {}-{} put {} in that bin", b, t, begin,
                         end, want);
    f = within(fmt::format("near_limit[{}]", b), c.near_limit[b], 0, t, "within the bin's trials");
    for (int a = 0; a < arithmetics && f.empty(); ++a)
      for (int k = 0; k < variants && f.empty(); ++k) {
        std::int64_t acc = 0;
        for (std::size_t j = b * per_bin; j < (b + 1) * per_bin && f.empty(); ++j) {
          const std::size_t i = c.cell_at(a, k, static_cast<int>(j));
          f = within(fmt::format("accepted[{}]", i), c.accepted[i], 0, c.trials[j],
                     "within the cell's trials");
          acc += c.accepted[i];
        }
        const std::size_t i = c.at(a, k, static_cast<int>(b));
        if (f.empty())
          f = within(fmt::format("excess[{}]", i), c.excess[i], 0, std::min(acc, t - ideal),
                     "within the accepts and the trials the ideal test rejected");
        if (f.empty())
          f = within(fmt::format("missed[{}]", i), c.missed[i], 0, std::min(t - acc, ideal),
                     "within the rejects and the trials the ideal test accepted");
        if (f.empty())
          f = within(fmt::format("far_excess[{}]", i), c.far_excess[i], 0, c.excess[i],
                     "within the bin's excess");
        if (f.empty())
          f = within(fmt::format("far_missed[{}]", i), c.far_missed[i], 0, c.missed[i],
                     "within the bin's missed");
        if (f.empty())  // an interrupted trial is a reject
          f = within(fmt::format("interrupted[{}]", i), c.interrupted[i], 0, t - acc,
                     "within the bin's rejects");
        // Every trial is decided by both tests: the variant's accepts, less those the ideal
        // test rejected, plus the ideal test's accepts it rejected, are the ideal's accepts.
        if (f.empty() && acc - c.excess[i] + c.missed[i] != ideal)
          f = fmt::format(
              "accepted, excess and missed of bin {} (curve {}) do not reconcile with "
              "the ideal test's accepts ({} - {} + {} != {})",
              b, a * variants + k, acc, c.excess[i], c.missed[i], ideal);
      }
    if (!f.empty()) return f;
  }
  return "";
}

std::string analysis_unit_fault(const std::string& result, bool figures, const Config& config,
                                const variants::Registry& reg) {
  reports::RecordPart p;
  try {
    p = reports::from_part_json(result);
  } catch (const std::exception& e) {
    return cut(e.what());
  }
  std::set<std::string> want;
  if (figures) {
    if (!p.accuracy.empty()) return "accuracy: rows in the figures' unit";
    std::vector<std::string> ids;
    for (const auto& f : p.figures) {
      ids.push_back(f.id);
      for (const auto& series : f.series)
        for (const auto& [x, y] : series.points)
          if (!std::isfinite(x) || !std::isfinite(y))
            return fmt::format("figures: {} '{}' has a point that is not finite", f.id,
                               cut(series.label));
    }
    const std::vector<std::string> expected{"figure-1", "figure-2", "figure-3"};
    if (ids != expected) return "figures: not figure-1, figure-2, figure-3 in order";
    for (const char* k : reports::metric_key::kFigureKeys) want.insert(k);
  } else {
    if (!p.figures.empty()) return "figures: figures in the comparison's unit";
    const auto entries = reg.entries();
    const std::size_t rows = entries.size() * properties::kAllScalars.size();
    if (p.accuracy.size() != rows)
      return fmt::format("accuracy: {} rows, the run has {}", p.accuracy.size(), rows);
    for (std::size_t i = 0; i < rows; ++i) {
      const auto& a = p.accuracy[i];
      const std::string v(entries[i / properties::kAllScalars.size()].name);
      const std::string sc(
          properties::name(properties::kAllScalars[i % properties::kAllScalars.size()]));
      if (a.variant != v || a.scalar != sc)
        return fmt::format("accuracy[{}]: {} in {}, the run's row is {} in {}", i, cut(a.variant),
                           cut(a.scalar), v, sc);
      if (a.samples < 0 || a.interrupted < 0 || a.samples + a.interrupted != config.cases)
        return fmt::format("accuracy[{}]: {} samples and {} interrupted, the run drew {}", i,
                           a.samples, a.interrupted, config.cases);
      for (const char* m : reports::metric_key::kAccuracyFields)
        want.insert(reports::metric_key::accuracy(v, sc, m));
    }
  }
  std::set<std::string> got;
  for (const auto& [k, v] : p.metrics) got.insert(k);
  if (got != want) {
    for (const auto& k : got)
      if (!want.count(k)) return "metrics: '" + cut(k) + "' is not one the unit gives";
    for (const auto& k : want)
      if (!got.count(k)) return "metrics: '" + k + "' missing";
  }
  return "";
}

}  // namespace dpcheck::verify
