#include "reports/junit_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "reports/text_escape.hpp"

namespace dpcheck::reports {
namespace {

using Verdict = RequirementResult::Verdict;

struct Case {
  std::string name, classname;
  enum class Kind { pass, failure, skipped } kind = Kind::pass;
  std::string message, body;
  std::string type = "requirement-failed";
};

struct Suite {
  std::string name;
  std::vector<Case> cases;
  std::vector<std::string> out_lines;
};

// xs:token attributes: one line, single spaces, never empty (the schema's minLength 1).
std::string token(std::string_view s, std::string_view fallback) {
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      space = !out.empty();
    } else {
      if (space) out += ' ';
      out += c, space = false;
    }
  }
  return out.empty() ? std::string(fallback) : out;
}

std::string timestamp(const std::string& date) {
  static constexpr std::string_view kShape = "dddd-dd-ddTdd:dd:dd";
  bool ok = date.size() >= kShape.size();
  for (std::size_t i = 0; ok && i < kShape.size(); ++i) {
    ok = kShape[i] == 'd' ? (date[i] >= '0' && date[i] <= '9') : date[i] == kShape[i];
  }
  if (!ok) {
    throw std::invalid_argument("junit: provenance.date_utc '" + date +
                                "' does not start with YYYY-MM-DDTHH:MM:SS");
  }
  return date.substr(0, kShape.size());
}

std::string criterion(const RequirementResult& q) {
  return "expected: " + q.expected + "; measured: " + q.measured + "; margin: " + q.margin +
         "; tolerance: " + q.tolerance;
}

Case requirement_case(const RequirementResult& q, std::vector<std::string>& out_lines) {
  Case c{token(q.requirement_id, "(no id)") + (q.check.empty() ? "" : " " + q.check),
         token(q.variant, "(no variant)"), Case::Kind::pass, "", ""};
  const std::string body = q.statement + "\nsource: " + q.source + "\nmethod: " + q.method +
                           (q.detail.empty() ? "" : "\n" + q.detail);
  switch (q.verdict) {
    case Verdict::pass:
      break;
    case Verdict::fail:
      c.kind = q.gating ? Case::Kind::failure : Case::Kind::skipped;
      c.message = (q.gating ? "" : "evaluated, not gated: fails: ") + criterion(q);
      c.body = body;
      break;
    case Verdict::finding:
      out_lines.push_back("FINDING " + q.requirement_id + " [" + q.variant + "]: " + criterion(q) +
                          (q.detail.empty() ? "" : " — " + q.detail));
      break;
    case Verdict::not_evaluated:
      c.kind = Case::Kind::skipped;
      // "not shown in hfp32: ..." (the row's evidence there was not resolvable) says itself.
      c.message = q.detail.rfind("not shown", 0) == 0
                      ? q.detail
                      : "not evaluated" + (q.detail.empty() ? "" : ": " + q.detail);
      break;
  }
  return c;
}

std::string render_case(const Case& c) {
  std::string out = fmt::format(R"(    <testcase name="{}" classname="{}" time="0")",
                                xml_attr(c.name), xml_attr(c.classname));
  switch (c.kind) {
    case Case::Kind::pass:
      return out + "/>\n";
    case Case::Kind::skipped:
      return out + fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n",
                               xml_attr(c.message));
    case Case::Kind::failure:
      return out + fmt::format(
                       ">\n      <failure message=\"{}\" type=\"{}\">{}</failure>\n"
                       "    </testcase>\n",
                       xml_attr(c.message), c.type, xml_escape(c.body));
  }
  return out;
}

std::string render_suite(const Suite& s, int id, const std::string& properties,
                         const std::string& ts) {
  int failures = 0, skipped = 0;
  std::string cases;
  for (const auto& c : s.cases) {
    failures += c.kind == Case::Kind::failure;
    skipped += c.kind == Case::Kind::skipped;
    cases += render_case(c);
  }
  std::string out_text;
  for (const auto& l : s.out_lines) out_text += l + "\n";
  return fmt::format(
      "  <testsuite name=\"{}\" package=\"dpcheck\" id=\"{}\" timestamp=\"{}\" "
      "hostname=\"dpcheck\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\" "
      "time=\"0\">\n{}{}    <system-out>{}</system-out>\n    <system-err></system-err>\n"
      "  </testsuite>\n",
      s.name, id, ts, s.cases.size(), failures, skipped, properties, cases, xml_escape(out_text));
}

std::string properties_xml(const RunRecord& r) {
  const auto& p = r.provenance;
  const std::pair<const char*, std::string> props[] = {
      {"seed", std::to_string(p.seed)},
      {"commit", p.git_commit},
      {"dirty", p.git_dirty ? "true" : "false"},
      {"candidate", r.candidate},
      {"case_name", r.case_name},
      {"change_request", r.change_request},
      {"cases", std::to_string(p.cases)},
      {"config_source", p.config_source},
      {"config_sha256", p.config_sha256},
      {"date_utc", p.date_utc},
      {"tool_version", p.tool_version},
      {"verdict", r.passed ? "pass" : "fail"},
  };
  std::string out = "    <properties>\n";
  for (const auto& [name, value] : props) {
    out += fmt::format("      <property name=\"{}\" value=\"{}\"/>\n", name, xml_attr(value));
  }
  return out + "    </properties>\n";
}

}  // namespace

std::string to_junit_xml(const RunRecord& r) {
  const std::string ts = timestamp(r.provenance.date_utc);
  Suite gates{"dpcheck.gates", {}, {}}, gated{"dpcheck.gated", {}, {}},
      evaluated{"dpcheck.evaluated", {}, {}};
  for (const auto& g : r.gates) {
    Case c{token(g.id, "(no id)"), "gate", Case::Kind::pass, "", ""};
    if (!g.passed) {
      c.kind = Case::Kind::failure, c.type = "gate-failed";
      c.message = "gate failed: " + g.detail, c.body = g.detail;
    }
    gates.cases.push_back(std::move(c));
  }
  for (const auto& f : r.findings) {
    gates.out_lines.push_back(
        "FINDING " + f.id + " " + f.title +
        (f.memo_agrees ? " (agrees with the memo): " : " (contradicts the memo): ") + f.text);
  }
  // Each requirement row names the plan it was judged in (issue 20): the IEEE types and the
  // variant's reported plan; the other plans follow as information cases of their own.
  auto plan_of = [&](const std::string& variant) {
    for (const auto& v : r.plans.verdicts)
      if (v.variant == variant && v.reported) return v.plan;
    return std::string();
  };
  for (const auto& q : r.requirements) {
    auto& suite = q.gating ? gated : evaluated;
    Case c = requirement_case(q, suite.out_lines);
    if (const std::string p = plan_of(q.variant); !p.empty()) c.name += " [plan " + p + "]";
    suite.cases.push_back(std::move(c));
  }
  for (const auto& v : r.plans.verdicts) {
    if (v.reported) continue;
    Case c{"plan " + token(v.plan, "(no plan)") + ": R-LOS-SENS, R-LOS-CHAIN",
           token(v.variant, "(no variant)"), Case::Kind::pass, "", ""};
    if (!v.passed) {
      c.kind = Case::Kind::skipped;
      c.message = "evaluated in plan " + v.plan + ", not gated: fails " + [&] {
        std::string s;
        for (const auto& id : v.failing) s += (s.empty() ? "" : ", ") + id;
        return s;
      }() + ": " + v.why;
    }
    evaluated.cases.push_back(std::move(c));
  }
  // A property run that could not resolve what it tests is no pass inside a passing row: it
  // is skipped with its reason (in a gated scalar its row is "not shown" as well).
  for (const auto& p : r.properties)
    if (p.status == "not-resolvable")
      evaluated.cases.push_back(Case{token(p.property_id + " " + p.scalar, "(no id)"),
                                     token(p.variant, "(no variant)"), Case::Kind::skipped,
                                     p.unresolved, ""});
  const std::string props = properties_xml(r);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n" +
         render_suite(gates, 0, props, ts) + render_suite(gated, 1, props, ts) +
         render_suite(evaluated, 2, props, ts) + "</testsuites>\n";
}

}  // namespace dpcheck::reports
