// dpcheck oracle: the memo's equations (1)-(5) at one delta and tolerance, certified.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "cli/command.hpp"
#include "cli/json_certified.hpp"
#include "cli/shared_flags.hpp"
#include "cli/text_table.hpp"
#include "oracle/oracle.hpp"

namespace dpcheck::cli {
namespace {

struct OracleFlags {
  std::string delta;
  CLI::Option* delta_opt = nullptr;
  ToleranceFlags tolerance;
  bool json = false;
};

std::string digits_cell(const oracle::Certified& c) {
  std::string s = std::to_string(c.certified_digits) + "/" + std::to_string(c.requested_digits);
  if (!c.certified) s += " NOT CERTIFIED: " + c.note;
  return s;
}

bool all_certified(const oracle::MemoAnswer& a) {
  for (const oracle::Certified* c :
       {&a.tol12, &a.eps_direction_max_rad, &a.eps_direction_sphere_max_rad, &a.eps_los_max_rad,
        &a.lambda_ideal_deg_s, &a.lambda_approx_deg_s, &a.degradation})
    if (!c->certified) return false;
  return true;
}

/// MPFR and cpp_bin_float fell inside every proven ball (oracle::Certified::backends_agree).
bool backends_agree(const oracle::MemoAnswer& a, std::string* why = nullptr) {
  bool ok = true;
  auto one = [&](const oracle::Certified& c) {
    if (c.backends_agree) return;
    ok = false;
    if (why) *why += c.decimal + ": " + c.backends_note + "\n";
  };
  for (const oracle::Certified* c :
       {&a.tol12, &a.eps_direction_max_rad, &a.eps_direction_sphere_max_rad, &a.eps_los_max_rad,
        &a.lambda_ideal_deg_s, &a.lambda_approx_deg_s, &a.degradation})
    one(*c);
  for (const oracle::CrossCheck& x : a.cross_checks) one(x.memo_form);
  return ok;
}

Json to_json(const oracle::MemoAnswer& a, const Number& delta, const Number& interval, int digits) {
  Json j;
  j["delta_rad"] = input_json(delta, digits);
  j["tol12"] = certified_json(a.tol12);
  j["interval_s"] = input_json(interval, digits);
  j["eps_direction_max_rad"] = certified_json(a.eps_direction_max_rad);
  j["eps_los_max_rad"] = certified_json(a.eps_los_max_rad);
  j["eps_direction_sphere_max_rad"] = certified_json(a.eps_direction_sphere_max_rad);
  j["lambda_ideal_deg_s"] = certified_json(a.lambda_ideal_deg_s);
  j["lambda_approx_deg_s"] = certified_json(a.lambda_approx_deg_s);
  j["degradation"] = certified_json(a.degradation);
  j["digits_requested"] = digits;
  j["certified"] = all_certified(a);
  j["proof"] = oracle::proof_statement();
  j["backends_agree"] = backends_agree(a);
  Json checks = Json::array();
  for (const oracle::CrossCheck& c : a.cross_checks)
    checks.push_back(Json{{"quantity", c.quantity},
                          {"memo_form", certified_json(c.memo_form)},
                          {"stable_form", certified_json(c.stable_form)},
                          {"agreeing_digits", c.agreeing_digits},
                          {"agree", c.agree}});
  j["cross_checks"] = std::move(checks);
  return j;
}

std::string to_text(const oracle::MemoAnswer& a, const Number& delta, const Number& interval,
                    int digits) {
  std::string out = "JSC-16238 equations at delta = " + delta.text +
                    " rad, interval = " + interval.text + " s, " + std::to_string(digits) +
                    " digits requested\n\n";
  const std::vector<std::pair<std::string, const oracle::Certified*>> lines{
      {"TOL12, LOS rate test tolerance", &a.tol12},
      {"eq. (1) eps_max, direction error (V3 = 0) [rad]", &a.eps_direction_max_rad},
      {"direction error, max over all directions (not the memo's) [rad]",
       &a.eps_direction_sphere_max_rad},
      {"eq. (3) eps_max, LOS rate test error [rad]", &a.eps_los_max_rad},
      {"eq. (4) lambda_ideal, ideal LOS rate sensitivity [deg/s]", &a.lambda_ideal_deg_s},
      {"eq. (5) lambda, sensitivity with approximate DP [deg/s]", &a.lambda_approx_deg_s},
      {"degradation lambda / lambda_ideal - 1", &a.degradation},
  };
  std::vector<std::vector<std::string>> rows{{"quantity", "value", "certified digits"}};
  for (const auto& [label, c] : lines) rows.push_back({label, c->decimal, digits_cell(*c)});
  out += format_table(rows);
  out +=
      "(eq. (2), cos rho = (1 + delta^2) cos rho_bar, is the relation behind (3) and (5).)\n\n"
      "Cross-checks, memo form against cancellation-free form:\n";
  std::vector<std::vector<std::string>> checks{
      {"quantity", "memo form", "stable form", "agreeing digits", "agree"}};
  for (const oracle::CrossCheck& c : a.cross_checks)
    checks.push_back({c.quantity, c.memo_form.decimal, c.stable_form.decimal,
                      std::to_string(c.agreeing_digits), c.agree ? "yes" : "NO"});
  out += format_table(checks);
  out += "\nDigits " + oracle::proof_statement() +
         "; MPFR and cpp_bin_float cross-check every proven value.\n";
  if (!all_certified(a)) out += "\nWARNING: some results are NOT CERTIFIED; do not use them.\n";
  std::string why;
  if (!backends_agree(a, &why))
    out += "\nINTERNAL ERROR: a backend disagrees with a proven ball:\n" + why;
  return out;
}

}  // namespace

Command make_oracle_command() {
  return Command{
      "oracle",
      "Certified values of the memo's equations (1)-(5) at one delta and tolerance. Exit 0: "
      "every value proven; 1: a value could not be proven or a cross-check backend disagrees; "
      "2: bad usage",
      [](CLI::App& sub) -> Action {
        auto f = std::make_shared<OracleFlags>();
        f->delta_opt = non_empty(
            sub.add_option("--delta", f->delta, "DP nonorthogonality angle in rad, |delta| < 0.5")
                ->type_name("RAD"),
            std::string(kDeltaAccepted));
        f->tolerance.add_to(sub);
        sub.add_flag("--json", f->json,
                     "one JSON object; each number as {value, decimal, certified_digits}");
        sub.footer(
            "Numbers are plain decimals ([+-]digits[.digits][e[+-]digits]); any nonzero input must "
            "lie within 1e-300..1e300 in magnitude. Ranges are checked exactly on the digits.\n");
        return [f](Io& io) {
          const Number delta =
              parse_delta("--delta", required_flag(f->delta_opt, f->delta, kDeltaAccepted));
          const ToleranceFlags::Parsed p = f->tolerance.parse();
          const oracle::MemoAnswer a = oracle::memo(
              oracle::MemoQuery{delta.exact, p.tolerance.to_oracle(), p.interval.exact, p.digits});
          if (f->json)
            io.out << to_json(a, delta, p.interval, p.digits).dump() << '\n';
          else
            io.out << to_text(a, delta, p.interval, p.digits);
          return all_certified(a) && backends_agree(a) ? 0 : 1;
        };
      }};
}

}  // namespace dpcheck::cli
