#include "reports/json_writer.hpp"

#include <cmath>
#include <concepts>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "reports/counts_fields.hpp"

namespace dpcheck::reports {
namespace {

using Json = nlohmann::ordered_json;

// Each struct's fields are listed once, in fields(); the writer and the reader both walk
// that list, so the two directions cannot drift apart.
template <class P, class T>
concept is = std::same_as<std::remove_const_t<P>, T>;

void fields(is<Provenance> auto& p, auto&& f) {
  f("tool_version", p.tool_version);
  f("git_commit", p.git_commit);
  f("git_dirty", p.git_dirty);
  f("compiler", p.compiler);
  f("compiler_flags", p.compiler_flags);
  f("build_type", p.build_type);
  f("libraries", p.libraries);
  f("seed", p.seed);
  f("cases", p.cases);
  f("config_source", p.config_source);
  f("config_canonical", p.config_canonical);
  f("config_sha256", p.config_sha256);
  f("date_utc", p.date_utc);
  f("command_line", p.command_line);
}
void fields(is<Quantity> auto& q, auto&& f) {
  f("value", q.value);
  f("decimal", q.decimal);
  f("certified_digits", q.certified_digits);
  f("unit", q.unit);
  f("label", q.label);
  f("memo_figure", q.memo_figure);
}
void fields(is<TolCase> auto& c, auto&& f) {
  f("name", c.name);
  f("tol12_decimal", c.tol12_decimal);
  f("lambda_ideal_deg_s", c.lambda_ideal_deg_s);
  f("assumption", c.assumption);
  f("note", c.note);
}
void fields(is<RequirementResult> auto& r, auto&& f) {
  f("requirement_id", r.requirement_id);
  f("statement", r.statement);
  f("source", r.source);
  f("method", r.method);
  f("variant", r.variant);
  f("check", r.check);
  f("expected", r.expected);
  f("measured", r.measured);
  f("margin", r.margin);
  f("tolerance", r.tolerance);
  f("verdict", r.verdict);
  f("detail", r.detail);
  f("gating", r.gating);
}
void fields(is<Gate> auto& g, auto&& f) {
  f("id", g.id);
  f("passed", g.passed);
  f("detail", g.detail);
}
void fields(is<AccuracyStats> auto& a, auto&& f) {
  f("variant", a.variant);
  f("scalar", a.scalar);
  f("samples", a.samples);
  f("max_err_ulps", a.max_err_ulps);
  f("rms_err_ulps", a.rms_err_ulps);
  f("max_err_arcsec", a.max_err_arcsec);
  f("rms_err_arcsec", a.rms_err_arcsec);
  f("worst_input", a.worst_input);
  f("max_norm_deviation", a.max_norm_deviation);
  f("lambda_deg_s", a.lambda_deg_s);
  f("cosines_above_one", a.cosines_above_one);
  f("interrupted", a.interrupted);
}
void fields(is<PropertyRun> auto& p, auto&& f) {
  f("property_id", p.property_id);
  f("title", p.title);
  f("variant", p.variant);
  f("scalar", p.scalar);
  f("expectation", p.expectation);
  f("status", p.status);
  f("as_expected", p.as_expected);
  f("seed", p.seed);
  f("cases_run", p.cases_run);
  f("discards", p.discards);
  f("distribution", p.distribution);
  f("counterexample", p.counterexample);
  f("message", p.message);
  f("replay", p.replay);
  f("domain", p.domain);
  f("gating", p.gating);
  f("outside", p.outside);
  f("outside_failed", p.outside_failed);
  f("outside_example", p.outside_example);
  f("unresolved", p.unresolved);
}
void fields(is<MutantRun> auto& m, auto&& f) {
  f("mutant", m.mutant);
  f("role", m.role);
  f("summary", m.summary);
  f("caught_by", m.caught_by);
  f("benign", m.benign);
  f("judged_in", m.judged_in);
  f("not_judged_why", m.not_judged_why);
  f("caught_in", m.caught_in);
}
void fields(is<MutantRate> auto& m, auto&& f) {
  f("arithmetic", m.arithmetic);
  f("mutants", m.mutants);
  f("mutants_caught", m.mutants_caught);
  f("benign", m.benign);
  f("benign_caught", m.benign_caught);
  f("catch_rate", m.catch_rate);
  f("false_positive_rate", m.false_positive_rate);
}
void fields(is<Series> auto& s, auto&& f) {
  f("label", s.label);
  f("dash", s.dash);
  f("hue", s.hue);
  f("marker", s.marker);
  f("points", s.points);
}
void fields(is<XMarker> auto& m, auto&& f) {
  f("x", m.x);
  f("label", m.label);
}
void fields(is<Figure> auto& g, auto&& f) {
  f("id", g.id);
  f("title", g.title);
  f("x_label", g.x_label);
  f("y_label", g.y_label);
  f("log_x", g.log_x);
  f("log_y", g.log_y);
  f("series", g.series);
  f("caption", g.caption);
  f("x_range", g.x_range);
  f("y_range", g.y_range);
  f("x_step", g.x_step);
  f("x_markers", g.x_markers);
}
void fields(is<Finding> auto& x, auto&& f) {
  f("id", x.id);
  f("title", x.title);
  f("text", x.text);
  f("memo_agrees", x.memo_agrees);
  f("rests_on", x.rests_on);
}
void fields(is<Assumption> auto& a, auto&& f) {
  f("id", a.id);
  f("what", a.what);
  f("source", a.source);
  f("alternatives", a.alternatives);
}
void fields(is<BaselineComparison> auto& b, auto&& f) {
  f("metric", b.metric);
  f("baseline", b.baseline);
  f("current", b.current);
  f("tolerance", b.tolerance);
  f("regressed", b.regressed);
}
void fields(is<FlightLambda> auto& l, auto&& f) {
  f("variant", l.variant);
  f("scalar", l.scalar);
  f("add_policy", l.add_policy);
  f("lambda_deg_s", l.lambda_deg_s);
  f("excess", l.excess);
  f("window_lo_deg_s", l.window_lo_deg_s);
  f("window_hi_deg_s", l.window_hi_deg_s);
  f("inside_window", l.inside_window);
  f("monotone", l.monotone);
  f("note", l.note);
  f("rests_on", l.rests_on);
  f("idealized_lambda_deg_s", l.idealized_lambda_deg_s);
}
void fields(is<FlightArithmetic> auto& a, auto&& f) {
  f("semantics", a.semantics);
  f("lambdas", a.lambdas);
  f("tol12_word", a.tol12_word);
  f("cosine_step_fraction", a.cosine_step_fraction);
  f("underflows", a.underflows);
  f("significance", a.significance);
}
void fields(is<SystemLambda> auto& l, auto&& f) {
  f("variant", l.variant);
  f("tracker", l.tracker);
  f("at0_deg_s", l.at0_deg_s);
  f("at90_deg_s", l.at90_deg_s);
  f("worst_deg_s", l.worst_deg_s);
  f("worst_outer_roll_deg", l.worst_outer_roll_deg);
  f("mean_deg_s", l.mean_deg_s);
  f("derived_worst_deg_s", l.derived_worst_deg_s);
  f("derived_mean_deg_s", l.derived_mean_deg_s);
  f("max_rel_dev", l.max_rel_dev);
  f("checked", l.checked);
  f("within_window", l.within_window);
}
void fields(is<SystemAcceptance> auto& a, auto&& f) {
  f("variant", a.variant);
  f("arithmetic", a.arithmetic);
  f("rate_deg_s", a.rate_deg_s);
  f("p", a.p);
  f("lo", a.lo);
  f("hi", a.hi);
  f("rate50_deg_s", a.rate50_deg_s);
  f("rate50_se_deg_s", a.rate50_se_deg_s);
  f("ratio_to_ideal", a.ratio_to_ideal);
  f("ratio_se", a.ratio_se);
  f("debris_fraction", a.debris_fraction);
  f("debris_lo", a.debris_lo);
  f("debris_hi", a.debris_hi);
  f("debris_stratified", a.debris_stratified);
  f("excess_fraction", a.excess_fraction);
  f("excess_lo", a.excess_lo);
  f("excess_hi", a.excess_hi);
  f("excess_stratified", a.excess_stratified);
  f("excess_trials", a.excess_trials);
  f("missed_fraction", a.missed_fraction);
  f("missed_lo", a.missed_lo);
  f("missed_hi", a.missed_hi);
  f("missed_stratified", a.missed_stratified);
  f("missed_trials", a.missed_trials);
  f("rests_on", a.rests_on);
  f("far_excess_fraction", a.far_excess_fraction);
  f("far_excess_hi", a.far_excess_hi);
  f("far_excess_trials", a.far_excess_trials);
  f("far_missed_fraction", a.far_missed_fraction);
  f("far_missed_hi", a.far_missed_hi);
  f("far_missed_trials", a.far_missed_trials);
  f("interrupted_trials", a.interrupted_trials);
}
void fields(is<PlanVerdict> auto& v, auto&& f) {
  f("variant", v.variant);
  f("plan", v.plan);
  f("production", v.production);
  f("gating", v.gating);
  f("reported", v.reported);
  f("passed", v.passed);
  f("failing", v.failing);
  f("why", v.why);
  f("lambda_measured", v.lambda_measured);
  f("lambda_deg_s", v.lambda_deg_s);
  f("lambda_excess", v.lambda_excess);
  f("chain_measured", v.chain_measured);
  f("ratio", v.ratio);
  f("ratio_se", v.ratio_se);
  f("far_excess", v.far_excess);
  f("far_excess_hi", v.far_excess_hi);
  f("far_excess_trials", v.far_excess_trials);
  f("far_missed", v.far_missed);
  f("far_missed_hi", v.far_missed_hi);
  f("far_missed_trials", v.far_missed_trials);
  f("interrupted_trials", v.interrupted_trials);
  f("margin", v.margin);
  f("tol12_found", v.tol12_found);
  f("tol12_word", v.tol12_word);
  f("tol12_decimal", v.tol12_decimal);
  f("tol12_note", v.tol12_note);
  f("tol12_lambda_deg_s", v.tol12_lambda_deg_s);
  f("tol12_excess", v.tol12_excess);
  f("tol12_steps", v.tol12_steps);
}
void fields(is<PlanSection> auto& s, auto&& f) {
  f("plans", s.plans);
  f("candidate_plan", s.candidate_plan);
  f("tolerance_steps", s.tolerance_steps);
  f("step", s.step);
  f("tolerance", s.tolerance);
  f("derivation", s.derivation);
  f("verdicts", s.verdicts);
}
void fields(is<SystemCounts> auto& c, auto&& f) { counts_fields(c, f); }
void fields(is<SystemAnalysis> auto& a, auto&& f) {
  f("ran", a.ran);
  f("assumptions", a.assumptions);
  f("lambdas", a.lambdas);
  f("trials", a.trials);
  f("near_limit", a.near_limit);
  f("seed", a.seed);
  f("sigma_arcsec", a.sigma_arcsec);
  f("rate_min_deg_s", a.rate_min_deg_s);
  f("rate_max_deg_s", a.rate_max_deg_s);
  f("rate_bins", a.rate_bins);
  f("acceptance", a.acceptance);
  f("counts", a.counts);
}
void fields(is<SensitivityAlternative> auto& a, auto&& f) {
  f("assumption", a.assumption);
  f("label", a.label);
  f("baseline", a.baseline);
}
void fields(is<SensitivityCell> auto& c, auto&& f) {
  f("applicable", c.applicable);
  f("measured", c.measured);
  f("value", c.value);
  f("se", c.se);
  f("far_accepted", c.far_accepted);
  f("far_rejected", c.far_rejected);
  f("holds", c.holds);
  f("changes", c.changes);
  f("note", c.note);
}
void fields(is<SensitivityRow> auto& r, auto&& f) {
  f("quantity", r.quantity);
  f("variant", r.variant);
  f("arithmetic", r.arithmetic);
  f("rests_on", r.rests_on);
  f("baseline", r.baseline);
  f("alternatives", r.alternatives);
}
void fields(is<SensitivitySection> auto& s, auto&& f) {
  f("ran", s.ran);
  f("baseline", s.baseline);
  f("tolerance_steps", s.tolerance_steps);
  f("tolerance", s.tolerance);
  f("ratio_sigmas", s.ratio_sigmas);
  f("trials", s.trials);
  f("alternatives", s.alternatives);
  f("rows", s.rows);
}
void fields(is<RecordPart> auto& p, auto&& f) {
  f("figures", p.figures);
  f("accuracy", p.accuracy);
  f("metrics", p.metrics);
}
void fields(is<RunRecord> auto& r, auto&& f) {
  f("schema", r.schema);
  f("case_name", r.case_name);
  f("change_request", r.change_request);
  f("change_title", r.change_title);
  f("change_description", r.change_description);
  f("candidate", r.candidate);
  f("provenance", r.provenance);
  f("tol_cases", r.tol_cases);
  f("memo_values", r.memo_values);
  f("gates", r.gates);
  f("passed", r.passed);
  f("requirements", r.requirements);
  f("requirements_without_check", r.requirements_without_check);
  f("checks_without_requirement", r.checks_without_requirement);
  f("accuracy", r.accuracy);
  f("flight_arithmetic", r.flight);
  f("system", r.system);
  f("plans", r.plans);
  f("sensitivity", r.sensitivity);
  f("properties", r.properties);
  f("mutants", r.mutants);
  f("mutant_rates", r.mutant_rates);
  f("figures", r.figures);
  f("findings", r.findings);
  f("assumption_register", r.assumption_register);
  f("baseline", r.baseline);
  f("metrics", r.metrics);
}

template <class T>
concept record_struct = requires(T& t) {
  fields(t, [](const char*, auto&) {});
};

using Verdict = RequirementResult::Verdict;
constexpr std::pair<Verdict, const char*> kVerdicts[] = {{Verdict::pass, "pass"},
                                                         {Verdict::fail, "fail"},
                                                         {Verdict::finding, "finding"},
                                                         {Verdict::not_evaluated, "not-evaluated"}};

// ---- writing ----

Json to_json(const std::string& s) { return s; }
Json to_json(bool b) { return b; }
Json to_json(int i) { return i; }
Json to_json(std::uint64_t u) { return u; }
Json to_json(double d) {
  if (std::isnan(d)) return "NaN";
  if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
  return d;
}
Json to_json(Verdict v) {
  for (const auto& [e, name] : kVerdicts) {
    if (e == v) return name;
  }
  throw std::logic_error("results.json: unnamed verdict");
}
template <record_struct T>
Json to_json(const T& s);  // declared ahead: containers of records recurse into it
template <class A, class B>
Json to_json(const std::pair<A, B>& p) {
  return Json::array({to_json(p.first), to_json(p.second)});
}
template <class T>
Json to_json(const std::vector<T>& v) {
  Json a = Json::array();
  for (const auto& x : v) a.push_back(to_json(x));
  return a;
}
template <class T>
Json to_json(const std::map<std::string, T>& m) {
  Json o = Json::object();
  for (const auto& [k, x] : m) o[k] = to_json(x);
  return o;
}
template <record_struct T>
Json to_json(const T& s) {
  Json o = Json::object();
  fields(s, [&](const char* key, const auto& member) { o[key] = to_json(member); });
  return o;
}

// ---- reading ----

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("results.json: " + path + ": " + what);
}

const char* kind(const Json& j) { return j.type_name(); }

/// j as an error message quotes it: a scalar as JSON text of at most 80 bytes, an array or an
/// object by its kind only. Dumping a container would echo any size and recurse through any
/// depth (a value nested 100k deep overflowed the stack here).
std::string shown(const Json& j) {
  constexpr std::size_t kMax = 80;
  if (j.is_structured()) return std::string("an ") + kind(j);
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s.size() > kMax)
      return Json(s.substr(0, kMax)).dump(-1, ' ', false, Json::error_handler_t::replace) + "...";
  }
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// An object key inside a path of a message, cut to 80 bytes.
std::string key_shown(const std::string& k) { return k.size() > 80 ? k.substr(0, 80) + "..." : k; }

void from_json(const Json& j, const std::string& path, std::string& out) {
  if (!j.is_string()) fail(path, std::string("expected a string, found ") + kind(j));
  out = j.get<std::string>();
}
void from_json(const Json& j, const std::string& path, bool& out) {
  if (!j.is_boolean()) fail(path, std::string("expected true or false, found ") + kind(j));
  out = j.get<bool>();
}
void from_json(const Json& j, const std::string& path, int& out) {
  const bool fits = j.is_number_integer() &&
                    j.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                    j.get<std::int64_t>() <= std::numeric_limits<int>::max();
  if (!fits) fail(path, std::string("expected an integer in int range, found ") + kind(j));
  out = j.get<int>();
}
void from_json(const Json& j, const std::string& path, std::uint64_t& out) {
  if (!j.is_number_unsigned()) {
    fail(path, std::string("expected an unsigned integer, found ") + kind(j));
  }
  out = j.get<std::uint64_t>();
}
void from_json(const Json& j, const std::string& path, double& out) {
  if (j.is_number()) {
    out = j.get<double>();
    return;
  }
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "NaN") return void(out = std::numeric_limits<double>::quiet_NaN());
    if (s == "Infinity") return void(out = std::numeric_limits<double>::infinity());
    if (s == "-Infinity") return void(out = -std::numeric_limits<double>::infinity());
  }
  fail(path, "expected a number (or \"NaN\", \"Infinity\", \"-Infinity\"), found " + shown(j));
}
void from_json(const Json& j, const std::string& path, Verdict& out) {
  if (j.is_string()) {
    for (const auto& [e, name] : kVerdicts) {
      if (j.get_ref<const std::string&>() == name) return void(out = e);
    }
  }
  fail(path,
       "expected one of \"pass\", \"fail\", \"finding\", \"not-evaluated\", found " + shown(j));
}
template <record_struct T>
void from_json(const Json& j, const std::string& path, T& out);
template <class A, class B>
void from_json(const Json& j, const std::string& path, std::pair<A, B>& out) {
  if (!j.is_array() || j.size() != 2) fail(path, "expected a two-element array");
  from_json(j[0], path + "[0]", out.first);
  from_json(j[1], path + "[1]", out.second);
}
template <class T>
void from_json(const Json& j, const std::string& path, std::vector<T>& out) {
  if (!j.is_array()) fail(path, std::string("expected an array, found ") + kind(j));
  out.assign(j.size(), T{});
  for (std::size_t i = 0; i < j.size(); ++i) {
    from_json(j[i], path + "[" + std::to_string(i) + "]", out[i]);
  }
}
template <class T>
void from_json(const Json& j, const std::string& path, std::map<std::string, T>& out) {
  if (!j.is_object()) fail(path, std::string("expected an object, found ") + kind(j));
  out.clear();
  for (const auto& [k, v] : j.items()) from_json(v, path + "." + key_shown(k), out[k]);
}
template <record_struct T>
void from_json(const Json& j, const std::string& path, T& out) {
  if (!j.is_object()) fail(path, std::string("expected an object, found ") + kind(j));
  fields(out, [&](const char* key, auto& member) {
    const auto it = j.find(key);
    // Keys added after dpcheck-run/1 was first written (the operating domain, benign
    // candidates) may be absent from an older baseline: they keep their defaults.
    static const std::set<std::string> added{
        "domain", "gating", "outside", "outside_failed", "outside_example", "benign", "system",
        // issue 19: the debris table's uncertainties and missed decisions, the register
        "rate50_se_deg_s", "ratio_se", "debris_stratified", "excess_stratified", "excess_trials",
        "missed_fraction", "missed_lo", "missed_hi", "missed_stratified", "missed_trials", "missed",
        "idealized_lambda_deg_s", "assumption_register", "rests_on",
        // issue 20: a property run that could not resolve what it tests
        "unresolved",
        // issue 22: the change request's title and proposed change; figure styles, fitted
        // axes and markers
        "change_title", "change_description", "dash", "hue", "marker", "x_range", "y_range",
        "x_step", "x_markers",
        // issue 18: the variant comparison's pairs and the Monte Carlo's trials that took a
        // program interrupt
        "interrupted", "interrupted_trials",
        // issue 19, item 4: the sensitivity table
        "sensitivity"};
    if (it == j.end() && added.count(key)) return;
    if (it == j.end()) fail(path, std::string("missing key \"") + key + "\"");
    from_json(*it, path + "." + key, member);
  });
}

}  // namespace

std::string to_part_json(const RecordPart& p) {
  return to_json(p).dump(-1, ' ', false, Json::error_handler_t::replace);
}

RecordPart from_part_json(std::string_view text) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(std::string("record part: not valid JSON: ") + e.what());
  }
  RecordPart p;
  from_json(j, "$", p);
  return p;
}

std::string to_results_json(const RunRecord& r) {
  // Invalid UTF-8 in a config string is replaced, not fatal: the report must still be written.
  return to_json(r).dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

RunRecord from_results_json(std::string_view text) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::runtime_error(std::string("results.json: not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail("$", std::string("expected an object, found ") + kind(j));
  const RunRecord defaults;
  if (!j.contains("schema") || j["schema"] != defaults.schema) {
    fail("$.schema", "expected \"" + defaults.schema + "\", found " +
                         (j.contains("schema") ? shown(j["schema"]) : std::string("nothing")));
  }
  RunRecord r;
  from_json(j, "$", r);
  return r;
}

}  // namespace dpcheck::reports
