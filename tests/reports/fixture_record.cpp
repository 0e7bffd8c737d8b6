#include "fixture_record.hpp"

#include <cmath>
#include <string>

namespace dpcheck::reports::testing {
namespace {

// Curves are built from +, −, ×, ÷ and sqrt only (correctly rounded in IEEE 754), so the
// golden SVGs do not depend on a libm's transcendental functions. They only need the memo's
// shape; the real figures come from the variants and the oracle.
constexpr double kArcsecPerRad = 206264.80624709636;
constexpr double kDegPerRad = 57.295779513082323;
constexpr double kInterval = 3.2;

double delta_at(int i) { return 1e-4 + i * (2e-3 - 1e-4) / 20; }

// acos(c) ≈ sqrt(2 (1 − c)) for c near 1; λ = acos(TOL12 / (1 + δ²)) / 3.2 s, eq. (5).
double lambda_deg_s(double tol12, double delta, bool approx) {
  const double c = approx ? tol12 / (1 + delta * delta) : tol12;
  return std::sqrt(2 * (1 - c)) / kInterval * kDegPerRad;
}

Series series(std::string label, bool dashed, double (*y)(double)) {
  Series s{std::move(label), dashed, {}};
  for (int i = 0; i <= 20; ++i) s.points.emplace_back(delta_at(i), y(delta_at(i)));
  return s;
}

std::vector<Figure> figures() {
  Figure f1{
      "figure-1",
      "Star measurement vector directional error, eq. (1)",
      "δ, roll-to-pitch nonorthogonality (rad)",
      "ε max (arcsec)",
      true,
      true,
      {series("eq. (1), oracle", false, [](double d) { return d * d * d / 3 * kArcsecPerRad; }),
       series("approx_dp, measured (V3 = 0)", true,
              [](double d) { return d * d * d / 3 * kArcsecPerRad * 1.0000001; })},
      "Eq. (1) evaluated by the oracle (50 certified digits) and the direction error "
      "measured from approx_dp in double."};
  Figure f2{
      "figure-2",
      "Star LOS rate test error, eq. (3)",
      "δ (rad)",
      "ε (arcsec)",
      false,
      false,
      {series("ε max, eq. (3)", false, [](double d) { return std::sqrt(2.0) * d * kArcsecPerRad; }),
       series("ε mean, simulated", true,
              [](double d) { return 0.63 * std::sqrt(2.0) * d * kArcsecPerRad; })},
      std::string("Simulation: 4096 star pairs per δ, directions uniform on the sphere "
                  "within the tracker's 10° field, separation uniform in [0, 0.131°]; "
                  "error = |ρ − ρ̄| with ρ from approx_dp and ρ̄ from the oracle; a "
                  "computed cosine above 1 counts as ρ = 0. Note: ") +
          kHostile};
  Figure f3{
      "figure-3",
      "LOS rate test sensitivity, eq. (5)",
      "δ (rad)",
      "λ (deg/s)",
      false,
      false,
      {series("STS-1, approx_dp", false,
              [](double d) { return lambda_deg_s(0.999997378244306, d, true); }),
       series("STS-1, exact_dp / unitized_endpoints", true,
              [](double d) { return lambda_deg_s(0.999997378244306, d, false); }),
       series("minimum recommended TOL12 (assumption), approx_dp", false,
              [](double d) { return lambda_deg_s(0.99999934, d, true); }),
       series("minimum recommended TOL12 (assumption), exact_dp", true,
              [](double d) { return lambda_deg_s(0.99999934, d, false); }),
       series("cross product, hardware limit (assumption)", false, [](double) { return 0.005; })},
      "Solid: approx_dp; dashed: exact_dp and unitized_endpoints; λ measured by "
      "bisection on each variant's accept decision."};
  return {f1, f2, f3};
}

constexpr const char* kGeoUnresolved =
    "not resolvable in hfp32: allowance at least the effect sought (chain_vector 1.37e-04 in "
    "hfp32 is at least the stretch 2.00e-06)";

RequirementResult req(std::string id, std::string variant, RequirementResult::Verdict v,
                      bool gating) {
  RequirementResult r;
  r.requirement_id = std::move(id);
  r.variant = std::move(variant);
  r.verdict = v;
  r.gating = gating;
  return r;
}

std::vector<RequirementResult> requirements() {
  using V = RequirementResult::Verdict;
  std::vector<RequirementResult> out;
  auto memo = [&](std::string id, std::string statement, std::string source, std::string check,
                  std::string expected, std::string measured, std::string margin, V v) {
    auto r = req(std::move(id), "oracle", v, true);
    r.statement = std::move(statement), r.source = std::move(source), r.method = "oracle";
    r.check = std::move(check), r.expected = std::move(expected);
    r.measured = std::move(measured), r.margin = std::move(margin);
    r.tolerance = "half a unit in the memo's last printed digit";
    out.push_back(r);
  };
  memo("R-MEMO-3", "Eq. (3) ε max at δ = 0.002 rad", "§2.2, eq. (3), Figure 2", "memo.eq3",
       "583 arcsec (read from Figure 2) ± 0.5 arcsec", "583.404 arcsec", "+0.096 arcsec", V::pass);
  memo("R-MEMO-5", "Eq. (5) λ at δ = 0.002 rad for STS-1 is 0.065 deg/s", "§2.2, eq. (5)",
       "memo.eq5", "0.065 deg/s ± 0.0005 deg/s", "0.0651589 deg/s", "+0.0003411 deg/s", V::pass);
  memo("R-MEMO-1", "Eq. (1) gives the maximum direction error (at V3 = 0)", "§2.1, eq. (1)",
       "prop.direction_error_max", "ε(V) ≤ eq. (1) for all unit V",
       "ε = 2.6667e-9 rad at V3 = 0.31", "−1.2e-15 rad", V::finding);
  out.back().detail = "F-1: the maximum is not at V3 = 0; see Findings.";

  auto sens = [&](std::string variant, V v, bool gating, std::string measured, std::string margin) {
    auto r = req("R-LOS-SENS-1", std::move(variant), v, gating);
    r.statement = "LOS rate sensitivity λ at |δ| = 0.002 rad stays within 1% of λ ideal";
    r.source = "§2.2, eq. (4), (5), Figure 3";
    r.method = "property test";
    r.check = "prop.los_sensitivity";
    r.expected = "λ ≤ 1.01 × 0.041 deg/s = 0.04141 deg/s";
    r.measured = std::move(measured), r.margin = std::move(margin);
    r.tolerance = "1% of λ ideal (memo's resolution of Figure 3)";
    out.push_back(r);
  };
  sens("exact_dp", V::pass, true, "0.0410000 deg/s", "+0.00041 deg/s");
  sens("approx_dp", V::fail, false, "0.0651589 deg/s", "−0.0237489 deg/s");
  out.back().detail =
      "shrunk counterexample: delta=0x1.0624dd2f1a9fcp-9; replay: see Property results";
  sens("unitized_endpoints", V::pass, false, "0.0410000 deg/s", "+0.00041 deg/s");

  auto cos = req("R-COS-1", "exact_dp", V::pass, true);
  cos.statement = "The computed LOS rate cosine never exceeds 1 for unit inputs";
  cos.source = "§1.0 (the anomaly: \"LOS rate cosine was greater than one\")";
  cos.method = "property test";
  cos.check = "prop.cosine_le_one";
  cos.expected = "U·V ≤ 1 | for all unit U, V (|U| = |V| = 1)";
  cos.measured = "max U·V = 1 − 2^-53";
  cos.margin = "+1.1e-16";
  cos.tolerance = "0 ulps: a cosine above 1 is the memo's anomaly";
  out.push_back(cos);
  cos.variant = "approx_dp", cos.gating = false, cos.verdict = V::fail;
  cos.measured = "max U·V = 1.000004", cos.margin = "−4.0e-6";
  out.push_back(cos);

  auto reg = req("R-REGRESS-1", "exact_dp", V::fail, true);
  reg.statement = "No metric regresses against the baseline run";
  reg.source = "issue: baseline regression";
  reg.method = "analysis";
  reg.check = "baseline.compare";
  reg.expected = "|current − baseline| ≤ per-metric tolerance";
  reg.measured = "accuracy.exact_dp.f32.max_err_ulps: 0.5 → 0.75";
  reg.margin = "−0.15 ulps";
  reg.tolerance = "0.1 ulps (half the rounding of one operation)";
  reg.detail = "1 of 2 metrics regressed: accuracy.exact_dp.f32.max_err_ulps";
  out.push_back(reg);

  auto norm = req("R-NORM-1", "unitized_endpoints", V::not_evaluated, false);
  norm.statement = "End-point vectors are unit length after unitizing";
  norm.source = "§3.0";
  norm.method = "property test";
  norm.check = "prop.unit_norm";
  norm.expected = "||U| − 1| ≤ 2 ulps";
  norm.detail = "scalar mp skipped: --cases 0 for the 50-digit type";
  out.push_back(norm);

  // Issue 20: the candidate's only evidence in a gated scalar showed nothing.
  auto geo = req("R-GEO-1", "exact_dp", V::not_evaluated, true);
  geo.statement = "Through the gimbal chain the end points stretch as memo eq. (2) says";
  geo.source = "§2.2";
  geo.method = "property test";
  geo.check = "prop.geo_stretch";
  geo.expected = "holds on every generated case inside the domain";
  geo.measured = "double: passed (200 cases); hfp32: not-resolvable (200 cases)";
  geo.detail = std::string("not shown in hfp32: prop.geo_stretch ") + kGeoUnresolved;
  out.push_back(geo);

  auto cfg = req(std::string("R-CFG-1 ") + kHostile, "exact_dp", V::pass, true);
  cfg.statement = std::string("Config-sourced text: ") + kHostile;
  cfg.source = kHostile, cfg.method = "analysis", cfg.check = kHostile;
  cfg.expected = kHostile, cfg.measured = kHostile, cfg.margin = "|", cfg.tolerance = "&";
  out.push_back(cfg);
  return out;
}

std::vector<AccuracyStats> accuracy() {
  std::vector<AccuracyStats> out;
  const char* variants[] = {"exact_dp", "approx_dp", "unitized_endpoints", "cross_product"};
  const double max_ulps[] = {0.5, 3.2e5, 1.5, 0.75};
  int i = 0;
  for (const char* scalar : {"float", "double"}) {
    const double ulp_arcsec = scalar[0] == 'f' ? 1.19e-7 * kArcsecPerRad : 2.2e-16 * kArcsecPerRad;
    for (int v = 0; v < 4; ++v, ++i) {
      AccuracyStats a;
      a.variant = variants[v];
      a.scalar = scalar;
      a.samples = 4096;
      a.max_err_ulps = max_ulps[v];
      a.rms_err_ulps = max_ulps[v] / 3;
      a.max_err_arcsec = max_ulps[v] * ulp_arcsec;
      a.rms_err_arcsec = a.max_err_arcsec / 3;
      a.worst_input =
          "delta=0x1.0624dd2f1a9fcp-9 u=(0x1.6a09e6p-1,0x1.6a09e6p-1,0x0p+0) "
          "v=(0x1p+0,0x0p+0,0x0p+0)";
      a.max_norm_deviation = v == 1 ? 2.0e-6 : 1.2e-7 / (i + 1);
      a.lambda_deg_s = v == 1 ? 0.0651589 : 0.041;
      a.cosines_above_one = v == 1 ? 37 : 0;
      out.push_back(a);
    }
  }
  return out;
}

std::vector<PropertyRun> properties() {
  PropertyRun ok{"prop.los_sensitivity",
                 "λ within 1% of λ ideal",
                 "exact_dp",
                 "float",
                 "holds",
                 "passed",
                 true,
                 1234567890123ULL,
                 200,
                 3,
                 {{"edge", 40}, {"near-zero-angle", 60}, {"uniform", 100}},
                 "",
                 "",
                 ""};
  PropertyRun bad = ok;
  bad.variant = "approx_dp", bad.expectation = "anomaly-expected", bad.status = "failed";
  bad.seed = 987654321ULL, bad.cases_run = 17, bad.discards = 0;
  bad.distribution = {{"edge", 5}, {"uniform", 12}};
  bad.counterexample =
      "delta=0x1.0624dd2f1a9fcp-9 u=(0x1p+0,0x0p+0,0x0p+0) v=(0x1.ffffffp-1,0x1.6a09e6p-12,0x0p+0)";
  bad.message = "λ = 0.0651589 deg/s > 0.04141 deg/s (expected, measured, tolerance 1%)";
  bad.replay =
      "dpcheck replay --property prop.los_sensitivity --variant approx_dp --scalar float "
      "--reproduce 'a1b2|c3`d4'";
  PropertyRun gave_up = ok;
  gave_up.property_id = "prop.unit_norm", gave_up.title = std::string("unit norm ") + kHostile;
  gave_up.variant = "unitized_endpoints", gave_up.scalar = "mp";
  gave_up.status = "gave-up", gave_up.as_expected = false, gave_up.cases_run = 0;
  gave_up.discards = 1000, gave_up.distribution = {};
  gave_up.message = "too many discards";
  // Judged on a domain: 87 cases outside it, 3 failing there (information only).
  bad.domain = "TOL12 in [0.5, 1); scalars double";
  bad.outside = 87;
  bad.outside_failed = 3;
  bad.outside_example = std::string("delta=0x0p+0 | rejects past ") + kHostile;
  // Issue 20: no case failed, but the allowance swamps the effect in hfp32.
  PropertyRun unresolved = ok;
  unresolved.property_id = "prop.geo_stretch", unresolved.title = "stretch through the chain";
  unresolved.scalar = "hfp32", unresolved.status = "not-resolvable", unresolved.discards = 0;
  unresolved.unresolved = kGeoUnresolved;
  return {ok, bad, gave_up, unresolved};
}

std::vector<MutantRun> mutants() {
  const std::vector<std::string> every{"float", "double", "long-double", "mp50", "hfp32", "hfp64"};
  return {{"mut_sign_flip",
           "exact_dp",
           "sin δ with the wrong sign",
           {"prop.los_sensitivity", "prop.direction_error_max"},
           false,
           every,
           "",
           every},
          {"mut_drop_unitize",
           "unitized_endpoints",
           "unitizes U only",
           {"prop.unit_norm"},
           false,
           {"double", "hfp32"},
           std::string("float: the production code ") + kHostile,
           {"double"}},
          {"mut_cross_abs",
           "cross_product",
           std::string("drops the |·| ") + kHostile,
           {"prop.cosine_le_one"},
           false,
           {"double"},
           "the rest: not meant",
           {"double"}},
          {"ok_versine", "exact_dp", "1 - U.V < 1 - TOL12", {}, true, every, "", {}},
          {"ok_flagged",
           "exact_dp",
           std::string("a correct rewrite flagged ") + kHostile,
           {"prop.rule"},
           true,
           {"hfp32"},
           "IEEE: not meant",
           {"hfp32"}}};
}

std::vector<MutantRate> mutant_rates() {
  return {{"double", 3, 3, 1, 0, 1.0, 0.0}, {"hfp32", 2, 1, 2, 1, 0.5, 0.5}};
}

}  // namespace

RunRecord fixture_record() {
  RunRecord r;
  r.case_name = std::string("STS-1 DP fix ") + kHostile;
  r.change_request = "CR-79-0043 | rev. A";
  r.candidate = "exact_dp";

  auto& p = r.provenance;
  p.tool_version = "0.1.0";
  p.git_commit = "e980f1b6c2d3a4b5c6d7e8f90123456789abcdef";
  p.git_dirty = true;
  p.compiler = "GNU 12.2.0";
  p.compiler_flags = "-O3 -DNDEBUG -Wall -Wextra -Wpedantic -Werror";
  p.build_type = "Release";
  p.libraries = {{"Arb", "2.23.0"},           {"Boost", "1.74.0"},
                 {"Eigen", "3.4.0"},          {"GMP", "6.2.1"},
                 {"MPFR", "4.2.0"},           {"fmt", "9.1.0"},
                 {"nlohmann_json", "3.11.2"}, {"rapidcheck", "0~git20230115"}};
  p.seed = 20240917;
  p.cases = 200;
  p.config_source = "configs/sts1 | δ.json";
  p.config_canonical = std::string("{\n  \"case_name\": \"STS-1 DP fix ") +
                       "\\u003cscript\\u003e\",\n  \"cases\": 200,\n  \"note\": \"```\"\n}";
  p.config_sha256 = "3b7f0c3e6a1d2b4c5e6f708192a3b4c5d6e7f8091a2b3c4d5e6f708192a3b4c5";
  p.date_utc = "2024-09-17T12:00:00Z";
  p.command_line = "dpcheck verify --config 'configs/sts1 | δ.json' --seed 20240917";

  r.tol_cases = {
      {"STS-1", "0.999997378244306", "0.041", false,
       "from λ ideal = 0.041 deg/s, memo §2.2 eq. (4)"},
      {"minimum recommended", "0.99999934", "0.0206", true,
       std::string("Ref. 3 value not in the memo text; assumed. ") + kHostile},
      {"cross product", "", "0.005", true, "hardware limit of the bottom curve; assumed"}};

  r.memo_values = {
      {"eq1",
       {2.66666026668e-9, "2.6666602666800001e-9", 20, "rad", "eq. (1) ε max at δ = 0.002 (V3 = 0)",
        "\"insignificant\""}},
      {"eq3", {583.404, "583.40394", 20, "arcsec", "eq. (3) ε max at δ = 0.002", ""}},
      {"lambda_ideal", {0.041, "0.041", 20, "deg/s", "eq. (4) λ ideal, STS-1", "0.041 deg/s"}},
      {"lambda_approx",
       {0.0651589, "0.0651589", 20, "deg/s", "eq. (5) λ at δ = 0.002, STS-1", "0.065 deg/s"}},
      {"degradation", {58.924, "58.924", 0, "%", "λ over λ ideal − 1", "59%"}}};

  r.gates = {{"self-check: memo reproduced", true, "R-MEMO-3, R-MEMO-5 pass"},
             {"self-check: oracle certified", true, "all 5 values certified to ≥ 20 digits"},
             {"self-check: every mutant caught", true, "3 of 3 mutants caught"},
             {"candidate: exact_dp", true,
              "R-LOS-SENS-1, R-COS-1, R-CFG-1 met (R-REGRESS-1 decides the baseline gate)"},
             {"baseline", false, "R-REGRESS-1: accuracy.exact_dp.f32.max_err_ulps regressed"}};
  r.passed = false;
  r.requirements = requirements();
  r.requirements_without_check = {"R-ALIGN-1 (IMU alignment accuracy: analysis only)"};
  r.checks_without_requirement = {"bench.angle_throughput"};
  r.accuracy = accuracy();
  r.flight.semantics = {"Every result truncated <never rounded> & \"cited\" (A22-6821)."};
  r.flight.lambdas = {{"approx_dp",
                       "hfp32",
                       "guard-digit",
                       0.0646001310220967,
                       0.575613,
                       0.063941478976,
                       0.066353945910,
                       true,
                       true,
                       "",
                       {"A-ADD", "A-CONST"}},
                      {"unitized_endpoints",
                       "hfp32",
                       "wide",
                       0.0542466886138904,
                       0.32309,
                       0,
                       0.0605821111545,
                       true,
                       true,
                       "",
                       {}},
                      {"user_variant",
                       "hfp64",
                       "guard-digit",
                       0.041,
                       0,
                       0,
                       0,
                       false,
                       true,
                       "no window derived",
                       {}}};
  r.flight.tol12_word = "X'40FFFFD4' = 0.9999973773956298828125";
  r.flight.cosine_step_fraction = 0.0113673198012201;
  r.flight.underflows = 0;
  r.flight.significance = 8535;
  r.properties = properties();
  r.mutants = mutants();
  r.mutant_rates = mutant_rates();
  r.figures = figures();
  r.findings = {
      {"F-1", "Eq. (1) is not the direction-error maximum",
       "At δ = 0.002 rad the direction error reaches 2.6667e-9 rad at V3 = 0.31, above eq. (1)'s "
       "2.66666026668e-9 rad at V3 = 0; both are below 6e-4 arcsec, so the memo's conclusion "
       "(\"insignificant\") stands.",
       false},
      {"F-2",
       "approx_dp makes the LOS rate test 58.9% less sensitive",
       "λ = 0.0651589 deg/s at δ = 0.002 rad against λ ideal = 0.041 deg/s: 58.924% greater "
       "(memo: 59%).",
       true,
       {"A-ADD", "A-SQRT"}}};
  r.assumption_register = {
      {"A-ADD", "One guard digit <as S/360> & \"cited\".", "A22-6821", "wide add"},
      {"A-SQRT", "SQRT as coded.", "RUNASM/SQRT", "exact root truncated"}};
  // Two plans, a passing and a failing verdict with a TOL12 design and one without.
  r.plans.plans = {"SCALAR: LOS test and TNB_CL in SCALAR (hfp32), guard-digit add",
                   "DOUBLE: LOS test and TNB_CL in DOUBLE (hfp64), guard-digit add"};
  r.plans.candidate_plan = "SCALAR";
  r.plans.tolerance_steps = 5;
  r.plans.step = 0.011367319801220094;
  r.plans.tolerance = 5 * 0.011367319801220094;
  r.plans.derivation = "5 steps <of> 16^-6 & \"cos\"";
  {
    PlanVerdict a;
    a.variant = "exact_dp";
    a.plan = "SCALAR";
    a.production = true;
    a.gating = true;
    a.reported = true;
    // Two ids: a toned verdict cell holding them overflowed its column at 1200 px.
    a.failing = {"R-LOS-SENS", "R-LOS-CHAIN"};
    a.why = "50 % rate 0.8095 +- 0.0049 of the ideal test's";
    a.lambda_measured = a.chain_measured = true;
    a.lambda_deg_s = 0.03958400390109418;
    a.lambda_excess = -0.03453649021721517;
    a.ratio = 0.8095203088835852;
    a.ratio_se = 0.004851453881271272;
    a.far_missed = 0.033;
    a.far_missed_hi = 0.035;
    a.far_missed_trials = 1323;
    a.margin = -0.12;
    a.tol12_found = true;
    a.tol12_word = "X'40FFFFD1'";
    a.tol12_decimal = "0.99999701976776123046875";
    a.tol12_lambda_deg_s = 0.0411;
    a.tol12_excess = 0.00296;
    a.tol12_steps = -3;
    PlanVerdict b = a;
    b.plan = "DOUBLE";
    b.gating = false;
    b.reported = false;
    b.failing.clear();
    b.why.clear();
    b.passed = true;
    b.ratio = 1;
    b.far_missed = b.far_missed_hi = 0;
    b.far_missed_trials = 0;
    b.tol12_found = false;
    b.tol12_note = "lambda stays <above> lambda_ideal";
    r.plans.verdicts = {a, b};
  }
  // Two alternatives; the wide add changes exact_dp's lambda verdict, σ halved does not apply
  // to lambda (a note with markup) and leaves the ratio's verdict.
  r.sensitivity.ran = true;
  r.sensitivity.baseline = "guard-digit add, σ = 20 arcsec";
  r.sensitivity.tolerance_steps = 5;
  r.sensitivity.tolerance = 5 * 0.011367319801220094;
  r.sensitivity.ratio_sigmas = 2;
  r.sensitivity.trials = 40000;
  r.sensitivity.alternatives = {
      {"A-ADD", "wide add", "the add keeps a guard digit (A-ADD)"},
      {"A-NOISE", "σ halved (10 arcsec)", "σ is 20 arcsec, not 10 (A-NOISE)"}};
  {
    SensitivityCell fails, holds, na;
    fails.applicable = fails.measured = true;
    fails.value = 0.0812;
    holds = fails;
    holds.value = 0.0312;
    holds.holds = holds.changes = true;
    na.note = "no <noise> & \"enters\" lambda";
    SensitivityRow lam{"lambda_excess",      "exact_dp", "hfp32",
                       {"A-ADD", "A-CONST"}, fails,      {holds, na}};
    SensitivityCell ratio;
    ratio.applicable = ratio.measured = true;
    ratio.value = 0.8095;
    ratio.se = 0.0049;
    SensitivityRow chain{"ratio", "exact_dp", "SCALAR", {"A-NOISE"}, ratio, {ratio, ratio}};
    r.sensitivity.rows = {lam, chain};
  }
  r.baseline = {{"accuracy.exact_dp.f32.max_err_ulps", 0.5, 0.75, 0.1, true},
                {"lambda.approx_dp.sts1", 0.0651589, 0.0651589, 1e-7, false}};
  r.metrics = {{"accuracy.exact_dp.f32.max_err_ulps", 0.75},
               {"lambda.approx_dp.sts1", 0.0651589},
               {"tiny", 5e-324},
               {"third", 1.0 / 3.0},
               {"huge", 1.7976931348623157e308},
               {"point_three", 0.1 + 0.2}};
  return r;
}

}  // namespace dpcheck::reports::testing
