#include "analysis/comparison.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "analysis/pair_sampler.hpp"
#include "oracle/memo_equations.hpp"
#include "properties/hexfloat.hpp"
#include "properties/scalar.hpp"
#include "properties/scalar_units.hpp"
#include "properties/sensitivity.hpp"
#include "variants/decimal.hpp"
#include "variants/thresholds.hpp"

namespace dpcheck::analysis {

namespace {

using R = TruthReal;

/// Inferred angles span 1e-6 to 1e-1 rad: from well below the float cosine's resolution
/// (~3.5e-4 rad, FACTS.md) to far above every TOL12 limit.
constexpr int kLowDecade = kComparisonLowDecade;
constexpr int kDecades = kComparisonDecades;

template <class T>
R truth_of(const T& x) {
  if constexpr (std::is_same_v<T, Mp>) {
    return analysis::to_truth(x);
  } else if constexpr (variants::is_hfp_v<T>) {
    const R f(static_cast<unsigned long long>(x.fraction()));  // <= 56 bits: exact
    return ldexp(x.negative() ? R(-f) : f, x.exp2());
  } else {
    return R(x);  // float, double and long double convert exactly at 268 bits
  }
}

/// The per-operation error unit u_T (properties/scalar_units.hpp): ε/2 for IEEE types, the
/// truncation bound (16/15)·16^(1-D) for the hexadecimal formats.
template <class T>
R unit_of() {
  return analysis::to_truth(properties::op_error_bound<T>());
}

template <class T>
oracle::RVec3<R> truth_of(const variants::Vec3<T>& v) {
  return {truth_of(v[0]), truth_of(v[1]), truth_of(v[2])};
}

/// Spacing of T's values at |x|: 2^(e − p) for |x| = m·2^e, m ∈ [1/2, 1), p = T's digits.
template <class T>
R ulp_at(const R& x) {
  int e = 0;
  (void)frexp(x, &e);
  if constexpr (variants::is_hfp_v<T>) {
    // 16^(h − D) for 16^(h−1) <= |x| < 16^h: |x| < 2^e gives h = ceil(e / 4).
    const int h = e > 0 ? (e + 3) / 4 : -((-e) / 4);
    return ldexp(R(1), 4 * (h - T::digits));
  } else {
    return ldexp(R(1), e - std::numeric_limits<T>::digits);
  }
}

/// Exact hex-float text of an mp50 value ("0x1.8p-3"): the same form as C's %a.
std::string mp_hex(const Mp& x) {
  if (x == 0) return "0x0p+0";
  int e = 0;
  Mp f = frexp(abs(x), &e) * 2 - 1;  // |x| = (1 + f)·2^(e − 1), f ∈ [0, 1)
  std::string digits;
  while (f != 0) {  // each step shifts four exact bits out: ends after digits/4 steps
    f *= 16;
    const Mp d = trunc(f);
    f -= d;
    digits += "0123456789abcdef"[d.convert_to<int>()];
  }
  const int p = e - 1;
  return std::string(x < 0 ? "-" : "") + "0x1" + (digits.empty() ? "" : "." + digits) + "p" +
         (p < 0 ? "-" : "+") + std::to_string(p < 0 ? -p : p);
}

/// Exact text of a T value: C99 hex float (the properties:: form for float and double).
template <class T>
std::string hex_text(const T& x) {
  if constexpr (std::is_same_v<T, Mp>) {
    return mp_hex(x);
  } else if constexpr (variants::is_hfp_v<T>) {
    return flight::hex_word(x);
  } else if constexpr (std::is_same_v<T, long double>) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%La", x);
    return buf;
  } else {
    return properties::hex(static_cast<double>(x));
  }
}

/// properties::to_fields' layout with T's exact values: for float and double it is
/// to_fields itself (parse_fields reads it back); long double and mp50 carry more digits.
template <class T>
std::string fields_text(const T& delta, const T& tol12, const variants::Vec3<T>& u,
                        const variants::Vec3<T>& v) {
  std::string s = "delta=" + hex_text(delta) + " tol12=" + hex_text(tol12) + " u=";
  for (int i = 0; i < 3; ++i) s += (i ? "," : "") + hex_text(u[i]);
  s += " v=";
  for (int i = 0; i < 3; ++i) s += (i ? "," : "") + hex_text(v[i]);
  return s;
}

/// Rounding allowance for a computed LOS value above 1, relative, in units u_T = unit
/// roundoff of T (for the hexadecimal formats the truncation bound; each count below is a
/// bound on one operation's relative error, which truncation also meets). In exact arithmetic
/// exact_dp's cosine of inputs u, v is at most |u||v| (a rotation keeps lengths) and
/// unitized_endpoints' at most 1, so a value above max(1, |u||v|) is rounding or the variant's
/// arithmetic. Rounding contributes at most (first order, standard dot-product bounds γ_n ≈ n·u):
///   exact_dp: C, S within 1 ulp (2u relative) → C² + S² within 4u, i.e. 2u per end point;
///   each rotated component a 2-term dot, 2u per end point; the 3-term U'·V', 3u:
///   2·2 + 2·2 + 3 = 11u;
///   unitized_endpoints: r·r 3u (1.5u after sqrt), sqrt u, division u per end point; the dot
///   3u: 2·3.5 + 3 = 10u.
/// 16u covers both with room for second-order terms; approx_dp's excess, δ²·(U1V1 + U2V2),
/// is 4e-6 at δ = 0.002, above 16u even in float (1e-6).
constexpr int kRoundingUnits = 16;

/// One (variant, scalar) cell, accumulated over the samples.
struct Cell {
  R max_err = -1, max_ulps = 0, sum_err2 = 0, sum_ulps2 = 0, max_norm_dev = 0, max_excess = 0;
  int above = 0, beyond = 0;
  int interrupted = 0;  ///< pairs on which the flight arithmetic took a program interrupt
  std::string worst_text;
  oracle::RVec3<R> worst_u{0, 0, 0}, worst_v{0, 0, 0};  ///< the inputs exactly
  R worst_truth = 0;
};

/// The sample rounded into T, and the truth for exactly those inputs.
template <class T>
struct Rounded {
  variants::Vec3<T> u, v;
  R truth;
  R norm_product;  ///< |u|·|v| of the rounded inputs
};

template <class T>
Rounded<T> round_into(const MpVec& u, const MpVec& v) {
  Rounded<T> r;
  for (int i = 0; i < 3; ++i) {
    r.u[i] = variants::from_mp<T>(u[i]);  // one conversion (IEEE: to nearest)
    r.v[i] = variants::from_mp<T>(v[i]);
  }
  const auto a = truth_of(r.u), b = truth_of(r.v);
  r.truth = true_angle(a, b);
  r.norm_product = oracle::norm(a) * oracle::norm(b);
  return r;
}

template <class T>
void accumulate(const variants::Entry& e, const Rounded<T>& in, const T& delta,
                const variants::Thresholds<T>& th, Cell& a) {
  // An exponent overflow or a divide by zero in hfp is a program interrupt: the pair gives
  // the variant no result; it is counted, and the statistics are over the pairs that did.
  std::optional<variants::PairOutcome<T>> run;
  try {
    run = variants::run_pair<T>(e, delta, in.u, in.v, th);
  } catch (const flight::ExponentOverflow&) {
  } catch (const flight::DivideByZero&) {
  }
  if (!run) {
    ++a.interrupted;
    return;
  }
  const auto& r = *run;
  const R err = abs(truth_of(r.angle) - in.truth);
  const R ulps = err / ulp_at<T>(in.truth);
  a.sum_err2 += err * err;
  a.sum_ulps2 += ulps * ulps;
  a.max_ulps = std::max(a.max_ulps, ulps);
  if (err > a.max_err) {
    a.max_err = err;
    a.worst_text = fields_text(delta, th.tol12, in.u, in.v);
    a.worst_truth = in.truth;
    a.worst_u = truth_of(in.u);
    a.worst_v = truth_of(in.v);
  }
  for (const variants::Vec3<T>* p : {&r.u, &r.v})
    a.max_norm_dev = std::max(a.max_norm_dev, R(abs(oracle::norm(truth_of(*p)) - 1)));
  const R lv = truth_of(r.los_value);
  if (lv > 1) {
    ++a.above;
    a.max_excess = std::max(a.max_excess, R(lv - 1));
    if (lv > std::max(R(1), in.norm_product) * (1 + unit_of<T>() * kRoundingUnits)) ++a.beyond;
  }
}

/// The exact decimal expansion of a binary value held in R. A p-bit mantissa times 2^-k
/// has at most log10(2^p) + 0.7·k significant decimal digits: below 200 for every scalar
/// here (mp50: 168 bits, angles and components above 2^-60), so 220 digits are exact; the
/// read-back check makes sure.
std::string exact_decimal(const R& x) {
  std::string s = x.str(220, std::ios_base::scientific);
  if (R(s) != x) throw std::logic_error("accuracy: decimal expansion is not exact: " + s);
  const auto e = s.find('e');
  std::string mant = s.substr(0, e);
  while (mant.size() > 1 && mant.back() == '0') mant.pop_back();
  if (mant.back() == '.') mant.pop_back();
  return mant + s.substr(e);
}

std::array<oracle::Exact, 3> exact_vec(const oracle::RVec3<R>& v) {
  return {*oracle::Exact::parse_decimal(exact_decimal(v.x)),
          *oracle::Exact::parse_decimal(exact_decimal(v.y)),
          *oracle::Exact::parse_decimal(exact_decimal(v.z))};
}

/// The worst sample's truth re-certified by oracle::pair from the inputs' exact decimals.
void certify_worst(const ComparisonInputs& c, const Cell& a, AccuracyDetail& dt) {
  dt.worst_true_angle_rad = static_cast<double>(a.worst_truth);
  const oracle::PairAnswer cert = oracle::pair(oracle::PairQuery{
      *oracle::Exact::parse_decimal(c.delta_rad), c.tolerance,
      *oracle::Exact::parse_decimal(c.interval_s), exact_vec(a.worst_u), exact_vec(a.worst_v), 30});
  dt.worst_truth_certified_digits = cert.true_angle_rad.certified_digits;
  // The decimal is rounded to its digits: agreement to one unit in the last certified one.
  dt.worst_truth_confirmed =
      cert.true_angle_rad.certified &&
      abs(R(cert.true_angle_rad.decimal) - a.worst_truth) <=
          abs(a.worst_truth) * pow(R(10), 1 - cert.true_angle_rad.certified_digits);
}

template <class T>
void finish(const variants::Entry& e, const ComparisonInputs& c, const std::string& tol12,
            int samples, const Cell& a, reports::AccuracyStats& st, AccuracyDetail& dt) {
  const auto n = static_cast<double>(samples - a.interrupted);
  st.samples = samples - a.interrupted;
  st.max_err_ulps = static_cast<double>(a.max_ulps);
  st.rms_err_ulps = n > 0 ? static_cast<double>(sqrt(a.sum_ulps2 / n)) : 0.0;
  st.max_err_arcsec = static_cast<double>(oracle::eq::rad_to_arcsec(std::max(a.max_err, R(0))));
  st.rms_err_arcsec =
      n > 0 ? static_cast<double>(oracle::eq::rad_to_arcsec(sqrt(a.sum_err2 / n))) : 0.0;
  st.worst_input = a.worst_text;
  st.max_norm_deviation = static_cast<double>(a.max_norm_dev);
  st.cosines_above_one = a.above;
  st.interrupted = a.interrupted;
  dt.rounding_bound = static_cast<double>(unit_of<T>() * kRoundingUnits);
  dt.above_one_beyond_rounding = a.beyond;
  dt.max_excess_over_one = static_cast<double>(a.max_excess);
  if (!a.worst_text.empty()) certify_worst(c, a, dt);
  const auto m = properties::measure_lambda<T>(e, c.delta_rad, tol12, c.interval_s);
  dt.lambda_ok = m.ok;
  dt.lambda_monotone = m.monotone();
  dt.lambda_note = m.note;
  st.lambda_deg_s = m.ok ? m.lambda_deg_s_value : 0.0;
}

/// Everything one scalar type needs, set up once: δ and the thresholds rounded into T.
template <class T>
struct ScalarSetup {
  T delta;
  variants::Thresholds<T> th;
  ScalarSetup(const ComparisonInputs& c, const std::string& tol12)
      : delta(variants::from_decimal<T>(c.delta_rad)), th(variants::make_thresholds<T>(tol12)) {}
};

template <class... T>
std::tuple<ScalarSetup<T>...> setups_for(variants::TypeList<T...>, const ComparisonInputs& c,
                                         const std::string& tol12) {
  return {ScalarSetup<T>(c, tol12)...};
}

}  // namespace

VariantComparison compare_variants(const ComparisonInputs& c, const variants::Registry& reg,
                                   const StepProgress& progress) {
  const std::string& tol12 = c.tol12;
  const auto entries = reg.entries();
  constexpr std::size_t kScalars = properties::kAllScalars.size();
  std::vector<Cell> cells(entries.size() * kScalars);
  // One setup per scalar type, in variants::ScalarTypes' order (= properties::kAllScalars').
  const auto setups = setups_for(variants::ScalarTypes{}, c, tol12);

  // One pass over the samples, each drawn once and judged in every cell: memory stays
  // constant however many cases are asked for.
  PairSampler sampler(analysis_seed(c.seed, "variant-comparison"));
  const int step = std::max(1, c.cases / 20);
  for (int i = 0; i < c.cases; ++i) {
    const MpVec u = sampler.unit_vector();
    const MpVec w = sampler.perpendicular(u);
    const Mp rho = pow(Mp(10), Mp(kDecades) * Mp(sampler.uniform01()) + kLowDecade);
    const MpVec v = PairSampler::turned(u, w, rho);
    // Each scalar type's column: the pair rounded into it once, then every variant.
    std::apply(
        [&](const auto&... setup) {
          std::size_t j = 0;
          (
              [&](const auto& st) {
                using T = std::decay_t<decltype(st.delta)>;
                const auto in = round_into<T>(u, v);
                for (std::size_t k = 0; k < entries.size(); ++k)
                  accumulate(entries[k], in, st.delta, st.th, cells[k * kScalars + j]);
                ++j;
              }(setup),
              ...);
        },
        setups);
    if (progress && ((i + 1) % step == 0 || i + 1 == c.cases))
      progress("variant comparison: samples", i + 1, c.cases);
  }
  VariantComparison out;
  const int total = static_cast<int>(cells.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    for (std::size_t j = 0; j < kScalars; ++j) {
      const properties::Scalar s = properties::kAllScalars[j];
      reports::AccuracyStats st;
      AccuracyDetail dt;
      st.variant = dt.variant = std::string(entries[k].name);
      st.scalar = dt.scalar = std::string(properties::name(s));
      properties::dispatch(s, [&](auto zero) {
        finish<decltype(zero)>(entries[k], c, tol12, c.cases, cells[k * kScalars + j], st, dt);
      });
      out.stats.push_back(std::move(st));
      out.detail.push_back(std::move(dt));
      if (progress)
        progress("variant comparison: lambda and certification",
                 static_cast<int>(k * kScalars + j) + 1, total);
    }
  }
  out.sampling =
      std::to_string(c.cases) +
      " end-point pairs per variant and scalar, the same for all: U uniform on the unit sphere, "
      "V at an angle log-uniform on [1e-" +
      std::to_string(-kLowDecade) + ", 1e-" + std::to_string(-(kLowDecade + kDecades)) +
      "] rad from U in a uniform direction, drawn in mp50 and rounded once into each scalar "
      "type (mp50 sees them as drawn), δ = " +
      c.delta_rad + " rad, TOL12 of " + c.tol_case_name + " = " + tol12 +
      ". Error: the variant's inferred angle (acos or asin of its LOS value, clamped to [-1, "
      "1]) against the oracle's atan2(|u×v|, u·v) at " +
      std::to_string(kTruthDigits) +
      " digits for the same rounded inputs (each worst input re-certified with oracle::pair). "
      "Generator seed " +
      std::to_string(analysis_seed(c.seed, "variant-comparison")) + " (derived from run seed " +
      std::to_string(c.seed) + ").";
  return out;
}

}  // namespace dpcheck::analysis
