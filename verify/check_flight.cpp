// λ in the AP-101's own arithmetic (flight/hfp.hpp), under both readings of the short
// add/subtract, at the memo's point; the emulator's policy example as a self-check.
#include <fmt/format.h>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>

#include "flight/hfp.hpp"
#include "narrative/assumptions.hpp"
#include "properties/lambda_window.hpp"
#include "properties/sensitivity.hpp"
#include "reports/metric_keys.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "verify/evidence.hpp"

namespace dpcheck::verify {

namespace {

using properties::Mp;

constexpr flight::AddPolicy kPolicies[] = {flight::AddPolicy::guard_digit, flight::AddPolicy::wide};

std::vector<std::string> semantics() {
  return {
      "Format: sign, 7-bit excess-64 characteristic (power of 16), 6 (short) or 14 (long) hex "
      "fraction digits; results normalized or a true zero (S/360 PoO A22-6821; AP-101S PoO "
      "85-C67-001 sec. 8).",
      "Every result truncated, never rounded (A22-6821; 85-C67-001 sec. 8).",
      "Add/subtract, policy guard-digit (default): the smaller operand shifted right keeping one "
      "guard digit, normalized, truncated (A22-6821 Add Normalized; 85-C67-001 8.9/8.10: "
      "\"seven hexadecimal digits and a possible carry\"; Hercules float.c add_sf). Policy wide: "
      "the exact sum truncated once (other AP-101S reconstructions). X'41100000' - X'3FFFFFFF' = "
      "X'40F00001' (guard-digit) or X'40F00000' (wide).",
      "Multiply: the exact product truncated (A22-6821 ME/MER). Assumption: the AP-101S long "
      "multiply's 68-bit partial products (85-C67-001 8.24) are modelled as the exact product.",
      "Divide: the exact quotient truncated. Assumption: the AP-101S long divide's 29-bit case is "
      "not modelled.",
      "Dot product U.V as the run-time library's VV6S3 (short) / VV6D3 (long): left to right, "
      "products exact and sums long for short operands, stored short (truncated). Matrix times "
      "vector as MV6S3: short products and short adds, left to right. Assumption: the flight "
      "code calls these routines (HAL/S-FC's code generation was not checked).",
      "Short square root: the HAL/S run-time SQRT as coded, instruction by instruction "
      "(flight/halsrt.hpp: fixed-point seed A - B/(C + M), two Newton passes, one unit of the "
      "last digit added before the second, which in effect rounds; assumptions RT-SQRT, RT-DR, "
      "RT-CC, RT-HALF). Long square root: the HAL/S run-time DSQRT as coded (quadratic seed in "
      "halfword fixed point, one short Newton pass, one long correction, the low word cut to 10 "
      "bits: 34 fraction bits, relative error below 2^-30; assumptions RT-DSQRT, RT-MR, "
      "RT-MER). Alternative for both: the exact root truncated.",
      "HAL/S UNIT, ABVAL and the cross product of SCALAR 3-vectors as the run-time routines "
      "VV10S3 (exact squares summed long in the order z, y, x; SQRT; DER per component), VV9S3 "
      "(short squares and adds, x, y, z; SQRT) and VX6S3 (exact ME products, long SEDR, stored "
      "short); assumptions RT-UNIT, RT-ABVAL, RT-CROSS. Alternatives: V / sqrt(V.V) through "
      "VV6S3, short products and subtract. DOUBLE 3-vectors likewise through VV10D3 (long "
      "squares summed z, y, x; DSQRT; each component times the long reciprocal), VV9D3 and "
      "VX6D3 (long products and difference); assumptions RT-UNIT-LONG, RT-ABVAL-LONG, "
      "RT-CROSS-LONG; alternative V / sqrt(V.V) through VV6D3.",
      "sin, cos, acos, asin of premission constants (SDP, CDP) and reported angles: the exact "
      "value truncated.",
      "Premission constants (TOL12, sin(acos TOL12), SDP, CDP) and inputs enter from the exact "
      "value by truncation; rounding (as LRER, half up in magnitude) is the alternative policy.",
      "Exponent overflow and divide by zero throw (program interrupt, nothing stored); "
      "underflow and significance store a true zero and are counted.",
  };
}

/// The emulator's policy with add policy `add`: the run-time routines as coded, or (idealized)
/// the exact root truncated, UNIT as V / sqrt(V.V) and the cross product in short operations.
flight::Policy policy_of(flight::AddPolicy add, bool idealized) {
  flight::Policy p;
  p.add = add;
  if (idealized) {
    p.sqrt = flight::SqrtModel::exact_truncated;
    p.unit = flight::UnitModel::vv6_dot;
    p.cross = flight::CrossModel::short_ops;
  }
  return p;
}

template <class T>
reports::FlightLambda measure(const variants::Entry& e, variants::Design role,
                              const oracle::MemoAnswer& a, flight::AddPolicy policy,
                              bool idealized = false) {
  const flight::PolicyScope scope(policy_of(policy, idealized));
  const auto m = properties::measure_lambda<T>(e, kMemoDelta, a.tol12.decimal, kMemoInterval);
  const auto w = properties::window_for<T>(role, kMemoDelta, a, kMemoInterval);
  reports::FlightLambda l;
  l.variant = std::string(e.name);
  l.scalar = std::is_same_v<T, variants::hfp32> ? "hfp32" : "hfp64";
  l.add_policy = std::string(flight::name(policy));
  l.lambda_deg_s = m.ok ? m.lambda_deg_s_value : std::numeric_limits<double>::quiet_NaN();
  l.excess = static_cast<double>(m.lambda_deg_s / Mp(a.lambda_ideal_deg_s.decimal) - 1);
  l.monotone = m.monotone();
  l.note = m.note;
  if (w) {
    const Mp interval(kMemoInterval);
    l.window_lo_deg_s =
        static_cast<double>(properties::rad_over_interval_to_deg_s(w->lo, interval));
    l.window_hi_deg_s =
        static_cast<double>(properties::rad_over_interval_to_deg_s(w->hi, interval));
    // Every transition seen must lie in the window: the mixed region, not just θ*.
    l.inside_window = m.ok && w->contains(m.theta_star) && w->contains(m.highest_accept) &&
                      w->contains(m.lowest_reject);
  }
  return l;
}

}  // namespace

Step<reports::FlightArithmetic> check_flight() {
  Step<reports::FlightArithmetic> step;
  std::vector<CheckResult>& out = step.checks;
  reports::FlightArithmetic& f = step.section;
  f.semantics = semantics();
  const TolCaseConfig sts1{"STS-1", kMemoLambdaIdeal, std::nullopt, false, "", "inner_product"};
  const oracle::MemoAnswer a = memo_at(kMemoDelta, sts1, kMemoInterval);
  const auto tol12 = variants::from_decimal<variants::hfp32>(a.tol12.decimal);
  f.tol12_word = flight::hex_word(tol12) + " = " + flight::exact_decimal(tol12);
  // One step of 16^-6 in cos ρ moves ρ by 16^-6 / sin ρ; as a fraction of ρ_ideal.
  const Mp rho = acos(Mp(a.tol12.decimal));
  f.cosine_step_fraction = (ldexp(Mp(1), -24) / (sin(rho) * rho)).convert_to<double>();

  // FLIGHT-POLICY: the two add policies differ where the sources say they do.
  {
    const auto x = variants::hfp32::from_bits(0x41100000),
               y = variants::hfp32::from_bits(0x3FFFFFFF);
    const auto guard = x - y;
    const flight::PolicyScope wide({flight::AddPolicy::wide, flight::ConstantPolicy::truncate});
    const auto exact = x - y;
    const bool ok = guard.bits() == 0x40F00001u && exact.bits() == 0x40F00000u;
    out.push_back({"FLIGHT-POLICY", "harness", ok,
                   "X'41100000' - X'3FFFFFFF' = X'40F00001' (guard-digit) and X'40F00000' (wide)",
                   "guard-digit " + flight::hex_word(guard) + ", wide " + flight::hex_word(exact),
                   ok ? "exact" : "differs", "bit for bit", ""});
  }

  // FLIGHT-LAMBDA: each production variant's λ in hfp32 and hfp64 inside its derived
  // truncation window, under both add policies (the windows count the guard digit's extra
  // loss, which bounds the wide policy too). The window is as wide as the truncations it
  // counts, so it judges the emulator's self-consistency (self-check), never a variant
  // (PLAN-LAMBDA does): one harness check over the production registry, whatever the
  // candidate. The masked events (true zeros stored) are counted over these measurements.
  flight::events() = {};
  CheckResult c{"FLIGHT-LAMBDA",
                "harness",
                true,
                "each production variant's lambda inside its derived truncation window "
                "(properties/lambda_window.hpp) in hfp32 and hfp64 under both add policies, at "
                "delta = 0.002 rad, STS-1",
                "",
                "",
                "window of the accept decision, hexadecimal budgets",
                ""};
  for (const variants::Entry& e : variants::registry().entries()) {
    const variants::Design role = e.design();
    for (const auto policy : kPolicies) {
      // The same λ with the idealized run-time forms (exact root truncated, V / sqrt(V.V),
      // short cross product): the sensitivity to RT-SQRT, RT-UNIT, RT-CROSS. A λ that moves
      // with them rests on them; the others rest on the arithmetic's own assumptions only.
      // In hfp64 the long routines (DSQRT, VV10D3, VV9D3, VX6D3) against the same idealized
      // forms: the sensitivity to RT-DSQRT (with its readings RT-MR, RT-MER) and RT-*-LONG.
      const flight::Events counted = flight::events();  // the counts cover the table only
      const auto idealized = measure<variants::hfp32>(e, role, a, policy, true);
      const auto idealized_long = measure<variants::hfp64>(e, role, a, policy, true);
      flight::events() = counted;
      for (const auto* i : {&idealized, &idealized_long}) {
        step.metrics[reports::metric_key::lambda(i->variant, i->scalar, i->add_policy, true)] =
            i->lambda_deg_s;
        step.metrics[reports::metric_key::lambda_excess(i->variant, i->scalar, i->add_policy,
                                                        true)] = i->excess;
      }
      namespace as = narrative::assumption;
      for (auto l : {measure<variants::hfp32>(e, role, a, policy),
                     measure<variants::hfp64>(e, role, a, policy)}) {
        l.rests_on = narrative::ids({as::add, as::constants, as::routines, as::los_precision});
        if (l.scalar == "hfp64") {
          l.rests_on.emplace_back(as::long_ops);
          l.idealized_lambda_deg_s = idealized_long.lambda_deg_s;
          if (idealized_long.lambda_deg_s != l.lambda_deg_s)
            for (auto id : {as::dsqrt, as::dsqrt_mr, as::dsqrt_mer, as::unit_long, as::abval_long,
                            as::cross_long})
              l.rests_on.emplace_back(id);
        } else {
          l.idealized_lambda_deg_s = idealized.lambda_deg_s;
          if (idealized.lambda_deg_s != l.lambda_deg_s)
            for (auto id : {as::sqrt, as::unit, as::abval, as::cross}) l.rests_on.emplace_back(id);
        }
        step.metrics[reports::metric_key::lambda(l.variant, l.scalar, l.add_policy)] =
            l.lambda_deg_s;
        step.metrics[reports::metric_key::lambda_excess(l.variant, l.scalar, l.add_policy)] =
            l.excess;
        c.measured +=
            fmt::format("{}{} {} {}: {:.9g} deg/s ({:+.4g} %)", c.measured.empty() ? "" : "; ",
                        l.variant, l.scalar, l.add_policy, l.lambda_deg_s, l.excess * 100);
        // A variant whose lambda cannot be measured fails its own R-LOS-SENS
        // (LAMBDA-MEASURABLE); the emulator's consistency is judged on the others.
        if (l.window_hi_deg_s > 0 && std::isfinite(l.lambda_deg_s)) {
          c.passed = c.passed && l.inside_window;
          if (!l.inside_window)
            c.detail +=
                fmt::format("{} {} {}: outside [{:.9g}, {:.9g}] deg/s {}; ", l.variant, l.scalar,
                            l.add_policy, l.window_lo_deg_s, l.window_hi_deg_s, l.note);
        }
        f.lambdas.push_back(l);
      }
    }
  }
  out.push_back(std::move(c));
  f.underflows = flight::events().underflow;
  f.significance = flight::events().significance;
  return step;
}

}  // namespace dpcheck::verify
