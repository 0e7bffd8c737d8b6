#include "reports/report_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "reports/number_format.hpp"
#include "reports/svg_writer.hpp"
#include "reports/system_section.hpp"

namespace dpcheck::reports {
namespace {

using doc::Cell;
using doc::Span;
using doc::Tone;
using Verdict = RequirementResult::Verdict;

Span text(std::string s) { return {Span::Kind::text, std::move(s), Tone::none}; }
Span strong(std::string s, Tone t = Tone::none) { return {Span::Kind::strong, std::move(s), t}; }
Span code(std::string s) { return {Span::Kind::code, std::move(s), Tone::none}; }
Cell cell(std::string s, Tone t = Tone::none) { return {std::move(s), t, false}; }
Cell code_cell(std::string s) { return {std::move(s), Tone::none, true}; }
Cell num_cell(double v, int sig = 6) { return cell(format_number(v, sig)); }

Cell verdict_cell(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return cell("PASS", Tone::pass);
    case Verdict::fail:
      return cell("FAIL", Tone::fail);
    case Verdict::finding:
      return cell("FINDING", Tone::finding);
    case Verdict::not_evaluated:
      return cell("NOT EVALUATED", Tone::muted);
  }
  return cell("?");
}
Cell pass_fail_cell(bool passed) {
  return passed ? cell("PASS", Tone::pass) : cell("FAIL", Tone::fail);
}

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

// Variants in order of first appearance: the order the lead's run evaluated them.
std::vector<std::string> variants_in(const RunRecord& r) {
  std::vector<std::string> out;
  for (const auto& q : r.requirements) {
    if (std::find(out.begin(), out.end(), q.variant) == out.end()) out.push_back(q.variant);
  }
  return out;
}

doc::Section summary(const RunRecord& r) {
  auto s = section("Summary");
  const auto failed =
      std::count_if(r.gates.begin(), r.gates.end(), [](const Gate& g) { return !g.passed; });
  doc::Rich verdict = {
      text("Overall verdict: "),
      strong(r.passed ? "PASS" : "FAIL", r.passed ? Tone::pass : Tone::fail),
      text(fmt::format(" ({} of {} gates passed). Candidate variant: ",
                       r.gates.size() - static_cast<std::size_t>(failed), r.gates.size())),
      code(r.candidate), text(".")};
  s.blocks.push_back(doc::Paragraph{verdict});

  doc::Table gates{{"Gate", "Verdict", "Detail"}, {}};
  for (const auto& g : r.gates)
    gates.rows.push_back({cell(g.id), pass_fail_cell(g.passed), cell(g.detail)});
  table_or(s, gates, "No gates were evaluated.");

  s.blocks.push_back(doc::Heading{"Verdict per variant"});
  doc::Table vt{{"Variant", "Role", "Pass", "Fail", "Finding", "Not evaluated", "Verdict"}, {}};
  for (const auto& v : variants_in(r)) {
    int counts[4] = {0, 0, 0, 0};
    bool gating = false;
    for (const auto& q : r.requirements) {
      if (q.variant != v) continue;
      ++counts[static_cast<int>(q.verdict)];
      gating = gating || q.gating;
    }
    const std::string role = v == r.candidate ? "candidate (gated)"
                             : gating         ? "self-check (gated)"
                                              : "evaluated, not gated";
    const bool ok = counts[static_cast<int>(Verdict::fail)] == 0;
    vt.rows.push_back({code_cell(v), cell(role), cell(std::to_string(counts[0])),
                       cell(std::to_string(counts[1])), cell(std::to_string(counts[2])),
                       cell(std::to_string(counts[3])), pass_fail_cell(ok)});
  }
  table_or(s, vt, "No requirement was evaluated.");

  s.blocks.push_back(doc::Heading{"Findings"});
  doc::List findings;
  for (const auto& f : r.findings) {
    findings.items.push_back(
        {strong(f.id + " " + f.title),
         text(f.memo_agrees ? " (agrees with the memo): " : " (contradicts the memo): "),
         text(f.text)});
  }
  if (findings.items.empty()) {
    s.blocks.push_back(doc::Paragraph{{text("No findings.")}});
  } else {
    s.blocks.push_back(std::move(findings));
  }
  for (auto& b : system_summary(r)) s.blocks.push_back(std::move(b));  // issue 10
  return s;
}

/// How the oracle's digits are established, from the Arb library the run recorded.
std::string oracle_proof(const Provenance& p) {
  const auto arb = p.libraries.find("Arb");
  return arb == p.libraries.end() ? "not recorded"
                                  : "proven by ball arithmetic (Arb " + arb->second + ")";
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
  doc::Table req{{"Requirement", "Statement", "Source", "Method"}, {}};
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
               {}};
  for (const auto& q : r.requirements) {
    const std::string expected =
        q.expected + (q.tolerance.empty() ? "" : "\ntolerance: " + q.tolerance);
    m.rows.push_back({cell(q.requirement_id), code_cell(q.variant), cell(q.check), cell(expected),
                      cell(q.measured), cell(q.margin), verdict_cell(q.verdict),
                      cell(q.gating ? "yes" : "no")});
  }
  table_or(s, m, "No requirement was evaluated.");

  std::vector<std::string> details;
  for (const auto& q : r.requirements) {
    if (q.detail.empty() || q.verdict == Verdict::pass) continue;
    details.push_back(q.requirement_id + " / " + q.variant + ": " + q.detail);
  }
  if (!details.empty()) {
    s.blocks.push_back(doc::Heading{"Details of failures and findings"});
    list_or(s, details, "");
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
    s.blocks.push_back(doc::FigureBlock{static_cast<int>(i) + 1, "figures/" + file, f.title,
                                        f.caption, to_svg(f)});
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
        {}};
    for (const auto& a : r.accuracy) {
      if (a.scalar != sc) continue;
      t.rows.push_back({code_cell(a.variant), cell(std::to_string(a.samples)),
                        num_cell(a.max_err_ulps, 4), num_cell(a.rms_err_ulps, 4),
                        num_cell(a.max_err_arcsec, 4), num_cell(a.rms_err_arcsec, 4),
                        code_cell(a.worst_input), num_cell(a.max_norm_deviation, 4),
                        num_cell(a.lambda_deg_s, 6),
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
            "memo's point (δ = 0.002 rad, STS-1), under both readings of the short add. TOL12 "
            "is stored as "),
       code(f.tol12_word),
       text(fmt::format("; one step of the short format in cos ρ near TOL12 moves the limit "
                        "angle by {:.3g}% of λ_ideal.",
                        f.cosine_step_fraction * 100))}});
  doc::Table t{{"Variant", "Scalar", "Add policy", "λ (deg/s)", "λ/λ_ideal − 1",
                "Derived window (deg/s)", "In window"},
               {}};
  for (const auto& l : f.lambdas) {
    t.rows.push_back(
        {code_cell(l.variant), cell(l.scalar), cell(l.add_policy), num_cell(l.lambda_deg_s, 7),
         cell(fmt::format("{:+.4g}%", l.excess * 100)),
         l.window_hi_deg_s > 0 ? cell(fmt::format("[{}, {}]", format_number(l.window_lo_deg_s, 6),
                                                  format_number(l.window_hi_deg_s, 6)))
                               : cell("none derived", Tone::muted),
         l.window_hi_deg_s > 0 ? pass_fail_cell(l.inside_window) : cell("—", Tone::muted)});
  }
  s.blocks.push_back(std::move(t));
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "Hexadecimal events counted over these measurements (each stores a true "
      "zero, as the machine does with the mask off): {} exponent underflows, {} significance "
      "(zero fraction from add/subtract).",
      f.underflows, f.significance))}});
  list_or(s, f.semantics, "No semantics recorded.");
  return s;
}

std::string distribution_text(const std::map<std::string, int>& d) {
  std::string out;
  for (const auto& [k, n] : d) out += (out.empty() ? "" : ", ") + k + ": " + std::to_string(n);
  return out;
}

doc::Section property_results(const RunRecord& r) {
  auto s = section("Property results");
  doc::Table t{{"Property", "Variant", "Scalar", "Expectation", "Status", "As expected", "Cases",
                "Discards", "Distribution", "Seed"},
               {}};
  for (const auto& p : r.properties) {
    t.rows.push_back(
        {cell(p.property_id), code_cell(p.variant), cell(p.scalar), cell(p.expectation),
         cell(p.status), p.as_expected ? cell("yes", Tone::pass) : cell("no", Tone::fail),
         cell(std::to_string(p.cases_run) +
              (p.outside > 0 ? " (" + std::to_string(p.outside) + " outside the domain)" : "")),
         cell(std::to_string(p.discards)), cell(distribution_text(p.distribution)),
         code_cell(std::to_string(p.seed))});
  }
  table_or(s, t, "No properties were run.");

  bool any = false;
  for (const auto& p : r.properties) {
    if (p.counterexample.empty()) continue;
    if (!any) s.blocks.push_back(doc::Heading{"Shrunk counterexamples"});
    any = true;
    s.blocks.push_back(doc::Paragraph{{strong(p.property_id), text(" · "), code(p.variant),
                                       text(" · " + p.scalar + ": " + p.message)}});
    s.blocks.push_back(doc::Code{p.counterexample});
    if (!p.replay.empty()) {
      s.blocks.push_back(doc::Paragraph{{text("Replay:")}});
      s.blocks.push_back(doc::Code{p.replay});
    }
  }
  // What failed outside the domain is information for the reviewer, never a gate.
  bool outside = false;
  for (const auto& p : r.properties) {
    if (p.outside_failed == 0) continue;
    if (!outside)
      s.blocks.push_back(doc::Heading{"Outside the operating domain (information, not gated)"});
    outside = true;
    s.blocks.push_back(
        doc::Paragraph{{strong(p.property_id), text(" · "), code(p.variant),
                        text(" · " + p.scalar + ": " + std::to_string(p.outside_failed) + " of " +
                             std::to_string(p.outside) + " cases outside " + p.domain +
                             " fail there; the first: " + p.outside_example)}});
  }
  return s;
}

doc::Section mutants(const RunRecord& r) {
  auto s = section("Mutant self-check");
  int harmful = 0, caught = 0, benign = 0, flagged = 0;
  for (const auto& m : r.mutants) {
    (m.benign ? benign : harmful) += 1;
    if (!m.caught_by.empty()) (m.benign ? flagged : caught) += 1;
  }
  auto rate = [](int k, int n) {
    return n == 0 ? std::string("n/a") : fmt::format("{:.1f}%", 100.0 * k / n);
  };
  s.blocks.push_back(doc::Paragraph{
      {text("Each mutant is a deliberately broken variant; the harness must catch every one, "
            "or its passing verdicts mean nothing. Each benign candidate is a correct "
            "re-implementation of a production variant; the harness must catch none, or it "
            "blocks correct change requests. Both are judged on the requirements' operating "
            "domains.")}});
  s.blocks.push_back(doc::Paragraph{{text(fmt::format(
      "Catch rate: {} of {} mutants caught ({}). False-positive rate: {} of "
      "{} benign candidates caught ({}).",
      caught, harmful, rate(caught, harmful), flagged, benign, rate(flagged, benign)))}});
  doc::Table t{{"Mutant", "Impersonates", "What it breaks", "Caught by", "Verdict"}, {}};
  doc::Table b{{"Benign candidate", "Re-implements", "How", "Caught by", "Verdict"}, {}};
  for (const auto& m : r.mutants) {
    std::string by;
    for (const auto& c : m.caught_by) by += (by.empty() ? "" : ", ") + c;
    if (m.benign) {
      b.rows.push_back({code_cell(m.mutant), code_cell(m.role), cell(m.summary),
                        cell(by.empty() ? "nothing" : by),
                        m.caught_by.empty() ? cell("NOT CAUGHT", Tone::pass)
                                            : cell("FALSE POSITIVE", Tone::fail)});
      continue;
    }
    t.rows.push_back(
        {code_cell(m.mutant), code_cell(m.role), cell(m.summary), cell(by.empty() ? "nothing" : by),
         m.caught_by.empty() ? cell("NOT CAUGHT", Tone::fail) : cell("CAUGHT", Tone::pass)});
  }
  table_or(s, t, "No mutants were run.");
  table_or(s, b, "No benign candidates were run.");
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
  return s;
}

}  // namespace

std::string heading_anchor(std::string_view title) {
  std::string out;
  // ASCII by hand: <cctype> follows the global locale, and the output must not.
  for (char c : title) {
    if (c >= 'A' && c <= 'Z') {
      out += static_cast<char>(c - 'A' + 'a');
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
               static_cast<unsigned char>(c) >= 0x80) {
      out += c;
    } else if (c == ' ') {
      out += '-';
    }
  }
  return out;
}

doc::Document build_document(const RunRecord& r) {
  doc::Document d;
  d.title = "dpcheck verification report" + (r.case_name.empty() ? "" : ": " + r.case_name);
  d.subtitle = {text("Change request "),
                strong(r.change_request.empty() ? "(none)" : r.change_request),
                text(" · candidate "),
                code(r.candidate),
                text(" · " + r.provenance.date_utc + " · "),
                strong(r.passed ? "PASS" : "FAIL", r.passed ? Tone::pass : Tone::fail)};
  d.sections = {summary(r),
                memo_reproduction(r),
                traceability(r),
                figures(r),
                variant_comparison(r),
                flight_arithmetic(r),
                property_results(r),
                mutants(r),
                baseline(r),
                provenance(r),
                assumptions(r)};
  // Issue 10's flight geometry, after the flight arithmetic, when the analyses ran.
  if (r.system.ran) d.sections.insert(d.sections.begin() + 6, system_section(r));
  return d;
}

}  // namespace dpcheck::reports
