#include "reports/report_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <regex>
#include <set>

#include "reports/board_screen.hpp"
#include "reports/case_text.hpp"
#include "reports/doc_helpers.hpp"
#include "reports/number_format.hpp"
#include "reports/section_titles.hpp"
#include "reports/sensitivity_text.hpp"
#include "reports/summary_document.hpp"
#include "reports/svg_writer.hpp"
#include "reports/system_section.hpp"

namespace dpcheck::reports {
namespace {

using namespace doc;
using Verdict = RequirementResult::Verdict;

doc::Section section(std::string title) {
  doc::Section s;
  s.anchor = heading_anchor(title);
  s.title = std::move(title);
  return s;
}

// A table, or the sentence saying there is nothing to tabulate (an empty table reads as
// a rendering fault).
void table_or(doc::Section& s, doc::Table t, std::string empty_text) {
  if (t.rows.empty()) {
    s.blocks.push_back(doc::Paragraph{{text(std::move(empty_text))}});
  } else {
    s.blocks.push_back(std::move(t));
  }
}

void list_or(doc::Section& s, const std::vector<std::string>& items, std::string empty_text) {
  if (items.empty()) return s.blocks.push_back(doc::Paragraph{{text(std::move(empty_text))}});
  doc::List l;
  for (const auto& i : items) l.items.push_back({text(i)});
  s.blocks.push_back(std::move(l));
}

/// How the oracle's digits are established, from the Arb library the run recorded.
std::string oracle_proof(const Provenance& p) {
  const auto arb = p.libraries.find("Arb");
  return arb == p.libraries.end() ? "not recorded"
                                  : "proven by ball arithmetic (Arb " + arb->second + ")";
}

// Past this many bytes a requirement's detail (every scalar's message, counterexample and
// replay command) is cut at a message boundary in the report; results.json keeps it whole,
// and the counterexamples are in the appendix.
constexpr std::size_t kDetailMax = 400;

// A matrix cell past this many bytes (a criterion listing every variant's bound, a measured
// value listing every scalar) is cut at a "; " boundary; results.json keeps it whole.
constexpr std::size_t kCellMax = 300;

std::string clipped(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  const auto at = text.rfind("; ", max);
  return clip(text, at == std::string::npos || at < max / 4 ? max : at, "") +
         " … (whole text in results.json)";
}

// A detail as text, its replay commands as code spans: they must copy from the raw
// Markdown as typed (text escaping would turn approx_dp into approx\_dp there).
Rich detail_spans(const std::string& detail) {
  std::string d = detail;
  bool cut = false;
  if (d.size() > kDetailMax) {
    const auto at = d.rfind("; ", kDetailMax);
    d = clip(d, at == std::string::npos || at < kDetailMax / 4 ? kDetailMax : at, "");
    cut = true;
  }
  Rich out;
  std::size_t pos = 0;
  while (true) {
    // properties/driver.cpp quotes a line with ' unless it holds one (hexadecimal words).
    const auto single = d.find("dpcheck replay '", pos), dbl = d.find("dpcheck replay \"", pos);
    const auto start = std::min(single, dbl);
    if (start == std::string::npos) break;
    const char quote = start == single ? '\'' : '"';
    const auto end = d.find(quote, start + 16);
    if (end == std::string::npos) break;
    for (auto& span : with_case_decimals(d.substr(pos, start - pos)))
      out.push_back(std::move(span));
    out.push_back(code(d.substr(start, end + 1 - start)));
    pos = end + 1;
  }
  for (auto& span : with_case_decimals(d.substr(pos))) out.push_back(std::move(span));
  if (cut) {
    out.push_back(
        text("; … (cut here; the whole text is in results.json, every counterexample "
             "with its replay command in the "));
    out.push_back(link(kAppendixTitle, "#" + heading_anchor(kAppendixTitle)));
    out.push_back(text(")"));
  }
  return out;
}

doc::Section memo_reproduction(const RunRecord& r) {
  auto s = section("Memo reproduction");
  s.blocks.push_back(doc::Paragraph{
      {text("The memo's figures beside dpcheck's values. Certified digits are " +
            oracle_proof(r.provenance) +
            ": every real in the oracle's error ball rounds to the digits shown; \"measured\" "
            "marks values taken from the variants' behaviour.")}});
  doc::Table t{{"Key", "Quantity", "Memo", "dpcheck", "Unit", "Certified digits"}, {}};
  for (const auto& [key, q] : r.memo_values) {
    t.rows.push_back({code_cell(key), cell(q.label.empty() ? key : q.label),
                      cell(q.memo_figure.empty() ? "(not printed)" : q.memo_figure,
                           q.memo_figure.empty() ? Tone::muted : Tone::none),
                      code_cell(q.decimal.empty() ? format_number(q.value, 17) : q.decimal),
                      cell(q.unit),
                      q.certified_digits > 0 ? cell(std::to_string(q.certified_digits))
                                             : cell("measured", Tone::muted)});
  }
  table_or(s, t, "No memo values in this run.");
  return s;
}

doc::Section traceability(const RunRecord& r) {
  auto s = section("Traceability matrix");
  s.blocks.push_back(doc::Paragraph{
      {text("One row per requirement and variant. The margin is how far inside (+) or outside "
            "(−) the acceptance criterion the measured value lies.")}});

  s.blocks.push_back(doc::Heading{"Requirements"});
  doc::Table req{{"Requirement", "Statement", "Source", "Method"}, {}, {14, 58, 16, 12}};
  std::set<std::string> seen;
  for (const auto& q : r.requirements) {
    if (!seen.insert(q.requirement_id).second) continue;
    req.rows.push_back({cell(q.requirement_id), cell(q.statement), cell(q.source), cell(q.method)});
  }
  table_or(s, req, "No requirements were evaluated.");

  s.blocks.push_back(doc::Heading{"Matrix"});
  // The tolerance shares the Expected cell: it is part of the criterion, and a ninth column
  // would not fit a printed page.
  doc::Table m{{"Requirement", "Variant", "Check", "Expected (tolerance)", "Measured", "Margin",
                "Verdict", "Gates"},
               {},
               {9, 9, 9, 24, 26, 8, 10, 5}};
  const RequirementResult* above = nullptr;
  for (const auto& q : r.requirements) {
    // The criterion is the requirement's; repeated for each variant it would double the
    // table's length.
    const bool same = above && above->requirement_id == q.requirement_id &&
                      above->expected == q.expected && above->tolerance == q.tolerance;
    above = &q;
    const Cell expected =
        same ? cell("as in the row above", Tone::muted)
             : cell(clipped(q.expected, kCellMax) +
                    (q.tolerance.empty() ? "" : "\ntolerance: " + clipped(q.tolerance, kCellMax)));
    m.rows.push_back({cell(q.requirement_id), code_cell(q.variant), cell(q.check), expected,
                      cell(clipped(q.measured, kCellMax)), cell(q.margin),
                      // a row whose evidence in a gated scalar showed nothing is not met (two
                      // lines: a verdict cell does not wrap, and the column is FINDING-wide)
                      q.verdict == Verdict::not_evaluated && q.detail.rfind("not shown", 0) == 0
                          ? cell("NOT\nSHOWN", Tone::fail)
                          : verdict_cell(q.verdict),
                      cell(q.gating ? "yes" : "no")});
  }
  table_or(s, m, "No requirement was evaluated.");

  List details;
  for (const auto& q : r.requirements) {
    if (q.detail.empty() || q.verdict == Verdict::pass) continue;
    Rich item{strong(q.requirement_id), text(" / "), code(q.variant), text(": ")};
    for (auto& span : detail_spans(q.detail)) item.push_back(std::move(span));
    details.items.push_back(std::move(item));
  }
  if (!details.items.empty()) {
    s.blocks.push_back(doc::Heading{"Details of failures and findings"});
    s.blocks.push_back(std::move(details));
  }
  s.blocks.push_back(doc::Heading{"Requirements with no check"});
  list_or(s, r.requirements_without_check, "None: every requirement has a check.");
  s.blocks.push_back(doc::Heading{"Checks with no requirement"});
  list_or(s, r.checks_without_requirement, "None: every check traces to a requirement.");
  return s;
}

doc::Section figures(const RunRecord& r) {
  auto s = section("Figures");
  std::set<std::string> files;
  for (std::size_t i = 0; i < r.figures.size(); ++i) {
    const auto& f = r.figures[i];
    const std::string file = figure_file_name(f);
    if (!files.insert(file).second) {
      throw std::invalid_argument("two figures share the id '" + f.id + "'");
    }
    // The caption numbers the figure itself ("Figure 4."): a title's own number, which the
    // SVG file shows standing alone, is not said twice.
    std::string title = f.title;
    static const std::regex numbered(R"(^Figure [0-9]+\. )");
    title = std::regex_replace(title, numbered, "", std::regex_constants::format_first_only);
    s.blocks.push_back(
        doc::FigureBlock{static_cast<int>(i) + 1, "figures/" + file, title, f.caption, to_svg(f)});
  }
  if (r.figures.empty()) s.blocks.push_back(doc::Paragraph{{text("No figures in this run.")}});
  return s;
}

doc::Section variant_comparison(const RunRecord& r) {
  auto s = section("Variant comparison");
  s.blocks.push_back(doc::Paragraph{
      {text("Error of each variant against the oracle, per scalar type. The worst input is "
            "given as round-trip hex-float case text; λ is measured from the variant's own "
            "accept decisions.")}});
  std::vector<std::string> scalars;
  for (const auto& a : r.accuracy) {
    if (std::find(scalars.begin(), scalars.end(), a.scalar) == scalars.end()) {
      scalars.push_back(a.scalar);
    }
  }
  for (const auto& sc : scalars) {
    s.blocks.push_back(doc::Heading{"Scalar type " + sc});
    doc::Table t{
        {"Variant", "Samples", "Max error (ulps)", "RMS error (ulps)", "Max error (arcsec)",
         "RMS error (arcsec)", "Worst input", "Max norm deviation", "λ (deg/s)", "Cosines above 1"},
        {},
        {12, 7, 8, 8, 8, 8, 25, 8, 8, 8}};
    for (const auto& a : r.accuracy) {
      if (a.scalar != sc) continue;
      // A pair the flight arithmetic could not finish is not a sample; say how many.
      const Cell samples = a.interrupted == 0
                               ? cell(std::to_string(a.samples))
                               : cell(std::to_string(a.samples) + " (" +
                                          std::to_string(a.interrupted) + " interrupted)",
                                      Tone::finding);
      t.rows.push_back({code_cell(a.variant), samples, num_cell(a.max_err_ulps, 4),
                        num_cell(a.rms_err_ulps, 4), num_cell(a.max_err_arcsec, 4),
                        num_cell(a.rms_err_arcsec, 4), code_cell(a.worst_input),
                        num_cell(a.max_norm_deviation, 4), num_cell(a.lambda_deg_s, 6),
                        cell(std::to_string(a.cosines_above_one),
                             a.cosines_above_one > 0 ? Tone::finding : Tone::none)});
    }
    s.blocks.push_back(std::move(t));
  }
  if (scalars.empty()) s.blocks.push_back(doc::Paragraph{{text("No accuracy sweep in this run.")}});
  return s;
}

doc::Section flight_arithmetic(const RunRecord& r) {
  auto s = section("Flight arithmetic (AP-101)");
  const FlightArithmetic& f = r.flight;
  if (f.lambdas.empty()) {
    s.blocks.push_back(doc::Paragraph{{text("No flight-arithmetic measurement in this run.")}});
    return s;
  }
  s.blocks.push_back(doc::Paragraph{
      {text("Every variant also runs in the AP-101's own arithmetic: System/360 hexadecimal "
            "floating point, emulated bit for bit (hfp32 = HAL/S SCALAR, short; hfp64 = "
            "DOUBLE, long). λ below is measured from each variant's accept decisions at the "
            "memo's point (δ = 0.002 rad, STS-1), under both readings of the short add, and with "
            "the "
            "idealized run-time forms beside the routines as coded (the sensitivity to "
            "RT-SQRT, RT-UNIT, RT-CROSS in hfp32 and RT-DSQRT, RT-UNIT-LONG, RT-CROSS-LONG in "
            "hfp64; ids: Assumption register). TOL12 is stored as "),
       code(f.tol12_word),
       text(fmt::format("; one step of the short format in cos ρ near TOL12 moves the limit "
                        "angle by {:.3g} % of λ_ideal.",
                        f.cosine_step_fraction * 100))}});
  doc::Table t{
      {"Variant", "Scalar", "Add policy", "λ (deg/s)", "λ/λ_ideal − 1",
       "λ, idealized routines (deg/s)", "Derived window (deg/s)", "Emulator check", "Rests on"},
      {}};
  for (const auto& l : f.lambdas) {
    t.rows.push_back(
        {code_cell(l.variant), cell(l.scalar), cell(l.add_policy), num_cell(l.lambda_deg_s, 7),
         cell(fmt::format("{:+.4g} %", l.excess * 100)),
         l.idealized_lambda_deg_s > 0 ? num_cell(l.idealized_lambda_deg_s, 7)
                                      : cell("—", Tone::muted),
         l.window_hi_deg_s > 0 ? cell(fmt::format("[{}, {}]", format_number(l.window_lo_deg_s, 6),
                                                  format_number(l.window_hi_deg_s, 6)))
                               : cell("none derived", Tone::muted),
         // The window counts truncations: as wide as the errors a verdict would judge, so it
         // checks the emulator (R-FLIGHT-LAMBDA), never the variant (issue 22: no green PASS).
         l.window_hi_deg_s == 0 ? cell("—", Tone::muted)
         : l.inside_window      ? cell("consistent", Tone::muted)
                                : cell("INCONSISTENT", Tone::fail),
         cell(doc::join_ids(l.rests_on))});
  }
  s.blocks.push_back(std::move(t));
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "The derived window counts the truncations each variant's test can make, so it is as "
      "wide as the errors it would judge: λ inside it says the emulator is consistent with "
      "itself (self-check R-FLIGHT-LAMBDA), not that the variant works. Whether λ is "
      "acceptable in the flight arithmetic is R-LOS-SENS in the plan table of the Summary. "
      "Hexadecimal events counted over these measurements (each stores a true "
      "zero, as the machine does with the mask off): {} exponent underflows, {} significance "
      "(zero fraction from add/subtract).",
      f.underflows, f.significance))}});
  list_or(s, f.semantics, "No semantics recorded.");
  return s;
}

struct Outcome {
  std::string word;
  Tone tone;
};

/// What a not-resolvable run gives as its reason ("" otherwise): its `unresolved` text
/// after "not resolvable in <scalar>: ".
std::string unresolved_why(const PropertyRun& p) {
  const auto colon = p.unresolved.find(": ");
  return colon == std::string::npos ? p.unresolved : p.unresolved.substr(colon + 2);
}

Outcome outcome(const PropertyRun& p) {
  // Nothing shown in this scalar: never "passed", whatever the expectation.
  if (p.status == "not-resolvable") return {"not resolvable", Tone::muted};
  if (!p.as_expected) return {"UNEXPECTED: " + p.status, Tone::fail};
  if (p.status == "passed") return {"passed", Tone::pass};
  if (p.expectation == "finding") return {"finding", Tone::finding};
  return {"counterexample expected", Tone::none};
}

template <class F>
std::vector<std::string> distinct(const std::vector<PropertyRun>& runs, F key) {
  std::vector<std::string> out;
  for (const auto& p : runs) {
    const std::string k = key(p);
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

// One matrix cell: the scalars grouped by outcome, then the cases run.
Cell matrix_cell(const std::vector<const PropertyRun*>& runs,
                 const std::vector<std::string>& all_scalars) {
  if (runs.empty()) return cell("not applicable", Tone::muted);
  std::vector<std::pair<std::string, std::string>> groups;  // outcome → scalars
  Tone tone = Tone::none;
  for (const auto* p : runs) {
    const Outcome o = outcome(*p);
    if (o.tone == Tone::fail || (o.tone == Tone::finding && tone != Tone::fail)) tone = o.tone;
    auto g = std::find_if(groups.begin(), groups.end(), [&](auto& x) { return x.first == o.word; });
    if (g == groups.end()) {
      groups.emplace_back(o.word, p->scalar);
    } else {
      g->second += ", " + p->scalar;
    }
  }
  std::string t;
  for (const auto& [word, scalars] : groups) t += (t.empty() ? "" : "\n") + word + ": " + scalars;
  std::string na;
  for (const auto& sc : all_scalars) {
    const bool ran = std::any_of(runs.begin(), runs.end(),
                                 [&](const PropertyRun* p) { return p->scalar == sc; });
    if (!ran) na += (na.empty() ? "" : ", ") + sc;
  }
  if (!na.empty()) t += "\nnot applicable: " + na;
  const bool same = std::all_of(runs.begin(), runs.end(), [&](const PropertyRun* p) {
    return p->cases_run == runs[0]->cases_run;
  });
  if (same) {
    t += "\n" + std::to_string(runs[0]->cases_run) + (runs.size() > 1 ? " cases each" : " cases");
  } else {
    std::string cases;
    for (const auto* p : runs)
      cases += (cases.empty() ? "" : ", ") + p->scalar + " " + std::to_string(p->cases_run);
    t += "\ncases: " + cases;
  }
  return cell(t, tone);
}

// rapidcheck records a tag as the printed value, quotes included.
std::string tag_name(const std::string& raw) {
  if (raw.size() >= 2 && raw.front() == '"' && raw.back() == '"')
    return raw.substr(1, raw.size() - 2);
  return raw;
}

doc::Section property_results(const RunRecord& r) {
  auto s = section("Property results");
  if (r.properties.empty()) {
    s.blocks.push_back(Paragraph{{text("No properties were run.")}});
    return s;
  }
  const auto props = distinct(r.properties, [](const PropertyRun& p) { return p.property_id; });
  const auto variants = distinct(r.properties, [](const PropertyRun& p) { return p.variant; });
  const auto scalars = distinct(r.properties, [](const PropertyRun& p) { return p.scalar; });
  s.blocks.push_back(Paragraph{
      {text("One row per property, one column per variant; each cell gives the outcome per "
            "scalar type: passed; counterexample expected (the property is known not to hold "
            "for this variant, and the run found one); finding (a claim of the memo that does "
            "not hold, reported as a finding); not resolvable (nothing failed, nothing shown: "
            "see the appendix); "
            "UNEXPECTED (a failed gate); not applicable (not run). Every run with its seed, its "
            "counterexample and its replay command is "
            "in the "),
       link(kAppendixTitle, "#" + heading_anchor(kAppendixTitle)),
       text(", and in results.json.")}});
  Table t{{"Property"}, {}, {}};
  const int first = variants.size() > 4 ? 20 : 28;
  t.widths.push_back(first);
  for (const auto& v : variants) {
    t.header.push_back(v);
    t.widths.push_back((100 - first) / static_cast<int>(variants.size()));
  }
  for (const auto& id : props) {
    std::string title;
    std::vector<Cell> row;
    for (const auto& v : variants) {
      std::vector<const PropertyRun*> runs;
      for (const auto& p : r.properties)
        if (p.property_id == id && p.variant == v) runs.push_back(&p), title = p.title;
      row.push_back(matrix_cell(runs, scalars));
    }
    row.insert(row.begin(), cell(id + "\n" + title));
    t.rows.push_back(std::move(row));
  }
  s.blocks.push_back(std::move(t));

  // The generators tag each case "<separation>/<orientation>[:<vector region>]/<delta class>"
  // (the λ properties "<λ point>/<sign of δ>"); each part is counted over every run.
  s.blocks.push_back(Heading{"Region coverage"});
  s.blocks.push_back(Paragraph{
      {text("Cases per generator region, summed over every variant and scalar type of the "
            "property. A case's tag is <separation>/<orientation>[:<vector region>]/<δ class> "
            "(the λ properties: <λ point>/<sign of δ>); each part of the tag is counted on its "
            "own.")}});
  Table cov{{"Property", "Separation (tag part 1)", "Orientation (part 2)", "δ class (part 3)"},
            {},
            {16, 36, 30, 18}};
  for (const auto& id : props) {
    std::map<std::string, long> parts[3];
    for (const auto& p : r.properties) {
      if (p.property_id != id) continue;
      for (const auto& [raw, n] : p.distribution) {
        const std::string tag = tag_name(raw);
        std::size_t start = 0;
        for (int level = 0; level < 3; ++level) {
          const auto slash = level < 2 ? tag.find('/', start) : std::string::npos;
          parts[level][tag.substr(start, slash == std::string::npos ? slash : slash - start)] += n;
          if (slash == std::string::npos) break;
          start = slash + 1;
        }
      }
    }
    std::vector<Cell> row{cell(id)};
    for (const auto& part : parts) {
      std::string c;
      for (const auto& [k, n] : part) c += (c.empty() ? "" : ", ") + k + " " + std::to_string(n);
      row.push_back(c.empty() ? cell("—", Tone::muted) : cell(c));
    }
    cov.rows.push_back(std::move(row));
  }
  s.blocks.push_back(std::move(cov));
  return s;
}

/// Each reason a property could not resolve what it tests, once, with the scalars and
/// variants it was given for: "not resolvable in float, hfp32 (approx_dp, exact_dp): <why>".
void unresolved_list(doc::Section& s, const RunRecord& r) {
  struct Reason {
    std::string property, why;
    std::vector<std::string> scalars, variants;
  };
  std::vector<Reason> reasons;
  auto add = [](std::vector<std::string>& v, const std::string& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto& p : r.properties) {
    if (p.status != "not-resolvable") continue;
    const std::string why = unresolved_why(p);
    auto at = std::find_if(reasons.begin(), reasons.end(), [&](const Reason& x) {
      return x.property == p.property_id && x.why == why;
    });
    if (at == reasons.end()) at = reasons.insert(reasons.end(), Reason{p.property_id, why, {}, {}});
    add(at->scalars, p.scalar);
    add(at->variants, p.variant);
  }
  if (reasons.empty()) return;
  s.blocks.push_back(Heading{"Not resolvable: nothing shown"});
  s.blocks.push_back(Paragraph{
      {text("These runs cannot show what the property detects; a row whose only evidence in a "
            "gated scalar is one of them is NOT SHOWN.")}});
  List l;
  for (const Reason& x : reasons)
    l.items.push_back({strong(x.property), text(" not resolvable in " + join_ids(x.scalars) + " (" +
                                                join_ids(x.variants) + "): " + x.why)});
  s.blocks.push_back(std::move(l));
}

doc::Section property_appendix(const RunRecord& r) {
  auto s = section(kAppendixTitle);
  s.blocks.push_back(Paragraph{
      {text("Every property run: its outcome and the cases judged (with how many of them lay "
            "outside the requirement's operating domain and how many were discarded, when any; "
            "\"most\" when they outnumber the judged ones; the reasons for \"not resolvable\" "
            "follow the table). The scalar types of one property and variant with the same outcome "
            "and count share "
            "a row. Each run's seed is derived from the run seed and the property, variant and "
            "scalar names, so the run seed replays every run; results.json lists each run's "
            "seed and its distribution over generator regions.")}});
  Table t{{"Property", "Variant", "Scalars", "Outcome", "Cases"}, {}, {20, 18, 27, 17, 18}};
  // Consecutive runs of one property and variant, grouped by (outcome, cases).
  for (std::size_t i = 0; i < r.properties.size();) {
    std::size_t j = i;
    while (j < r.properties.size() && r.properties[j].property_id == r.properties[i].property_id &&
           r.properties[j].variant == r.properties[i].variant)
      ++j;
    std::vector<std::pair<std::string, std::string>> keys;  // (outcome, cases), first seen
    std::vector<std::string> scalars;
    std::vector<Tone> tones;
    for (std::size_t k = i; k < j; ++k) {
      const PropertyRun& p = r.properties[k];
      const Outcome o = outcome(p);
      std::string cases = std::to_string(p.cases_run);
      if (p.discards > p.cases_run)  // mostly discarded: say so with the counts
        cases += fmt::format(" ({} outside, {} of {} discarded: most)", p.outside, p.discards,
                             p.discards + p.cases_run);
      else if (p.outside > 0 || p.discards > 0)
        cases += fmt::format(" ({} outside, {} discarded)", p.outside, p.discards);
      const std::pair<std::string, std::string> key{o.word, cases};
      const auto at = std::find(keys.begin(), keys.end(), key);
      if (at == keys.end()) {
        keys.push_back(key);
        scalars.push_back(p.scalar);
        tones.push_back(o.tone);
      } else {
        scalars[static_cast<std::size_t>(at - keys.begin())] += ", " + p.scalar;
      }
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      t.rows.push_back({cell(r.properties[i].property_id), code_cell(r.properties[i].variant),
                        cell(scalars[k]), cell(keys[k].first, tones[k]), cell(keys[k].second)});
    }
    i = j;
  }
  table_or(s, t, "No properties were run.");
  unresolved_list(s, r);

  bool any = false;
  for (const auto& p : r.properties) {
    if (p.counterexample.empty()) continue;
    if (!any) {
      s.blocks.push_back(Heading{"Shrunk counterexamples"});
      s.blocks.push_back(Paragraph{
          {text("Each case as the command that re-checks it bit for bit (the values as "
                "round-trip hex floats, which replay reads), and in decimal: to 17 significant "
                "digits for a double (they round-trip it), exactly for the words of the "
                "hexadecimal formats (hfp32, hfp64).")}});
    }
    any = true;
    List l;
    // The replay command holds the case as hex floats; without one the case stands alone.
    if (p.replay.empty()) l.items.push_back({text("case: "), code(p.counterexample)});
    if (!p.replay.empty()) l.items.push_back({text("replay: "), code(p.replay)});
    l.items.push_back({text("decimal: "), code(case_decimal(p.counterexample))});
    s.blocks.push_back(Paragraph{
        {strong(p.property_id), text(" · "), code(p.variant),
         text(" · " + p.scalar + " · " + outcome(p).word + ": " + clipped(p.message, kCellMax))}});
    s.blocks.push_back(std::move(l));
  }
  // What failed outside the domain is information for the reviewer, never a gate.
  bool outside = false;
  for (const auto& p : r.properties) {
    if (p.outside_failed == 0) continue;
    if (!outside)
      s.blocks.push_back(Heading{"Outside the operating domain (information, not gated)"});
    outside = true;
    s.blocks.push_back(
        Paragraph{{strong(p.property_id), text(" · "), code(p.variant),
                   text(" · " + p.scalar + ": " + std::to_string(p.outside_failed) + " of " +
                        std::to_string(p.outside) + " cases outside " + p.domain +
                        " fail there; the first: " + p.outside_example)}});
  }
  return s;
}

doc::Section mutants(const RunRecord& r) {
  auto s = section("Mutant self-check");
  // A mutant counts as caught when caught in every arithmetic it is judged in; a benign
  // candidate as a false positive when caught in any.
  auto everywhere = [](const MutantRun& m) {
    return !m.judged_in.empty() && m.caught_in.size() == m.judged_in.size();
  };
  int harmful = 0, caught = 0, benign = 0, flagged = 0;
  for (const auto& m : r.mutants) {
    (m.benign ? benign : harmful) += 1;
    if (m.benign ? !m.caught_in.empty() : everywhere(m)) (m.benign ? flagged : caught) += 1;
  }
  auto rate = [](int k, int n) {
    return n == 0 ? std::string("n/a") : fmt::format("{:.1f} %", 100.0 * k / n);
  };
  s.blocks.push_back(doc::Paragraph{
      {text("Each mutant is a deliberately broken variant; the harness must catch every one, "
            "or its passing verdicts mean nothing. Each benign candidate is a correct "
            "re-implementation of a production variant; the harness must catch none, or it "
            "blocks correct change requests. Both are judged on the requirements' operating "
            "domains, each in the arithmetics it is meant for (a mutant where it is meant to "
            "be harmful, a benign candidate where it is meant to be correct), the AP-101's "
            "hfp32 and hfp64 included, and counted per arithmetic.")}});
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "Catch rate: {} of {} mutants caught in every arithmetic they are judged in ({}). "
      "False-positive rate: {} of {} benign candidates caught in some arithmetic ({}).",
      caught, harmful, rate(caught, harmful), flagged, benign, rate(flagged, benign)))}});
  doc::Table rates{{"Arithmetic", "Mutants caught", "Catch rate", "Benign caught",
                    "False-positive rate", "Verdict"},
                   {}};
  for (const auto& x : r.mutant_rates) {
    const bool ok = x.mutants_caught == x.mutants && x.benign_caught == 0;
    rates.rows.push_back({cell(x.arithmetic),
                          cell(fmt::format("{} of {}", x.mutants_caught, x.mutants)),
                          cell(rate(x.mutants_caught, x.mutants)),
                          cell(fmt::format("{} of {}", x.benign_caught, x.benign)),
                          cell(rate(x.benign_caught, x.benign)),
                          ok ? cell("PASS", Tone::pass) : cell("FAIL", Tone::fail)});
  }
  table_or(s, rates, "No rates per arithmetic were recorded.");
  auto join = [](const std::vector<std::string>& xs) {
    std::string out;
    for (const auto& x : xs) out += (out.empty() ? "" : ", ") + x;
    return out;
  };
  // Six names in nearly every row would say nothing: "all" for every arithmetic, and each
  // reason for leaving some out once, below the tables, with the entries it applies to.
  const std::size_t arithmetics = r.mutant_rates.empty() ? 6 : r.mutant_rates.size();
  std::vector<std::pair<std::string, std::vector<std::string>>> reasons;
  auto judged = [&](const MutantRun& m) {
    if (m.judged_in.empty()) return std::string("n/a");
    if (m.judged_in.size() >= arithmetics && m.not_judged_why.empty()) return std::string("all");
    std::size_t k = 0;
    while (k < reasons.size() && reasons[k].first != m.not_judged_why) ++k;
    if (k == reasons.size()) reasons.push_back({m.not_judged_why, {}});
    reasons[k].second.push_back(m.mutant);
    return join(m.judged_in) + " (note " + std::to_string(k + 1) + ")";
  };
  auto caught_in = [&](const MutantRun& m) {
    if (m.caught_in.empty()) return std::string("nowhere");
    if (m.caught_in == m.judged_in)
      return std::string(m.benign ? "every one judged" : "all judged");
    return join(m.caught_in);
  };
  doc::Table t{{"Mutant", "Impersonates", "What it breaks", "Judged in", "Caught in", "Caught by",
                "Verdict"},
               {}};
  doc::Table b{{"Benign candidate", "Re-implements", "How", "Judged in", "Caught in", "Caught by",
                "Verdict"},
               {}};
  for (const auto& m : r.mutants) {
    const std::string by = join(m.caught_by);
    if (m.benign) {
      b.rows.push_back({code_cell(m.mutant), code_cell(m.role), cell(m.summary), cell(judged(m)),
                        cell(caught_in(m)), cell(by.empty() ? "nothing" : by),
                        m.caught_in.empty() ? cell("NOT CAUGHT", Tone::pass)
                                            : cell("FALSE POSITIVE", Tone::fail)});
      continue;
    }
    t.rows.push_back({code_cell(m.mutant), code_cell(m.role), cell(m.summary), cell(judged(m)),
                      cell(caught_in(m)), cell(by.empty() ? "nothing" : by),
                      everywhere(m) ? cell("CAUGHT", Tone::pass) : cell("NOT CAUGHT", Tone::fail)});
  }
  table_or(s, t, "No mutants were run.");
  table_or(s, b, "No benign candidates were run.");
  for (std::size_t k = 0; k < reasons.size(); ++k)
    s.blocks.push_back(
        doc::Paragraph{{text(fmt::format("Note {}: not judged in ", k + 1) + reasons[k].first +
                             " (" + join(reasons[k].second) + ").")}});
  return s;
}

doc::Section baseline(const RunRecord& r) {
  auto s = section("Baseline comparison");
  doc::Table t{{"Metric", "Baseline", "Current", "|Δ|", "Tolerance", "Verdict"}, {}};
  for (const auto& b : r.baseline) {
    t.rows.push_back({code_cell(b.metric), num_cell(b.baseline, 10), num_cell(b.current, 10),
                      num_cell(std::abs(b.current - b.baseline), 4), num_cell(b.tolerance, 4),
                      b.regressed ? cell("REGRESSED", Tone::fail) : cell("ok", Tone::pass)});
  }
  table_or(s, t, "No baseline given (run with --baseline results.json to compare).");
  return s;
}

doc::Section provenance(const RunRecord& r) {
  const auto& p = r.provenance;
  auto s = section("Provenance");
  doc::Table t{{"Item", "Value"}, {}};
  t.rows.push_back({cell("dpcheck version"), cell(p.tool_version)});
  t.rows.push_back(
      {cell("Git commit"),
       code_cell(p.git_commit + (p.git_dirty ? " (dirty: uncommitted changes)" : " (clean)"))});
  t.rows.push_back({cell("Compiler"), cell(p.compiler)});
  t.rows.push_back({cell("Compiler flags"), code_cell(p.compiler_flags)});
  t.rows.push_back({cell("Build type"), cell(p.build_type)});
  t.rows.push_back({cell("Oracle digits"), cell(oracle_proof(p))});
  for (const auto& [name, version] : p.libraries) {
    t.rows.push_back({cell("Library " + name), cell(version)});
  }
  t.rows.push_back({cell("Seed"), code_cell(std::to_string(p.seed))});
  t.rows.push_back({cell("Cases per property"), cell(std::to_string(p.cases))});
  t.rows.push_back({cell("Configuration"), cell(p.config_source)});
  t.rows.push_back({cell("Configuration SHA-256"), code_cell(p.config_sha256)});
  t.rows.push_back({cell("Date (UTC)"), cell(p.date_utc)});
  t.rows.push_back({cell("Command line"), code_cell(p.command_line)});
  s.blocks.push_back(std::move(t));
  s.blocks.push_back(doc::Heading{"Effective configuration"});
  s.blocks.push_back(doc::Code{p.config_canonical});
  return s;
}

// Every headline flight number under the baseline and each alternative (issue 19, item 4).
void sensitivity_table(doc::Section& s, const SensitivitySection& sens) {
  s.blocks.push_back(doc::Heading{"Sensitivity"});
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "Each headline flight number under the baseline ({}) and under each alternative of the "
      "assumptions it rests on. Its conclusion is its verdict against the plans' tolerance, {} "
      "steps ({:.3g} %): λ/λ_ideal − 1 within it (at the memo's point); through TNB_CL in the "
      "plan SCALAR, the 50 % rate's ratio to the ideal test's within it read with {} standard "
      "errors, and no far decision (a trial outside the band decided otherwise than by the ideal "
      "test). The Monte Carlo alternatives run {} trials each. \"changes\" marks a conclusion "
      "that differs from the baseline's; n/a: the number does not rest on the assumption.",
      sens.baseline, sens.tolerance_steps, sens.tolerance * 100, sens.ratio_sigmas,
      sens.trials))}});
  // Short headers (the label up to its parenthesis; the whole label in the sentence below)
  // and fixed widths keep the table on the page.
  doc::Table t{{"Number", "Baseline"}, {}, {20, 10}};
  std::string columns;
  for (const auto& a : sens.alternatives) {
    t.header.push_back(a.assumption + ": " + a.label.substr(0, a.label.find(" (")));
    t.widths.push_back(70 / static_cast<int>(sens.alternatives.size()));
    columns += (columns.empty() ? "" : "; ") + a.assumption + ": " + a.label;
  }
  std::vector<std::string> notes;
  for (const auto& row : sens.rows) {
    std::vector<doc::Cell> cells{cell(sensitivity_number(row)),
                                 cell(sensitivity_value(row, row.baseline))};
    for (std::size_t j = 0; j < sens.alternatives.size(); ++j) {
      if (j >= row.alternatives.size()) {
        cells.push_back(cell("missing", Tone::fail));
        continue;
      }
      const auto& c = row.alternatives[j];
      if (!c.applicable) {
        cells.push_back(cell("n/a", Tone::muted));
        const std::string n =
            sens.alternatives[j].assumption + " for " + row.quantity + ": " + c.note;
        if (std::find(notes.begin(), notes.end(), n) == notes.end()) notes.push_back(n);
        continue;
      }
      cells.push_back(c.changes ? cell("changes: " + sensitivity_value(row, c), Tone::finding)
                                : cell(sensitivity_value(row, c)));
    }
    t.rows.push_back(std::move(cells));
  }
  table_or(s, t, "No headline flight numbers in this run.");
  if (!columns.empty())
    s.blocks.push_back(doc::Paragraph{{text("The alternatives: " + columns + ".")}});
  if (!notes.empty()) {
    std::string n = "Not applicable: ";
    for (std::size_t i = 0; i < notes.size(); ++i) n += (i == 0 ? "" : "; ") + notes[i];
    s.blocks.push_back(doc::Paragraph{{text(n + ".")}});
  }
  if (const std::string c = sensitivity_changes(sens); !c.empty())
    s.blocks.push_back(doc::Paragraph{{text(c)}});
}

doc::Section assumptions(const RunRecord& r) {
  auto s = section("Assumptions");
  s.blocks.push_back(doc::Paragraph{
      {text("TOL12 cases marked as assumptions are not given in the memo text: their values "
            "are configuration, stated here so that no result rests on a silent constant.")}});
  doc::Table t{{"TOL12 case", "TOL12", "λ ideal (deg/s)", "Basis", "Note"}, {}};
  for (const auto& c : r.tol_cases) {
    t.rows.push_back({cell(c.name), code_cell(c.tol12_decimal), cell(c.lambda_ideal_deg_s),
                      c.assumption ? cell("assumption", Tone::finding) : cell("memo"),
                      cell(c.note)});
  }
  table_or(s, t, "No TOL12 cases configured.");
  s.blocks.push_back(doc::Heading{"Assumption register"});
  s.blocks.push_back(doc::Paragraph{
      {text("Every modelling assumption a result rests on, with its source and its "
            "alternatives. Each finding, flight λ and debris row names the ids it depends on.")}});
  doc::Table reg{{"Id", "Assumed", "Source", "Alternatives"}, {}};
  for (const auto& a : r.assumption_register)
    reg.rows.push_back({code_cell(a.id), cell(a.what), cell(a.source), cell(a.alternatives)});
  table_or(s, reg, "No assumptions recorded.");
  if (r.sensitivity.ran) sensitivity_table(s, r.sensitivity);
  return s;
}

}  // namespace

doc::Document build_document(const RunRecord& r) {
  doc::Document d;
  d.title = "dpcheck verification report" + (r.case_name.empty() ? "" : ": " + r.case_name);
  d.subtitle = {text("Change request "),
                strong(r.change_request.empty() ? "none named" : r.change_request),
                text(" · candidate "),
                code(r.candidate),
                text(" · " + r.provenance.date_utc + " · "),
                strong(r.passed ? "PASS" : "FAIL", r.passed ? Tone::pass : Tone::fail)};
  d.print_header =
      "dpcheck · change request " +
      (r.change_request.empty() ? std::string("none named") : clip(r.change_request, 80, "…")) +
      " · candidate " + clip(r.candidate, 60, "…") + " · " + (r.passed ? "PASS" : "FAIL");
  d.lead = board_screen(r, "");
  d.sections = {build_summary_section(r, ""),
                memo_reproduction(r),
                traceability(r),
                figures(r),
                variant_comparison(r),
                flight_arithmetic(r),
                property_results(r),
                mutants(r),
                baseline(r),
                provenance(r),
                assumptions(r),
                property_appendix(r)};
  // Issue 10's flight geometry, after the flight arithmetic, when the analyses ran.
  if (r.system.ran) d.sections.insert(d.sections.begin() + 6, system_section(r));
  return d;
}

}  // namespace dpcheck::reports
