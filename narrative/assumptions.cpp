#include "narrative/assumptions.hpp"

#include <fmt/format.h>

#include "flight/halsrt.hpp"
#include "geometry/conventions.hpp"
#include "reports/number_format.hpp"

namespace dpcheck::narrative {

std::vector<std::string> ids(std::initializer_list<std::string_view> list) {
  return {list.begin(), list.end()};
}

std::vector<reports::Assumption> assumption_register(const reports::RunRecord& r) {
  namespace a = assumption;
  std::string tol12 = "Figure 3's curves use these TOL12 cases:";
  for (const auto& c : r.tol_cases)
    tol12 += fmt::format(" {} ({}{})", c.name, c.assumption ? "assumption" : "memo",
                         c.note.empty() ? "" : ": " + c.note);
  const reports::SystemAnalysis& s = r.system;
  auto entry = [](std::string_view id, std::string what, std::string source,
                  std::string alternatives) {
    return reports::Assumption{std::string(id), std::move(what), std::move(source),
                               std::move(alternatives)};
  };
  std::vector<reports::Assumption> out{
      entry(a::add,
            "The AP-101's short and long add/subtract keep one guard digit (as S/360): the "
            "smaller operand shifted right to seven (fifteen) digits, normalized, truncated.",
            "IBM A22-6821 (S/360 PoO); AP-101S PoO 85-C67-001 sec. 8 (\"seven hexadecimal "
            "digits and a possible carry\"); Hercules float.c",
            "wide: the exact sum truncated once (other public AP-101S reconstructions). Every "
            "flight λ is computed under both."),
      entry(a::constants,
            "Premission constants (TOL12, sin(acos TOL12), δ, SDP, CDP) enter the short and "
            "long formats by truncation of the exact value.",
            "none public (the run-time library stores π rounded, X'413243F7')",
            "rounded (LRER, half up in magnitude)"),
      entry(a::routines,
            "The flight code forms dot products and matrix-vector products through the "
            "run-time routines VV6S3/VV6D3 and MV6S3 (left to right, exact ME products, long "
            "sums for the dot product, short sums for MV6S3).",
            "RUNASM/VV6S3, MV6S3; HAL/S-FC's code generation not checked",
            "in-line code in another order or precision"),
      entry(a::long_ops,
            "The AP-101S long multiply is the exact product truncated, and its 29-bit long "
            "divide case does not occur.",
            "AP-101S PoO 85-C67-001 8.24 (68-bit partial products; divide limited to 29 bits "
            "\"under certain conditions\")",
            "68-bit partial products; a 29-bit quotient (neither modelled)"),
      entry(a::los_precision,
            "The LOS rate test (end points and inner or cross product) is computed in HAL/S "
            "SCALAR, i.e. the short format (the memo's \"single-precision\" inner product).",
            "JSC-16238 sec. 2.2 (\"inherently inaccurate\"); the flight code is not public",
            "DOUBLE (the long format, hfp64): λ is also given in hfp64"),
      entry(a::chain_precision,
            "TNB_CL is formed in the same precision as the LOS test (SCALAR in hfp32).",
            "not public",
            "TNB_CL formed in DOUBLE and stored SCALAR, with the LOS test in SCALAR: the plan "
            "MIXED, judged beside SCALAR in every run (the summary's plan table)"),
      entry(a::chain, std::string(geometry::kConventions), "none public (the memo states none)",
            "other axis and sign conventions; λ per attitude is derived for these"),
      entry(a::trackers, std::string(geometry::kTrackerAssumption),
            "NASA Shuttle Reference Manual (boresights roughly along -Y, -Z; field about 10 deg)",
            "other boresights or field size"),
      entry(a::noise,
            fmt::format("Per-sample tracker noise σ = {} arcsec per field axis, Gaussian, "
                        "independent between samples.",
                        reports::format_number(s.sigma_arcsec, 4)),
            "none public (configuration key system.noise_arcsec)", "any σ from 0 to 3600"),
      entry(a::debris,
            fmt::format("Debris crosses the field in straight tracks at rates log-uniform on "
                        "[{}, {}] deg/s, in random directions, wholly inside the field; inner "
                        "roll uniform within its configured range, the other gimbals uniform.",
                        reports::format_number(s.rate_min_deg_s, 4),
                        reports::format_number(s.rate_max_deg_s, 4)),
            "none public (configuration keys system.debris_rate_*)",
            "other rate laws and bounds (configurable)"),
      entry(a::tol12_cases, tol12, "JSC-16238 eq. (4) for STS-1; Ref. 3 not public",
            "other TOL12 values for Figure 3's middle and bottom curves (configurable)"),
      entry(a::figure2_simulation,
            "Figure 2's ε_mean: the mean over random star pairs of the equivalent LOS angle "
            "error, as defined in Figure 2's caption.",
            "JSC-16238 does not describe its simulation", "other pair distributions"),
      entry(a::plan,
            "The production variants are coded in SCALAR throughout: the LOS test's end "
            "points and inner (or cross) product in the short format, TNB_CL formed in SCALAR, "
            "the guard-digit add (plan SCALAR, the candidate gate's default).",
            "JSC-16238 sec. 2.2 (\"single-precision\" inner product); the flight code's "
            "declarations are not public",
            "DOUBLE (hfp64 throughout), MIXED (TNB_CL formed in DOUBLE), the wide add: every "
            "production variant is judged in each configured plan (the summary's first "
            "table); --plan or the configuration's plan gates the candidate in another"),
  };
  for (const auto& rt : flight::runtime_assumptions())
    out.push_back({rt.id, rt.what, rt.source, rt.alternatives});
  return out;
}

std::vector<reports::SensitivityAlternative> sensitivity_alternatives(double sigma) {
  namespace a = assumption;
  const std::string s = reports::format_number(sigma, 4);
  return {
      {std::string(a::add), "wide add (the exact sum truncated once)",
       "the add keeps a guard digit (A-ADD)"},
      {fmt::format("{}/{}/{}", a::sqrt, a::unit, a::cross),
       "run-time routines idealized (exact root truncated, V / sqrt(V.V), short cross product)",
       "SQRT, UNIT and the cross product are the run-time routines as coded (RT-SQRT, RT-UNIT, "
       "RT-CROSS)"},
      {std::string(a::constants), "constants rounded", "the constants are truncated (A-CONST)"},
      {std::string(a::chain_precision), "TNB_CL formed in DOUBLE (the plan MIXED)",
       "TNB_CL is formed in SCALAR (A-TNBCL-PREC)"},
      {std::string(a::noise),
       fmt::format("σ halved ({} arcsec)", reports::format_number(sigma / 2, 4)),
       fmt::format("σ is {} arcsec, not {} (A-NOISE)", s, reports::format_number(sigma / 2, 4))},
      {std::string(a::noise),
       fmt::format("σ doubled ({} arcsec)", reports::format_number(sigma * 2, 4)),
       fmt::format("σ is {} arcsec, not {} (A-NOISE)", s, reports::format_number(sigma * 2, 4))},
  };
}

std::string sensitivity_baseline(double sigma) {
  return fmt::format(
      "guard-digit add, the run-time routines as coded, constants truncated, TNB_CL formed in "
      "SCALAR (the plan SCALAR), σ = {} arcsec",
      reports::format_number(sigma, 4));
}

}  // namespace dpcheck::narrative
