#include "reports/summary_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "reports/board_screen.hpp"
#include "reports/case_text.hpp"
#include "reports/doc_helpers.hpp"
#include "reports/metric_keys.hpp"
#include "reports/section_titles.hpp"
#include "reports/sensitivity_text.hpp"
#include "reports/system_section.hpp"

namespace dpcheck::reports {
namespace {

using namespace doc;
using Verdict = RequirementResult::Verdict;

// Caps at scale 1. With the default catalogue (4 variants, 22 requirements, 9 findings) none
// of them bites; they bound the summary for any record (tests/reports/test_summary.cpp).
struct Caps {
  std::size_t rows, gate_detail, id_list, finding, field;
  explicit Caps(double scale)
      : rows(std::max<std::size_t>(2, static_cast<std::size_t>(24 * scale))),
        gate_detail(static_cast<std::size_t>(600 * scale)),
        id_list(static_cast<std::size_t>(300 * scale)),
        finding(static_cast<std::size_t>(1500 * scale)),
        field(std::max<std::size_t>(16, static_cast<std::size_t>(200 * scale))) {}
};

const char* kCut = " …";

std::string more_rows(std::size_t shown, std::size_t total, const std::string& what) {
  return fmt::format("{} of {} {} shown here; the rest are in the full report.", shown, total,
                     what);
}

void gates(Section& s, const RunRecord& r, const Caps& c) {
  const auto failed =
      std::count_if(r.gates.begin(), r.gates.end(), [](const Gate& g) { return !g.passed; });
  s.blocks.push_back(Paragraph{
      {text("Overall verdict: "),
       strong(r.passed ? "PASS" : "FAIL", r.passed ? Tone::pass : Tone::fail),
       text(fmt::format(" ({} of {} gates passed). Candidate variant: ",
                        r.gates.size() - static_cast<std::size_t>(failed), r.gates.size())),
       code(clip(r.candidate, c.field, kCut)), text(".")}});
  Table t{{"Gate", "Verdict", "Detail"}, {}, {30, 10, 60}};
  for (std::size_t i = 0; i < r.gates.size() && i < c.rows; ++i) {
    const Gate& g = r.gates[i];
    t.rows.push_back({cell(clip(g.id, c.field, kCut)), pass_fail_cell(g.passed),
                      cell(clip(g.detail, c.gate_detail, kCut))});
  }
  if (t.rows.empty()) return s.blocks.push_back(Paragraph{{text("No gates were evaluated.")}});
  s.blocks.push_back(std::move(t));
  if (r.gates.size() > c.rows)
    s.blocks.push_back(Paragraph{{text(more_rows(c.rows, r.gates.size(), "gates"))}});
}

// The first table a board reads (issue 20, item 4): which fix works in which arithmetic,
// one row per variant and plan, with the TOL12 that would bring lambda to lambda_ideal there.
void plan_verdicts(Section& s, const RunRecord& r, const Caps& c) {
  const PlanSection& p = r.plans;
  if (p.verdicts.empty()) return;
  // The verdict cell holds one word (a toned cell does not wrap); the ids stand beside it.
  Table t{{"Variant", "Plan", "Verdict", "Fails", "λ vs ideal", "50 % rate (TNB_CL)",
           "Far decisions", "TOL12 for λ_ideal"},
          {},
          {15, 9, 7, 14, 9, 12, 13, 21}};
  for (const auto& v : p.verdicts) {
    if (t.rows.size() >= c.rows) break;
    const auto far = v.far_excess_trials + v.far_missed_trials;
    t.rows.push_back({code_cell(clip(v.variant, c.field, kCut)),
                      cell(v.plan + (v.gating ? " (gated)" : "")), pass_fail_cell(v.passed),
                      cell(v.failing.empty() ? "none" : join_ids(v.failing),
                           v.failing.empty() ? Tone::muted : Tone::none),
                      cell(v.lambda_measured ? fmt::format("{:+.3g} %", v.lambda_excess * 100)
                                             : "not measurable"),
                      cell(v.chain_measured ? fmt::format("{:.3f} ± {:.3f}", v.ratio, v.ratio_se)
                                            : "not measured"),
                      cell(fmt::format("{} ({} above, {} below)", far, v.far_excess_trials,
                                       v.far_missed_trials)),
                      v.tol12_found
                          ? cell(fmt::format("{} ({:+.0f} steps, λ {:+.2g} %)", v.tol12_word,
                                             v.tol12_steps, v.tol12_excess * 100))
                          : cell("none below 1", Tone::muted)});
  }
  s.blocks.push_back(Heading{"Which fix works in which arithmetic"});
  std::string plans;
  for (const auto& line : p.plans) plans += (plans.empty() ? "" : " ") + line + ".";
  s.blocks.push_back(Paragraph{{text(fmt::format(
      "Each variant judged in each arithmetic plan. {} Verdict: lambda at the memo's point in "
      "the plan's LOS arithmetic (R-LOS-SENS) and the debris Monte Carlo through TNB_CL in the "
      "plan (R-LOS-CHAIN: the 50 % rate's ratio to the ideal test's, and decisions that differ "
      "from the ideal test's more than the tolerance from the limit, \"far\"), each within "
      "+-{} steps of the short format's cosine at TOL12 = {:.3g} % of lambda_ideal. The "
      "candidate is gated in its plan, {}. The last column is design information: the TOL12 "
      "word that brings lambda to lambda_ideal at the memo's worst case (U3 = V3 = 0), for a "
      "change request such as \"exact matrix, SCALAR, TOL12 = X'...'\", which is then judged "
      "like any other candidate.",
      plans, p.tolerance_steps, p.tolerance * 100, p.candidate_plan))}});
  s.blocks.push_back(std::move(t));
}

void variant_verdicts(Section& s, const RunRecord& r, const Caps& c, const std::string& report) {
  s.blocks.push_back(Heading{"Verdict per variant"});
  Table t{{"Variant", "Role", "Pass", "Fail", "Finding", "Not evaluated", "Verdict",
           "Failed requirements"},
          {},
          {15, 15, 7, 7, 8, 9, 9, 30}};
  const auto variants = variants_in(r);
  for (std::size_t i = 0; i < variants.size() && i < c.rows; ++i) {
    const std::string& v = variants[i];
    int counts[4] = {0, 0, 0, 0};
    bool gating = false;
    std::string failed;
    for (const auto& q : r.requirements) {
      if (q.variant != v) continue;
      ++counts[static_cast<int>(q.verdict)];
      gating = gating || q.gating;
      // A gating row not shown (its only evidence not resolvable) fails its gate too.
      if (q.verdict == Verdict::fail || (q.gating && q.verdict == Verdict::not_evaluated))
        failed += (failed.empty() ? "" : ", ") + q.requirement_id;
    }
    const std::string role = v == r.candidate ? "candidate (gated)"
                             : gating         ? "self-check (gated)"
                                              : "evaluated, not gated";
    t.rows.push_back({code_cell(clip(v, c.field, kCut)), cell(role),
                      cell(std::to_string(counts[0])), cell(std::to_string(counts[1])),
                      cell(std::to_string(counts[2])), cell(std::to_string(counts[3])),
                      pass_fail_cell(failed.empty()),
                      cell(failed.empty() ? "none" : clip(failed, c.id_list, kCut),
                           failed.empty() ? Tone::muted : Tone::none)});
  }
  if (t.rows.empty()) return s.blocks.push_back(Paragraph{{text("No requirement was evaluated.")}});
  s.blocks.push_back(std::move(t));
  Rich after;
  if (variants.size() > c.rows)
    after.push_back(text(more_rows(c.rows, variants.size(), "variants") + " "));
  after.push_back(text("Every row with its measured value, margin and tolerance: "));
  after.push_back(link("Traceability matrix", report + "#traceability-matrix"));
  after.push_back(text("."));
  s.blocks.push_back(Paragraph{std::move(after)});
}

void findings(Section& s, const RunRecord& r, const Caps& c) {
  s.blocks.push_back(Heading{"Findings"});
  if (const std::string changes = sensitivity_changes(r.sensitivity); !changes.empty())
    s.blocks.push_back(Paragraph{{text(changes)}});
  if (r.findings.empty()) return s.blocks.push_back(Paragraph{{text("No findings.")}});
  for (std::size_t i = 0; i < r.findings.size() && i < c.rows; ++i) {
    const Finding& f = r.findings[i];
    Rich p{strong(clip(f.id + " " + f.title, c.field, kCut)),
           text(f.memo_agrees ? " (agrees with the memo): " : " (contradicts the memo): ")};
    for (auto& span : with_case_decimals(clip(f.text, c.finding, kCut)))
      p.push_back(std::move(span));
    if (!f.rests_on.empty())
      p.push_back(
          text(" Rests on assumptions " + join_ids(f.rests_on) + " (register under Assumptions)."));
    s.blocks.push_back(Paragraph{std::move(p)});
  }
  if (r.findings.size() > c.rows)
    s.blocks.push_back(Paragraph{{text(more_rows(c.rows, r.findings.size(), "findings"))}});
}

void memo_figures(Section& s, const RunRecord& r, const Caps& c, const std::string& report) {
  s.blocks.push_back(Heading{"The memo's figures, reproduced"});
  Table t{{"Quantity", "Memo", "dpcheck (12 digits)", "Unit", "Certified digits"},
          {},
          {44, 16, 20, 8, 12}};
  std::size_t n = 0;
  for (const auto& [key, q] : r.memo_values) {
    if (q.memo_figure.empty()) continue;  // the summary shows what the memo printed
    if (++n > c.rows) break;
    t.rows.push_back({cell(clip(q.label.empty() ? key : q.label, c.field, kCut)),
                      cell(clip(q.memo_figure, c.field, kCut)),
                      code_cell(format_number(q.value, 12)), cell(clip(q.unit, c.field, kCut)),
                      q.certified_digits > 0 ? cell(std::to_string(q.certified_digits))
                                             : cell("measured", Tone::muted)});
  }
  if (t.rows.empty()) return s.blocks.push_back(Paragraph{{text("No memo values in this run.")}});
  s.blocks.push_back(std::move(t));
  s.blocks.push_back(
      Paragraph{{text("Every value to its certified digits, and those the memo "
                      "does not print: "),
                 link("Memo reproduction", report + "#memo-reproduction"), text(".")}});
}

// λ at the memo's point from each variant's own decisions, per scalar, beside λ_ideal.
void headline_lambda(Section& s, const RunRecord& r, const Caps& c) {
  std::vector<std::string> scalars, variants;
  for (const auto& a : r.accuracy) {
    if (std::find(scalars.begin(), scalars.end(), a.scalar) == scalars.end())
      scalars.push_back(a.scalar);
    if (std::find(variants.begin(), variants.end(), a.variant) == variants.end())
      variants.push_back(a.variant);
  }
  if (scalars.empty()) return;
  const bool wide = std::any_of(r.flight.lambdas.begin(), r.flight.lambdas.end(),
                                [](const FlightLambda& l) { return l.add_policy == "wide"; });
  const auto ideal = r.memo_values.find(metric_key::memo("lambda_ideal_deg_s"));
  const double lambda_ideal = ideal == r.memo_values.end() ? 0 : ideal->second.value;
  auto value = [&](double lambda) {
    if (lambda_ideal <= 0) return format_number(lambda, 6);
    const double excess = lambda / lambda_ideal - 1;
    // Within 1e-6 of λ_ideal the difference is rounding of the measurement, not a result.
    return std::abs(excess) < 1e-6
               ? format_number(lambda, 6)
               : fmt::format("{} ({:+.3g} %)", format_number(lambda, 6), excess * 100);
  };
  Table t{{"Variant"}, {}};
  for (const auto& sc : scalars) t.header.push_back(sc);
  if (wide) t.header.push_back("hfp32, wide add");
  for (std::size_t i = 0; i < variants.size() && i < c.rows; ++i) {
    std::vector<Cell> row{code_cell(clip(variants[i], c.field, kCut))};
    for (const auto& sc : scalars) {
      const auto a = std::find_if(
          r.accuracy.begin(), r.accuracy.end(),
          [&](const AccuracyStats& x) { return x.variant == variants[i] && x.scalar == sc; });
      row.push_back(a == r.accuracy.end() ? cell("—", Tone::muted) : cell(value(a->lambda_deg_s)));
    }
    if (wide) {
      const auto l = std::find_if(
          r.flight.lambdas.begin(), r.flight.lambdas.end(), [&](const FlightLambda& x) {
            return x.variant == variants[i] && x.scalar == "hfp32" && x.add_policy == "wide";
          });
      row.push_back(l == r.flight.lambdas.end() ? cell("—", Tone::muted)
                                                : cell(value(l->lambda_deg_s)));
    }
    t.rows.push_back(std::move(row));
  }
  s.blocks.push_back(Paragraph{{text(
      lambda_ideal > 0
          ? fmt::format("λ (deg/s) measured from each variant's own accept decisions at the "
                        "memo's point (reference TOL12 case, λ_ideal = {} deg/s), and its excess "
                        "over λ_ideal:",
                        format_number(lambda_ideal, 6))
          : std::string("λ (deg/s) measured from each variant's own accept decisions at the "
                        "memo's point (reference TOL12 case):"))}});
  s.blocks.push_back(std::move(t));
}

void headline(Section& s, const RunRecord& r, const Caps& c, const std::string& report) {
  s.blocks.push_back(Heading{"Headline numbers"});
  headline_lambda(s, r, c);
  int passed = 0, expected = 0, found = 0, unexpected = 0, unresolved = 0;
  for (const auto& p : r.properties) {
    if (!p.as_expected)
      ++unexpected;
    else if (p.status == "passed")
      ++passed;
    else if (p.status == "not-resolvable")
      ++unresolved;
    else if (p.expectation == "finding")
      ++found;
    else
      ++expected;
  }
  int harmful = 0, caught = 0, benign = 0, flagged = 0;
  for (const auto& m : r.mutants) {
    (m.benign ? benign : harmful) += 1;
    if (!m.caught_by.empty()) (m.benign ? flagged : caught) += 1;
  }
  List l;
  l.items.push_back(
      {text(fmt::format("Property runs: {} ({} cases each): {} passed, {} found the expected "
                        "counterexample, {} findings, {} not resolvable in their scalar, {} not "
                        "as expected. ",
                        r.properties.size(), r.provenance.cases, passed, expected, found,
                        unresolved, unexpected)),
       link("Property results", report + "#property-results")});
  l.items.push_back({text(fmt::format("Mutant self-check: {} of {} mutants caught; {} of {} benign "
                                      "candidates caught (false positives). ",
                                      caught, harmful, flagged, benign)),
                     link("Mutant self-check", report + "#mutant-self-check")});
  Rich figs{text("Figures: ")};
  for (std::size_t i = 0; i < r.figures.size() && i < c.rows; ++i) {
    if (i) figs.push_back(text(" · "));
    figs.push_back(link(clip(r.figures[i].title, c.field, kCut), report + "#figures"));
  }
  if (r.figures.empty()) figs.push_back(text("none in this run."));
  l.items.push_back(std::move(figs));
  s.blocks.push_back(std::move(l));
}

void provenance(Section& s, const RunRecord& r, const Caps& c, const std::string& report) {
  const Provenance& p = r.provenance;
  s.blocks.push_back(Heading{"Provenance of this run"});
  s.blocks.push_back(Paragraph{
      {text(clip("dpcheck " + p.tool_version + " · commit ", c.field, kCut)),
       code(clip(p.git_commit, c.field, kCut) + (p.git_dirty ? " (dirty)" : " (clean)")),
       text(clip(" · " + p.compiler + " " + p.build_type, c.field, kCut) + " · seed "),
       code(std::to_string(p.seed)),
       text(fmt::format(" · {} cases · configuration {} (SHA-256 ", p.cases,
                        clip(p.config_source, c.field, kCut))),
       code(clip(p.config_sha256, 64, kCut)), text(") · " + clip(p.date_utc, c.field, kCut) + ". "),
       link("Provenance", report + "#provenance")}});
}

void where_to_look(Section& s, const std::string& report) {
  s.blocks.push_back(Heading{"Where to look"});
  Rich links{text("The full report: ")};
  bool first = true;
  for (const auto& sec : report_section_titles()) {
    if (sec == "Summary") continue;
    if (!first) links.push_back(text(" · "));
    first = false;
    links.push_back(link(sec, report + "#" + heading_anchor(sec)));
  }
  s.blocks.push_back(Paragraph{std::move(links)});
}

}  // namespace

doc::Section build_summary_section(const RunRecord& r, const std::string& report, double scale) {
  const Caps c(scale);
  Section s;
  s.title = "Summary";
  s.anchor = heading_anchor(s.title);
  plan_verdicts(s, r, c);
  gates(s, r, c);
  variant_verdicts(s, r, c, report);
  findings(s, r, c);
  memo_figures(s, r, c, report);
  headline(s, r, c, report);
  for (auto& b : system_summary(r)) s.blocks.push_back(std::move(b));  // the flight geometry
  provenance(s, r, c, report);
  where_to_look(s, report);
  return s;
}

doc::Document build_summary_document(const RunRecord& r, double scale) {
  const Caps c(scale);
  Document d;
  d.title =
      clip("dpcheck summary" + (r.case_name.empty() ? "" : ": " + r.case_name), c.field, kCut);
  d.subtitle = {
      text("Change request "),
      strong(r.change_request.empty() ? "none named" : clip(r.change_request, c.field, kCut)),
      text(" · candidate "),
      code(clip(r.candidate, c.field, kCut)),
      text(" · " + clip(r.provenance.date_utc, c.field, kCut) + " · "),
      strong(r.passed ? "PASS" : "FAIL", r.passed ? Tone::pass : Tone::fail)};
  d.contents = false;
  d.lead = board_screen(r, "report.md");
  d.sections.push_back(build_summary_section(r, "report.md", scale));
  if (scale < 1)
    d.sections.back().blocks.push_back(Paragraph{{text(
        "This summary was shortened to fit 60,000 characters; report.md holds everything.")}});
  return d;
}

}  // namespace dpcheck::reports
