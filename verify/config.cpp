#include "verify/config.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "oracle/backends.hpp"
#include "oracle/exact.hpp"
#include "text/json_text.hpp"
#include "text/utf8.hpp"
#include "verify/input_limits.hpp"
#include "verify/plan.hpp"

namespace dpcheck::verify {

using text::first_invalid_utf8;
using text::JsonSyntaxError;
using text::JsonValue;
using text::parse_json_text;
using text::printable_text;

namespace {

// Range checks on exact decimals at ~80 digits: far beyond any digit a user would write
// next to a limit, and never through a double.
using Real = oracle::MpfrRung<1>;

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    // The key, the value quoted in `what` and the file name may hold any byte of the file.
    throw ConfigError(
        printable_text(file_ + ":" + std::to_string(line) + ": " + excerpt(key) + ": " + what));
  }

  /// Every string and key of the document is UTF-8 (the run record, its JSON and its
  /// reports carry them); the first that is not is reported where it is.
  void check_utf8(const JsonValue& v, const std::string& key) const {
    const auto bad = [&](const std::string& s, int line, const std::string& where) {
      const std::size_t at = first_invalid_utf8(s);
      if (at == std::string::npos) return;
      fail(line, where,
           fmt::format("invalid UTF-8 (byte 0x{:02X} at byte {} of the {}); accepted: text in "
                       "UTF-8",
                       static_cast<unsigned char>(s[at]), at + 1, where == key ? "string" : "key"));
    };
    if (v.type == JsonValue::Type::string) bad(v.text, v.line, key);
    for (std::size_t i = 0; i < v.items.size(); ++i)
      check_utf8(v.items[i], key + "[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < v.members.size(); ++i) {
      const std::string member = (key.empty() ? "" : key + ".") + v.members[i].first;
      bad(v.members[i].first, v.member_lines[i], member);
      check_utf8(v.members[i].second, member);
    }
  }

  const JsonValue& require_type(const JsonValue& v, JsonValue::Type t, const std::string& key,
                                const char* expected) const {
    if (v.type != t)
      fail(v.line, key, std::string("expected ") + expected + ", got " + v.type_name());
    return v;
  }

  std::string string(const JsonValue& v, const std::string& key, bool allow_empty = false) const {
    require_type(v, JsonValue::Type::string, key, "a string");
    if (!allow_empty && v.text.empty()) fail(v.line, key, "must not be empty");
    if (v.text.size() > 500) fail(v.line, key, "longer than 500 characters");
    return v.text;
  }

  bool boolean(const JsonValue& v, const std::string& key) const {
    require_type(v, JsonValue::Type::boolean, key, "true or false");
    return v.boolean;
  }

  /// A decimal given as a JSON number or a string holding one; returns its exact text.
  std::string decimal(const JsonValue& v, const std::string& key, const char* accepted) const {
    if (v.type != JsonValue::Type::number && v.type != JsonValue::Type::string)
      fail(v.line, key,
           std::string("expected a decimal number (") + accepted + "), got " + v.type_name());
    if (!oracle::Exact::parse_decimal(v.text))
      fail(v.line, key, "'" + excerpt(v.text) + "' is not a decimal number; accepted: " + accepted);
    return v.text;
  }

  long long integer(const JsonValue& v, const std::string& key, long long lo, long long hi) const {
    const std::string accepted =
        "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (v.type != JsonValue::Type::number)
      fail(v.line, key, "expected " + accepted + ", got " + v.type_name());
    if (v.text.find_first_of(".eE") != std::string::npos || v.text.size() > 19)
      fail(v.line, key, "'" + excerpt(v.text) + "' is not " + accepted);
    const long long x = std::stoll(v.text);
    if (x < lo || x > hi)
      fail(v.line, key, "'" + excerpt(v.text) + "' is out of range; accepted: " + accepted);
    return x;
  }

  void check_keys(const JsonValue& obj, const std::string& where,
                  std::initializer_list<const char*> known) const {
    for (std::size_t i = 0; i < obj.members.size(); ++i) {
      bool ok = false;
      for (const char* k : known) ok = ok || obj.members[i].first == k;
      if (!ok) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(obj.member_lines[i], where + excerpt(obj.members[i].first),
             "unknown key; accepted keys: " + list);
      }
    }
  }

 private:
  std::string file_;
};

Real real(const std::string& decimal) { return oracle::Exact::parse_decimal(decimal)->to<Real>(); }

void read_tol_case(const Checker& ck, const JsonValue& v, const std::string& key, TolCaseConfig& t,
                   const std::string& interval) {
  ck.require_type(v, JsonValue::Type::object, key, "an object");
  ck.check_keys(v, key + ".",
                {"name", "lambda_ideal_deg_s", "tol12", "assumption", "note", "test"});
  bool have_name = false;
  for (const auto& [k, m] : v.members) {
    const std::string mk = key + "." + k;
    if (k == "name") {
      t.name = ck.string(m, mk);
      have_name = true;
    } else if (k == "lambda_ideal_deg_s") {
      t.lambda_ideal_deg_s = ck.decimal(m, mk, "deg/s, > 0 and below 180 deg per interval");
      const Real lam = real(*t.lambda_ideal_deg_s);
      if (lam <= 0 || lam * real(interval) >= 180)
        ck.fail(m.line, mk,
                "'" + excerpt(m.text) +
                    "' is out of range; accepted: > 0 deg/s and lambda * interval_s < 180 deg");
    } else if (k == "tol12") {
      t.tol12 = ck.decimal(m, mk, "strictly between -1 and 1");
      const Real x = real(*t.tol12);
      if (x <= -1 || x >= 1)
        ck.fail(m.line, mk,
                "'" + excerpt(m.text) + "' is out of range; accepted: strictly between -1 and 1");
    } else if (k == "assumption") {
      t.assumption = ck.boolean(m, mk);
    } else if (k == "note") {
      t.note = ck.string(m, mk, true);
    } else if (k == "test") {
      t.test = ck.string(m, mk);
      if (t.test != "inner_product" && t.test != "cross_product")
        ck.fail(m.line, mk,
                "'" + t.test + "' is not accepted; accepted: inner_product, cross_product");
    }
  }
  if (!have_name) ck.fail(v.line, key + ".name", "missing; every TOL12 case needs a name");
  if (t.lambda_ideal_deg_s.has_value() == t.tol12.has_value())
    ck.fail(v.line, key, "give exactly one of lambda_ideal_deg_s and tol12");
}

void read_system(const Checker& ck, const JsonValue& v, SystemConfig& s) {
  ck.require_type(v, JsonValue::Type::object, "system", "an object");
  ck.check_keys(v, "system.",
                {"trials", "noise_arcsec", "debris_rate_min_deg_s", "debris_rate_max_deg_s",
                 "rate_bins", "inner_roll_max_deg", "outer_roll_steps"});
  for (const auto& [k, m] : v.members) {
    const std::string mk = "system." + k;
    if (k == "trials")
      s.trials = ck.integer(m, mk, 1, 100000000);
    else if (k == "noise_arcsec") {
      s.noise_arcsec = ck.decimal(m, mk, "arcsec, >= 0 and <= 3600");
      if (real(s.noise_arcsec) < 0 || real(s.noise_arcsec) > 3600)
        ck.fail(m.line, mk,
                "'" + excerpt(m.text) + "' is out of range; accepted: 0 to 3600 arcsec");
    } else if (k == "debris_rate_min_deg_s" || k == "debris_rate_max_deg_s") {
      const std::string d = ck.decimal(m, mk, "deg/s, > 0 and <= 10");
      if (real(d) <= 0 || real(d) > 10)
        ck.fail(m.line, mk,
                "'" + excerpt(m.text) + "' is out of range; accepted: > 0 and <= 10 deg/s");
      (k == "debris_rate_min_deg_s" ? s.debris_rate_min_deg_s : s.debris_rate_max_deg_s) = d;
    } else if (k == "rate_bins")
      s.rate_bins = static_cast<int>(ck.integer(m, mk, 2, 400));
    else if (k == "inner_roll_max_deg") {
      s.inner_roll_max_deg = ck.decimal(m, mk, "deg, 0 to 90");
      if (real(s.inner_roll_max_deg) < 0 || real(s.inner_roll_max_deg) > 90)
        ck.fail(m.line, mk, "'" + excerpt(m.text) + "' is out of range; accepted: 0 to 90 deg");
    } else if (k == "outer_roll_steps") {
      s.outer_roll_steps = static_cast<int>(ck.integer(m, mk, 4, 720));
      if (s.outer_roll_steps % 4 != 0)
        ck.fail(m.line, mk,
                "'" + excerpt(m.text) +
                    "' is not accepted; accepted: a multiple of 4 from 4 to 720 "
                    "(the grid must hold 0 and 90 deg)");
    }
  }
  if (real(s.debris_rate_min_deg_s) >= real(s.debris_rate_max_deg_s))
    ck.fail(v.line, "system.debris_rate_min_deg_s",
            "must be below system.debris_rate_max_deg_s (" + s.debris_rate_min_deg_s +
                " >= " + s.debris_rate_max_deg_s + ")");
}

}  // namespace

Config default_config() {
  Config c;
  c.tol_cases = {
      {"STS-1", "0.041", std::nullopt, false,
       "JSC-16238 eq. (4): STS-1 TOL12 gives lambda_ideal = 0.041 deg/s over 3.2 s",
       "inner_product"},
      {"minimum recommended TOL12 (Ref. 3)", "0.015", std::nullopt, true,
       "Figure 3 middle curve uses the minimum recommended TOL12 of the memo's Ref. 3, whose value "
       "the memo does not give; assumed lambda_ideal = 0.015 deg/s",
       "inner_product"},
      {"cross product, hardware limit", "0.005", std::nullopt, true,
       "Figure 3 bottom curve: the cross-product test at the limit set by hardware inaccuracy, "
       "not given in the memo; assumed lambda_ideal = 0.005 deg/s",
       "cross_product"},
  };
  return c;
}

Config parse_config(std::string_view text, const std::string& file) {
  const Checker ck(file);
  JsonValue root;
  try {
    // Editors on some systems start a UTF-8 file with a byte-order mark; it is no content.
    const std::string_view bom = "\xEF\xBB\xBF";
    root = parse_json_text(text.substr(0, 3) == bom ? text.substr(3) : text);
  } catch (const JsonSyntaxError& e) {
    ck.fail(e.line, "(syntax)", std::string(e.what()) + "; the file must be one JSON object");
  }
  ck.check_utf8(root, "");
  ck.require_type(root, JsonValue::Type::object, "(top level)", "an object");
  ck.check_keys(root, "",
                {"case_name", "change_request", "change_title", "change_description", "candidate",
                 "interval_s", "delta_rad", "delta_max_rad", "delta_points", "tol12_cases", "cases",
                 "seed", "simulation_pairs", "baseline_rel_tolerance", "system", "plans", "plan",
                 "lambda_tolerance_steps"});
  Config c = default_config();
  const JsonValue* tol_cases = nullptr;
  for (const auto& [k, m] : root.members) {
    if (k == "case_name")
      c.case_name = ck.string(m, k);
    else if (k == "change_request")
      c.change_request = ck.string(m, k, true);  // "": none named
    else if (k == "change_title")
      c.change_title = ck.string(m, k, true);  // "": none named
    else if (k == "change_description")
      c.change_description = ck.string(m, k, true);  // "": none named
    else if (k == "candidate") {
      c.candidate = ck.string(m, k);
      // Whether it names a variant is decided with the registry (resolve_config); here only
      // that it can be one, so that no control character reaches that message.
      if (c.candidate.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_") != std::string::npos)
        ck.fail(m.line, k,
                "'" + excerpt(c.candidate) +
                    "' is not a variant name; accepted: letters, digits and _ "
                    "(dpcheck variants lists the names)");
    } else if (k == "interval_s") {
      c.interval_s = ck.decimal(m, k, "seconds, > 0");
      if (real(c.interval_s) <= 0)
        ck.fail(m.line, k, "'" + excerpt(m.text) + "' is out of range; accepted: > 0 s");
    } else if (k == "delta_rad" || k == "delta_max_rad") {
      // The rounding windows behind the derived tolerances treat δ-weighted terms as tiny
      // (properties/lambda_window.hpp); that holds to |δ| = 0.01, five times the Shuttle
      // IMUs' |δ| < 0.002.
      const bool is_max = k == "delta_max_rad";
      const char* accepted = is_max ? "0 < delta_max_rad <= 0.01 rad" : "|delta_rad| <= 0.01 rad";
      const std::string d = ck.decimal(m, k, accepted);
      if (abs(real(d)) > Real("0.01") || (is_max && real(d) <= 0))
        ck.fail(m.line, k, "'" + excerpt(m.text) + "' is out of range; accepted: " + accepted);
      (is_max ? c.delta_max_rad : c.delta_rad) = d;
    } else if (k == "delta_points")
      c.delta_points = static_cast<int>(ck.integer(m, k, 2, 401));
    else if (k == "cases")
      c.cases = static_cast<int>(ck.integer(m, k, 1, 10000000));
    else if (k == "seed") {
      const char* accepted = "expected an unsigned 64-bit integer (0 to 18446744073709551615)";
      if (m.type != JsonValue::Type::number || m.text.find_first_of(".eE-") != std::string::npos ||
          m.text.size() > 20 || (m.text.size() == 20 && m.text > "18446744073709551615"))
        ck.fail(m.line, k, accepted);
      c.seed = std::stoull(m.text);
    } else if (k == "simulation_pairs")
      c.simulation_pairs = static_cast<int>(ck.integer(m, k, 1, 1000000));
    else if (k == "baseline_rel_tolerance") {
      c.baseline_rel_tolerance = ck.decimal(m, k, ">= 0");
      if (real(c.baseline_rel_tolerance) < 0)
        ck.fail(m.line, k, "'" + excerpt(m.text) + "' is out of range; accepted: >= 0");
    } else if (k == "tol12_cases")
      tol_cases = &m;
    else if (k == "system")
      read_system(ck, m, c.system);
    else if (k == "plan") {
      // Empty: the candidate's own default plan (what canonical_json writes for it).
      c.plan = ck.string(m, k, true);
      if (!c.plan.empty() && !find_plan(c.plan))
        ck.fail(m.line, k,
                "'" + excerpt(c.plan) + "' is not a plan; accepted: " + plan_names() +
                    ", or empty for the candidate's own");
    } else if (k == "plans") {
      ck.require_type(m, JsonValue::Type::array, k, "an array of plan names");
      if (m.items.empty() || m.items.size() > known_plans().size())
        ck.fail(m.line, k,
                "accepted: 1 to " + std::to_string(known_plans().size()) + " of " + plan_names());
      c.plans.clear();
      for (std::size_t i = 0; i < m.items.size(); ++i) {
        const std::string key = "plans[" + std::to_string(i) + "]";
        const std::string id = ck.string(m.items[i], key);
        if (!find_plan(id))
          ck.fail(m.items[i].line, key,
                  "'" + excerpt(id) + "' is not a plan; accepted: " + plan_names());
        for (const auto& other : c.plans)
          if (other == id) ck.fail(m.items[i].line, key, "duplicate plan '" + id + "'");
        c.plans.push_back(id);
      }
    } else if (k == "lambda_tolerance_steps")
      c.lambda_tolerance_steps = static_cast<int>(ck.integer(m, k, 1, 1000));
  }
  if (tol_cases) {
    ck.require_type(*tol_cases, JsonValue::Type::array, "tol12_cases", "an array of objects");
    if (tol_cases->items.empty() || tol_cases->items.size() > 8)
      ck.fail(tol_cases->line, "tol12_cases", "accepted: 1 to 8 cases, the first the reference");
    c.tol_cases.clear();
    for (std::size_t i = 0; i < tol_cases->items.size(); ++i) {
      TolCaseConfig t;
      const std::string key = "tol12_cases[" + std::to_string(i) + "]";
      read_tol_case(ck, tol_cases->items[i], key, t, c.interval_s);
      for (const auto& other : c.tol_cases)
        if (other.name == t.name)
          ck.fail(tol_cases->items[i].line, key + ".name", "duplicate name '" + t.name + "'");
      c.tol_cases.push_back(std::move(t));
    }
  }
  return c;
}

Config load_config(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_bounded_file(path, kMaxConfigBytes,
                             "a readable JSON configuration file of at most 1 MiB");
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  return parse_config(text, path.string());
}

std::string canonical_json(const Config& c) {
  nlohmann::ordered_json j;
  j["case_name"] = c.case_name;
  j["change_request"] = c.change_request;
  j["change_title"] = c.change_title;
  j["change_description"] = c.change_description;
  j["candidate"] = c.candidate;
  j["interval_s"] = c.interval_s;
  j["delta_rad"] = c.delta_rad;
  j["delta_max_rad"] = c.delta_max_rad;
  j["delta_points"] = c.delta_points;
  j["tol12_cases"] = nlohmann::ordered_json::array();
  for (const auto& t : c.tol_cases) {
    nlohmann::ordered_json o;
    o["name"] = t.name;
    if (t.lambda_ideal_deg_s) o["lambda_ideal_deg_s"] = *t.lambda_ideal_deg_s;
    if (t.tol12) o["tol12"] = *t.tol12;
    o["assumption"] = t.assumption;
    o["note"] = t.note;
    o["test"] = t.test;
    j["tol12_cases"].push_back(o);
  }
  j["cases"] = c.cases;
  j["seed"] = c.seed;
  j["simulation_pairs"] = c.simulation_pairs;
  j["baseline_rel_tolerance"] = c.baseline_rel_tolerance;
  nlohmann::ordered_json sys;
  sys["trials"] = c.system.trials;
  sys["noise_arcsec"] = c.system.noise_arcsec;
  sys["debris_rate_min_deg_s"] = c.system.debris_rate_min_deg_s;
  sys["debris_rate_max_deg_s"] = c.system.debris_rate_max_deg_s;
  sys["rate_bins"] = c.system.rate_bins;
  sys["inner_roll_max_deg"] = c.system.inner_roll_max_deg;
  sys["outer_roll_steps"] = c.system.outer_roll_steps;
  j["system"] = sys;
  j["plans"] = c.plans;
  j["plan"] = c.plan;
  j["lambda_tolerance_steps"] = c.lambda_tolerance_steps;
  return j.dump();
}

}  // namespace dpcheck::verify
