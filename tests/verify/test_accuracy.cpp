// The variant comparison: every variant in every scalar type against the oracle, with
// errors inside bounds derived from each variant's arithmetic, and exact worst inputs.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "analysis/pair_sampler.hpp"
#include "flight/hfp.hpp"
#include "properties/pass_case.hpp"
#include "tests/memo/sts1_point.hpp"
#include "variants/decimal.hpp"
#include "variants/registry.hpp"
#include "verify/accuracy.hpp"

namespace dv = dpcheck::verify;
namespace da = dpcheck::analysis;
using da::TruthReal;
using dpcheck::reports::AccuracyStats;
using dv::Mp;

namespace {

constexpr double kDelta = 0.002;
/// The sampled angles span [1e-6, 1e-1] rad (accuracy.hpp).
constexpr double kRhoMin = 1e-6, kRhoMax = 1e-1;

dv::Config accuracy_config() {
  dv::Config c = dv::default_config();
  c.cases = 200;
  return c;
}

const dv::VariantComparison& comparison() {
  static const dv::VariantComparison v = dv::compare_variants(accuracy_config());
  return v;
}

struct Row {
  const AccuracyStats& st;
  const dv::AccuracyDetail& dt;
};

Row row(std::string_view variant, std::string_view scalar) {
  const auto& v = comparison();
  for (std::size_t i = 0; i < v.stats.size(); ++i)
    if (v.stats[i].variant == variant && v.stats[i].scalar == scalar)
      return {v.stats[i], v.detail[i]};
  throw std::runtime_error("no row " + std::string(variant) + " " + std::string(scalar));
}

/// Unit roundoff of a scalar by name; mp50's is multiplied by 1024 where Boost's cos, sin,
/// sqrt and acos enter (no documented bound; the allowance of tests/memo).
double unit(std::string_view scalar, bool boost_functions = true) {
  if (scalar == "float") return std::numeric_limits<float>::epsilon() / 2.0;
  if (scalar == "double") return std::numeric_limits<double>::epsilon() / 2;
  if (scalar == "long-double")
    return static_cast<double>(std::numeric_limits<long double>::epsilon() / 2);
  // The hexadecimal formats' per-operation truncation bound (16/15) 16^(1-D): every count
  // below bounds one operation's relative error, which truncation also meets.
  if (scalar == "hfp32") return 16.0 / 15 * std::ldexp(1.0, -20);
  if (scalar == "hfp64") return 16.0 / 15 * std::ldexp(1.0, -52);
  return static_cast<double>(std::numeric_limits<Mp>::epsilon() / 2) * (boost_functions ? 1024 : 1);
}

double rad(double arcsec) { return arcsec / 206264.80624709636; }

const char* const kScalars[] = {"float", "double", "long-double", "mp50", "hfp32", "hfp64"};
constexpr std::size_t kScalarCount = std::size(kScalars);
const char* const kPrecise[] = {"double", "long-double", "mp50"};

}  // namespace

TEST(VariantComparison, OneRowPerVariantAndScalarInRegistryOrder) {
  const auto& v = comparison();
  const auto entries = dpcheck::variants::registry().entries();
  ASSERT_EQ(v.stats.size(), entries.size() * kScalarCount);
  ASSERT_EQ(v.detail.size(), v.stats.size());
  for (std::size_t i = 0; i < v.stats.size(); ++i) {
    EXPECT_EQ(v.stats[i].variant, entries[i / kScalarCount].name);
    EXPECT_EQ(v.stats[i].scalar, kScalars[i % kScalarCount]);
    EXPECT_EQ(v.detail[i].variant, v.stats[i].variant);
    EXPECT_EQ(v.detail[i].scalar, v.stats[i].scalar);
    EXPECT_EQ(v.stats[i].samples, 200);
    EXPECT_TRUE(v.detail[i].lambda_ok) << v.detail[i].lambda_note;
  }
  EXPECT_NE(v.sampling.find("200 end-point pairs"), std::string::npos) << v.sampling;
}

TEST(VariantComparison, OnlyApproxDpHasCosinesAboveOneBeyondRounding) {
  for (const char* s : kScalars) {
    SCOPED_TRACE(s);
    // The stretch δ² = 4e-6 stands out of the 16u allowance except in hfp32, whose
    // truncation bound makes 16u = 1.7e-5: there the anomaly lies inside the allowance.
    if (std::string_view(s) != "hfp32")
      EXPECT_GT(row("approx_dp", s).dt.above_one_beyond_rounding, 0);
    else
      EXPECT_GT(16 * unit(s), kDelta * kDelta);
    EXPECT_EQ(row("exact_dp", s).dt.above_one_beyond_rounding, 0);
    if (std::string_view(s) == "hfp64") {
      // UNIT in DOUBLE is VV10D3 with DSQRT as coded, 34 fraction bits (RT-DSQRT): each unit
      // end point's length errs by up to 2^-30 (of a length below 1.01), beyond the 16u
      // rounding allowance, so the cosine exceeds 1 by up to twice that.
      EXPECT_GT(row("unitized_endpoints", s).dt.above_one_beyond_rounding, 0);
      EXPECT_LE(row("unitized_endpoints", s).dt.max_excess_over_one,
                2 * 1.01 * dpcheck::flight::kDsqrtRelativeError + 16 * unit(s));
    } else {
      EXPECT_EQ(row("unitized_endpoints", s).dt.above_one_beyond_rounding, 0);
    }
    EXPECT_EQ(row("cross_product", s).st.cosines_above_one, 0);  // its LOS value is a sine
    // The stretch δ²·(U1V1 + U2V2) is at most δ², plus rounding.
    EXPECT_LE(row("approx_dp", s).dt.max_excess_over_one, kDelta * kDelta + 16 * unit(s));
  }
  // In double and above no rounding reaches 1 from angles >= 1e-6 (1 − cos ρ >= 5e-13).
  for (const char* s : kPrecise) {
    EXPECT_EQ(row("exact_dp", s).st.cosines_above_one, 0) << s;
    EXPECT_EQ(row("unitized_endpoints", s).st.cosines_above_one, 0) << s;
  }
}

TEST(VariantComparison, ApproxDpCosinesAboveOneAsOftenAsTheGeometrySays) {
  // Above 1 when ρ̄ < δ·sqrt(2h) (first order), h = U1V1 + U2V2 ≈ 1 − U3², U3 uniform on
  // [−1, 1], ρ̄ log-uniform on [1e-6, 1e-1]: P = E[clamp(log10(δ·sqrt(2h)/1e-6)/5, 0, 1)].
  const int steps = 20000;
  double p = 0;
  for (int i = 0; i < steps; ++i) {
    const double z = (i + 0.5) / steps;
    const double rho_c = kDelta * std::sqrt(2 * (1 - z * z));
    p += std::clamp(std::log10(rho_c / kRhoMin) / 5, 0.0, 1.0) / steps;
  }
  const double n = 200, got = row("approx_dp", "double").st.cosines_above_one / n;
  EXPECT_NEAR(got, p, 5 * std::sqrt(p * (1 - p) / n));
}

TEST(VariantComparison, ErrorsWithinEachVariantsDerivedBound) {
  const double s = std::sqrt(1 + kDelta * kDelta);  // the small-angle matrix's stretch
  for (const char* sc : kPrecise) {
    SCOPED_TRACE(sc);
    // exact_dp: a rotation, so the only error is rounding of the cosine (<= 16u, see
    // accuracy.cpp), which acos turns into Δc/sin ρ̄ (first order: Δc << ρ̄² here).
    EXPECT_LE(rad(row("exact_dp", sc).st.max_err_arcsec), 16 * unit(sc) / std::sin(kRhoMin) * 1.01);
  }
  for (const char* sc : kScalars) {
    SCOPED_TRACE(sc);
    // unitized_endpoints: the small-angle matrix is a rotation times diag(s, s, 1); a map of
    // condition number s changes an angle ρ by at most 2·atan(s·tan(ρ/2)) − ρ ≈ (s − 1)·ρ.
    // Rounding adds 16u/sin ρ̄, which float cannot keep small near 1e-6: double and up only.
    // In hfp64 the end points' lengths carry DSQRT's 2^-30 (RT-DSQRT): the cosine errs by
    // e = 2 (1.01) 2^-30, which moves an angle near 0 by up to acos(1 - e) = 2 asin(sqrt(e/2)).
    const double dsqrt_angle =
        std::string_view(sc) == "hfp64"
            ? 2 * std::asin(std::sqrt(1.01 * dpcheck::flight::kDsqrtRelativeError))
            : 0.0;
    if (std::string_view(sc) != "float") {
      EXPECT_LE(rad(row("unitized_endpoints", sc).st.max_err_arcsec),
                (2 * std::atan(s * std::tan(kRhoMax / 2)) - kRhoMax) * 1.01 +
                    16 * unit(sc) / std::sin(kRhoMin) + dsqrt_angle);
    }
    // cross_product: |U'×V'| = |cof(Δ)(u×v)| and cof(Δ) = rotation · diag(s, s, s²), so the
    // sine is stretched by a factor in [s, s²]: error <= asin(s²·sin ρ) − ρ, largest at
    // ρ_max. Rounding: the cross product of nearly parallel vectors cancels, so its error is
    // absolute, a few u per component (inputs, products, differences, norm): <= 16u.
    EXPECT_LE(rad(row("cross_product", sc).st.max_err_arcsec),
              (std::asin(s * s * std::sin(kRhoMax)) - kRhoMax) * 1.01 + 16 * unit(sc));
  }
  // approx_dp: no angle is read as zero beyond 2·atan(δ/√2) (test_simulation.cpp), rounding
  // moves the reading by at most sqrt(2·16u); and angles near 1e-3 are read as zero.
  const double read_zero = 2 * std::atan(kDelta / std::sqrt(2.0));
  for (const char* sc : kPrecise) {
    const double e = rad(row("approx_dp", sc).st.max_err_arcsec);
    EXPECT_LE(e, read_zero + std::sqrt(32 * unit(sc))) << sc;
    EXPECT_GE(e, 0.25 * read_zero) << sc;
  }
}

TEST(VariantComparison, EndPointNormsDeviateOnlyThroughTheStretch) {
  const double stretch = std::sqrt(1 + kDelta * kDelta) - 1;
  for (const char* sc : kScalars) {
    SCOPED_TRACE(sc);
    // approx_dp and cross_product: |Δv| = sqrt(1 + δ²·(V1² + V2²)); 0.9·stretch is reached
    // by any end point within 18° of the x-y plane (a third of them).
    for (const char* v : {"approx_dp", "cross_product"}) {
      EXPECT_LE(row(v, sc).st.max_norm_deviation, stretch + 8 * unit(sc)) << v;
      EXPECT_GE(row(v, sc).st.max_norm_deviation, 0.9 * stretch) << v;
    }
    // exact_dp keeps lengths (inputs unit to their rounding); unitized_endpoints restores
    // them: a few roundings each.
    EXPECT_LE(row("exact_dp", sc).st.max_norm_deviation, 8 * unit(sc));
    // In hfp64 UNIT's DSQRT adds up to 2^-30 of a length below 1.01 (RT-DSQRT).
    EXPECT_LE(
        row("unitized_endpoints", sc).st.max_norm_deviation,
        8 * unit(sc) +
            (std::string_view(sc) == "hfp64" ? 1.01 * dpcheck::flight::kDsqrtRelativeError : 0.0));
  }
}

TEST(VariantComparison, LambdaShowsTheMemosDegradation) {
  // Both λ are within ~1e-10 of eq. (5) and eq. (4) in double (tests/memo windows).
  const double a = row("approx_dp", "double").st.lambda_deg_s;
  const double x = row("exact_dp", "double").st.lambda_deg_s;
  EXPECT_NEAR(a / x - 1, memo_test::sts1().degradation.value, 1e-8);
}

TEST(VariantComparison, WorstInputsAreExactAndTheirTruthCertified) {
  const auto& v = comparison();
  for (std::size_t i = 0; i < v.stats.size(); ++i) {
    SCOPED_TRACE(v.stats[i].variant + " " + v.stats[i].scalar);
    EXPECT_TRUE(v.detail[i].worst_truth_confirmed);
    EXPECT_GE(v.detail[i].worst_truth_certified_digits, 30);
    const std::string& w = v.stats[i].worst_input;
    if (v.stats[i].scalar == "float" || v.stats[i].scalar == "double") {
      const auto parsed = dpcheck::properties::parse_fields(w);
      ASSERT_TRUE(parsed.has_value()) << w;
      EXPECT_EQ(dpcheck::properties::to_fields(*parsed), w);
    }
  }
}

TEST(VariantComparison, WideWorstInputsCarryTheirFullMantissa) {
  // mp50: the hex text read by MPFR (base 0 reads C99 hex floats exactly) gives back δ as
  // mp50 holds it and a unit vector to mp50's precision, which no double text could.
  const std::string& w = row("exact_dp", "mp50").st.worst_input;
  auto number_after = [&](const std::string& key) {
    const auto at = w.find(key);
    EXPECT_NE(at, std::string::npos) << w;
    return w.substr(at + key.size(), w.find_first_of(" ,", at + key.size()) - at - key.size());
  };
  auto read = [](const std::string& text) {
    TruthReal x;
    char* end = nullptr;
    mpfr_strtofr(x.backend().data(), text.c_str(), &end, 0, MPFR_RNDN);
    EXPECT_EQ(*end, '\0') << text;
    return x;
  };
  EXPECT_EQ(read(number_after("delta=")),
            da::to_truth(dpcheck::variants::from_decimal<Mp>("0.002")));
  const std::string u = number_after(" u=");
  const auto first = w.find(" u=") + 3;
  const std::string list = w.substr(first, w.find(' ', first) - first);
  TruthReal n2 = 0;
  std::size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    const auto comma = list.find(',', pos);
    const TruthReal x = read(list.substr(pos, comma - pos));
    n2 += x * x;
    pos = comma + 1;
  }
  EXPECT_FALSE(u.empty());
  EXPECT_LT(abs(n2 - 1), TruthReal("1e-48"));
  // long double: strtold reads glibc's %La text back to the same bits.
  const std::string& l = row("exact_dp", "long-double").st.worst_input;
  const auto d_at = l.find("delta=") + 6;
  EXPECT_EQ(std::strtold(l.substr(d_at, l.find(' ', d_at) - d_at).c_str(), nullptr),
            dpcheck::variants::from_decimal<long double>("0.002"));
}

TEST(VariantComparison, TwoRunsAreIdentical) {
  const auto a = dv::compare_variants(accuracy_config());
  const auto& b = comparison();
  ASSERT_EQ(a.stats.size(), b.stats.size());
  for (std::size_t i = 0; i < a.stats.size(); ++i) {
    EXPECT_EQ(a.stats[i].max_err_ulps, b.stats[i].max_err_ulps);
    EXPECT_EQ(a.stats[i].rms_err_ulps, b.stats[i].rms_err_ulps);
    EXPECT_EQ(a.stats[i].max_err_arcsec, b.stats[i].max_err_arcsec);
    EXPECT_EQ(a.stats[i].rms_err_arcsec, b.stats[i].rms_err_arcsec);
    EXPECT_EQ(a.stats[i].worst_input, b.stats[i].worst_input);
    EXPECT_EQ(a.stats[i].max_norm_deviation, b.stats[i].max_norm_deviation);
    EXPECT_EQ(a.stats[i].lambda_deg_s, b.stats[i].lambda_deg_s);
    EXPECT_EQ(a.stats[i].cosines_above_one, b.stats[i].cosines_above_one);
  }
  EXPECT_EQ(a.sampling, b.sampling);
}
