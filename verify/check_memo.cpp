#include <fmt/format.h>

#include "oracle/backends.hpp"
#include "reports/metric_keys.hpp"
#include "verify/evidence.hpp"

namespace dpcheck::verify {

namespace {

using Real = oracle::MpfrRung<1>;

reports::Quantity quantity(const oracle::Certified& c, const std::string& unit,
                           const std::string& label, const std::string& memo_figure = "") {
  return reports::Quantity{c.value, c.decimal, c.certified ? c.certified_digits : 0,
                           unit,    label,     memo_figure};
}

}  // namespace

Step<MemoValues> check_memo(const std::vector<Requirement>& reqs) {
  Step<MemoValues> step;
  const TolCaseConfig sts1{"STS-1", kMemoLambdaIdeal, std::nullopt, false, "", "inner_product"};
  const oracle::MemoAnswer a = memo_at(kMemoDelta, sts1, kMemoInterval);
  auto& v = step.section;
  v[reports::metric_key::memo("tol12")] =
      quantity(a.tol12, "1", "eq. (4) TOL12 = cos(0.041 deg/s x 3.2 s), STS-1");
  v[reports::metric_key::memo("eps_direction_max_rad")] =
      quantity(a.eps_direction_max_rad, "rad", "eq. (1) direction error, V3 = 0");
  // Arcseconds are proven by the oracle as such: scaling a rounded radian decimal would not
  // prove the last digit.
  v[reports::metric_key::memo("eps_direction_max_arcsec")] =
      quantity(a.eps_direction_max_arcsec, "arcsec", "eq. (1) direction error, V3 = 0",
               "\"insignificant\" (Figure 1)");
  v[reports::metric_key::memo("eps_direction_sphere_max_rad")] =
      quantity(a.eps_direction_sphere_max_rad, "rad",
               "direction error, true maximum over all vectors (finding F-1)");
  v[reports::metric_key::memo("eps_direction_sphere_max_arcsec")] =
      quantity(a.eps_direction_sphere_max_arcsec, "arcsec",
               "direction error, true maximum over all vectors (finding F-1)");
  v[reports::metric_key::memo("eps_los_max_rad")] =
      quantity(a.eps_los_max_rad, "rad", "eq. (3) LOS rate test error, maximum");
  v[reports::metric_key::memo("eps_los_max_arcsec")] =
      quantity(a.eps_los_max_arcsec, "arcsec", "eq. (3) LOS rate test error, maximum", "Figure 2");
  v[reports::metric_key::memo("lambda_ideal_deg_s")] = quantity(
      a.lambda_ideal_deg_s, "deg/s", "eq. (4) ideal LOS rate sensitivity, STS-1", "0.041 deg/s");
  v[reports::metric_key::memo("lambda_approx_deg_s")] =
      quantity(a.lambda_approx_deg_s, "deg/s", "eq. (5) sensitivity with the small-angle DP matrix",
               "0.065 deg/s");
  v[reports::metric_key::memo("lambda_cross_deg_s")] =
      quantity(a.lambda_cross_deg_s, "deg/s",
               "cross-product test sensitivity, small-angle matrix (not in the memo)");
  v[reports::metric_key::memo("degradation")] =
      quantity(a.degradation, "1", "degradation lambda/lambda_ideal - 1", "59% greater");
  for (const auto& [k, q] : v) step.metrics[k] = q.value;

  std::vector<CheckResult> out;
  // Metric self-checks: the expected value and tolerance live in the reviewed catalogue.
  for (const auto& r : reqs) {
    if (!r.metric) continue;
    CheckResult c;
    c.check = r.checks.front();
    c.variant = "harness";
    const auto it = v.find(r.metric->name);
    c.expected = r.metric->expected + " ± " + r.metric->tolerance + " " + r.metric->unit;
    c.tolerance =
        r.metric->tolerance + " " + r.metric->unit + " (half a unit in the last quoted digit)";
    if (it == v.end()) {
      c.measured = "not computed";
      c.detail = "no oracle value named " + r.metric->name;
    } else if (it->second.decimal.empty()) {
      c.measured = "no digit proven";
      c.detail = "the oracle's ball proves no digit of " + r.metric->name;
    } else {
      const Real got(it->second.decimal), want(r.metric->expected), tol(r.metric->tolerance);
      const Real margin = tol - abs(got - want);
      c.passed = margin >= 0 && it->second.certified_digits >= 30;
      c.measured = it->second.decimal + " " + r.metric->unit + " (" +
                   std::to_string(it->second.certified_digits) + " certified digits)";
      c.margin = margin.str(3, std::ios_base::scientific) + " " + r.metric->unit;
      if (!c.passed) c.detail = "outside the tolerance, or certified to fewer than 30 digits";
    }
    out.push_back(std::move(c));
  }

  const std::vector<std::pair<std::string, const oracle::Certified*>> all{
      {"tol12", &a.tol12},
      {"eps_direction_max_rad", &a.eps_direction_max_rad},
      {"eps_direction_sphere_max_rad", &a.eps_direction_sphere_max_rad},
      {"eps_los_max_rad", &a.eps_los_max_rad},
      {"lambda_ideal_deg_s", &a.lambda_ideal_deg_s},
      {"lambda_approx_deg_s", &a.lambda_approx_deg_s},
      {"lambda_cross_deg_s", &a.lambda_cross_deg_s},
      {"degradation", &a.degradation}};
  CheckResult cert{"ORACLE-CERTIFIED",
                   "harness",
                   true,
                   "every value proven to 30+ digits; MPFR and cpp_bin_float inside every ball",
                   "",
                   "",
                   oracle::proof_statement() + "; a backend outside a proven ball fails",
                   ""};
  int min_digits = kOracleDigits;
  for (const auto& [name, c] : all) {
    min_digits = std::min(min_digits, c->certified ? c->certified_digits : 0);
    if (!c->certified || c->certified_digits < 30) {
      cert.passed = false;
      cert.detail += name + ": " + c->note + "; ";
    }
    if (!c->backends_agree) {
      cert.passed = false;
      cert.detail += name + ": internal error, " + c->backends_note + "; ";
    }
  }
  cert.measured = "fewest certified digits: " + std::to_string(min_digits);
  cert.margin = std::to_string(min_digits - 30) + " digits";
  step.metrics[reports::metric_key::oracle("min_certified_digits")] = min_digits;
  out.push_back(cert);

  CheckResult cross{"ORACLE-CROSS-CHECK",
                    "harness",
                    true,
                    "memo forms of eqs. (1), (3), (4), (5) agree with the cancellation-free forms",
                    "",
                    "",
                    "to one digit less than the weaker certification",
                    ""};
  int failed = 0;
  for (const auto& x : a.cross_checks) {
    cross.measured += (cross.measured.empty() ? "" : "; ") + x.quantity + ": " +
                      std::to_string(x.agreeing_digits) + " digits";
    if (!x.agree) {
      ++failed;
      cross.passed = false;
      cross.detail +=
          x.quantity + " memo form " + x.memo_form.decimal + " vs " + x.stable_form.decimal + "; ";
    }
  }
  step.metrics[reports::metric_key::oracle("cross_checks_failed")] = failed;
  out.push_back(cross);
  step.checks = std::move(out);
  return step;
}

}  // namespace dpcheck::verify
