#include "mutants/judge.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace dpcheck::mutants {

namespace dp = dpcheck::properties;

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string join(const std::vector<std::string>& xs, const char* sep) {
  std::string out;
  for (const auto& x : xs) out += (out.empty() ? "" : sep) + x;
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// rapidcheck prefixes the check's message with the RC_FAIL site and a blank line.
std::string check_message(const std::string& m) {
  const auto p = m.rfind("\n\n");
  return p == std::string::npos ? m : m.substr(p + 2);
}

}  // namespace

dp::RunSettings mutant_settings() {
  dp::RunSettings r = dp::settings_from_environment();
  r.cases = kMutantCases;
  if (const char* text = std::getenv("DPCHECK_MUTANT_CASES")) {
    const std::string t(text);
    const bool digits =
        !t.empty() && t.size() <= 8 && t.find_first_not_of("0123456789") == std::string::npos;
    const long n = digits ? std::stol(t) : 0;
    if (n < 1 || n > 10000000)
      throw std::invalid_argument("DPCHECK_MUTANT_CASES: '" + t +
                                  "' is not accepted; accepted: 1 to 10000000 cases");
    r.cases = static_cast<int>(n);
  }
  return r;
}

Judged judge(const dp::Outcome& o) {
  using S = dp::Outcome::Status;
  if (o.status == S::gave_up || o.status == S::error)
    return {Judgement::inconclusive, std::string(dp::name(o.status)) + ": " + o.error};
  if (o.expectation == dp::Expectation::holds && o.status == S::failed)
    return {Judgement::caught, "fails a requirement of its role"};
  if (o.expectation != dp::Expectation::holds && o.status == S::passed)
    return {Judgement::caught, "passes where its role is expected to fail (" +
                                   std::string(dp::name(o.expectation)) + " not reproduced)"};
  return {};
}

int self_check_cases(dp::Scalar s, int cases) {
  if (s == dp::Scalar::h32 || s == dp::Scalar::h64) return kFlightMutantCases;
  return std::max(cases, kMinMutantCases);
}

int most_self_check_cases(int cases) {
  int most = 0;
  for (dp::Scalar s : dp::kAllScalars) most = std::max(most, self_check_cases(s, cases));
  return most;
}

bool Row::caught() const {
  for (const Cell& c : cells)
    if (!c.caught_in.empty()) return true;
  return false;
}

bool Row::caught_in(const std::string& scalar) const {
  for (const Cell& c : cells)
    for (const auto& s : c.caught_in)
      if (s == scalar) return true;
  return false;
}

Row judge_variant(const variants::Entry& e, const dp::RunSettings& settings,
                  const DomainOf& domain_of, const std::vector<dp::Scalar>* only) {
  const JudgedIn& j = judged_in(e.name);
  const std::vector<dp::Scalar>& judged = only != nullptr ? *only : j.scalars;
  auto is_judged = [&](dp::Scalar s) {
    return std::find(judged.begin(), judged.end(), s) != judged.end();
  };
  Row row{std::string(e.name), std::string(e.role), std::string(e.summary), {}, {}, j.why_not};
  for (dp::Scalar s : dp::kAllScalars)
    if (is_judged(s)) row.judged_in.emplace_back(dp::name(s));
  for (const dp::PropertyDef& def : dp::catalogue()) {
    Cell cell;
    cell.property_id = def.id;
    cell.applies = def.applies(e);
    const dp::Domain& domain = domain_of ? domain_of(def.id) : dp::Domain::unrestricted();
    if (cell.applies) {
      for (dp::Scalar s : def.scalars) {
        const bool hfp = s == dp::Scalar::h32 || s == dp::Scalar::h64;
        if (!is_judged(s) || !(hfp || domain.gates_in(s))) continue;
        dp::RunSettings run = settings;
        run.cases = self_check_cases(s, settings.cases);
        const dp::Outcome o = dp::run_property(def, e, s, run, domain);
        const Judged j = judge(o);
        const std::string scalar(dp::name(s));
        if (j.judgement == Judgement::caught) {
          if (cell.caught_in.empty()) {
            cell.detail = j.why + " in " + scalar;
            if (o.counterexample)
              cell.detail += "; case `" + o.counterexample->corpus_line +
                             "`; check: " + check_message(o.counterexample->message);
          }
          if (o.status == dp::Outcome::Status::failed &&
              (cell.cases_to_catch == 0 || o.cases_run < cell.cases_to_catch))
            cell.cases_to_catch = o.cases_run;
          cell.caught_in.push_back(scalar);
        } else if (j.judgement == Judgement::inconclusive) {
          cell.inconclusive_in.push_back(scalar);
          if (cell.caught_in.empty() && cell.detail.empty()) cell.detail = j.why + " in " + scalar;
        }
      }
    }
    row.cells.push_back(cell);
  }
  return row;
}

std::string serialize(const Row& r) {
  std::string out = "row\t" + one_line(r.variant) + "\t" + one_line(r.role) + "\t" +
                    one_line(r.summary) + "\t" + join(r.judged_in, ",") + "\t" +
                    one_line(r.not_judged_why) + "\n";
  for (const Cell& c : r.cells)
    out += "cell\t" + one_line(c.property_id) + "\t" + (c.applies ? "1" : "0") + "\t" +
           join(c.caught_in, ",") + "\t" + join(c.inconclusive_in, ",") + "\t" +
           std::to_string(c.cases_to_catch) + "\t" + one_line(c.detail) + "\n";
  return out;
}

std::vector<Row> deserialize(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto f = split(line, '\t');
    if (f[0] == "row" && f.size() == 6) {
      rows.push_back({f[1], f[2], f[3], {}, {}, f[5]});
      if (!f[4].empty()) rows.back().judged_in = split(f[4], ',');
    } else if (f[0] == "cell" && f.size() == 7 && !rows.empty()) {
      Cell c;
      c.property_id = f[1];
      c.applies = f[2] == "1";
      if (!f[3].empty()) c.caught_in = split(f[3], ',');
      if (!f[4].empty()) c.inconclusive_in = split(f[4], ',');
      c.cases_to_catch = std::stoi(f[5]);
      c.detail = f[6];
      rows.back().cells.push_back(c);
    }
  }
  return rows;
}

std::string markdown(const std::vector<Row>& rows, const std::vector<std::string>& property_ids) {
  std::ostringstream md;
  md << "| variant | role |";
  for (const auto& id : property_ids) md << ' ' << id << " |";
  md << " caught by |\n|---|---|";
  for (std::size_t i = 0; i < property_ids.size(); ++i) md << "---|";
  md << "---|\n";
  for (const Row& r : rows) {
    md << "| " << r.variant << " | " << r.role << " |";
    int n = 0;
    for (const auto& id : property_ids) {
      const Cell* cell = nullptr;
      for (const Cell& c : r.cells)
        if (c.property_id == id) cell = &c;
      std::string text = "n/a";
      if (cell && cell->applies) {
        text = "-";
        if (!cell->caught_in.empty()) {
          text = "**caught** (" + join(cell->caught_in, ", ") + ")";
          if (cell->cases_to_catch > 0) text += " @" + std::to_string(cell->cases_to_catch);
          ++n;
        } else if (!cell->inconclusive_in.empty()) {
          text = "inconclusive (" + join(cell->inconclusive_in, ", ") + ")";
        }
      }
      md << ' ' << text << " |";
    }
    md << ' ' << n << " |\n";
  }
  md << "\nn/a: the property does not apply to the role; -: applies, outcome as expected of "
        "the role in every scalar; @N: the fewest cases any scalar needed to find its "
        "counterexample.\n";
  bool any = false;
  for (const Row& r : rows)
    for (const Cell& c : r.cells)
      if (!c.detail.empty()) any = true;
  if (any) {
    md << "\n### What caught each row\n\n";
    for (const Row& r : rows) {
      md << "- **" << r.variant << "** (" << md_escape(r.summary) << "; judged in "
         << join(r.judged_in, ", ")
         << (r.not_judged_why.empty() ? "" : ", not " + md_escape(r.not_judged_why)) << ")";
      bool first = true;
      for (const Cell& c : r.cells) {
        if (c.detail.empty()) continue;
        md << (first ? ":" : "") << "\n  - " << c.property_id << ": " << md_escape(c.detail);
        first = false;
      }
      if (first) md << ": not caught";
      md << '\n';
    }
  }
  return md.str();
}

}  // namespace dpcheck::mutants
