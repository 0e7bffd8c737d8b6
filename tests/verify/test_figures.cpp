// Figures 1-3 as generated from the variants: shape, monotonicity, and agreement with the
// oracle within tolerances derived from the rounding of the measurement.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <limits>

#include "analysis/pair_sampler.hpp"
#include "oracle/memo_equations.hpp"
#include "properties/lambda_window.hpp"
#include "tests/memo/sts1_point.hpp"
#include "variants/registry.hpp"
#include "verify/figures.hpp"

namespace dv = dpcheck::verify;
namespace da = dpcheck::analysis;
using da::TruthReal;
using dv::Mp;

namespace {

/// Unit roundoff of mp50.
const TruthReal kUMp = da::to_truth(std::numeric_limits<Mp>::epsilon() / 2);
/// One unit in the last of the oracle's certified digits, relative.
const TruthReal kOracleRel = pow(TruthReal(10), 1 - dv::kOracleDigits);

dv::Config figures_config() {
  dv::Config c = dv::default_config();
  c.delta_points = 5;
  c.simulation_pairs = 200;
  return c;
}

const dpcheck::variants::Entry& variant(std::string_view name) {
  const auto* e = dpcheck::variants::registry().find(name);
  if (e == nullptr) throw std::runtime_error("not registered: " + std::string(name));
  return *e;
}

/// Each figure of the small configuration, computed once per test process (and only by
/// the tests that look at it: ctest runs every test in its own process).
struct Lazy {
  const dv::Figure1Result& figure1() const {
    static const auto r = dv::figure1(figures_config());
    return r;
  }
  const dv::Figure2Result& figure2() const {
    static const auto r = dv::figure2(figures_config());
    return r;
  }
  const dv::Figure3Result& figure3() const {
    static const auto r = dv::figure3(figures_config());
    return r;
  }
};
Lazy extras() { return {}; }

void expect_increasing(const dpcheck::reports::Series& s) {
  for (std::size_t k = 1; k < s.points.size(); ++k)
    EXPECT_GT(s.points[k].second, s.points[k - 1].second) << s.label << " at point " << k;
}

}  // namespace

TEST(Figure1, HasFourSeriesOverTheLogGrid) {
  const auto& f = extras().figure1().figure;
  EXPECT_EQ(f.id, "figure-1");
  EXPECT_TRUE(f.log_x && f.log_y);
  ASSERT_EQ(f.series.size(), 4u);
  for (const auto& s : f.series) {
    ASSERT_EQ(s.points.size(), 5u) << s.label;
    EXPECT_DOUBLE_EQ(s.points.back().first, 0.002);
    for (const auto& [x, y] : s.points) EXPECT_GT(y, 0) << s.label;  // log axes
    expect_increasing(s);
  }
  EXPECT_NE(f.caption.find("F-1"), std::string::npos);
}

TEST(Figure1, MeasuredDirectionErrorAtV3ZeroIsEquationOne) {
  for (const auto& p : extras().figure1().points) {
    SCOPED_TRACE("delta " + p.delta_decimal);
    // approx_dp's alignment vector for V = (1, 0, 0): r = (1, δ, 0) is exact, then r·r, a
    // sqrt and two divisions, each within 1 mp50 rounding (Boost's sqrt allowed 1024 as in
    // tests/memo): the direction is off by at most (1024 + 8)·u absolute; δ's own rounding
    // into mp50 turns it by at most u·δ. Relative to ε that is (1024 + 8)·u/ε, plus the
    // oracle's last certified digit.
    const TruthReal tol = (1024 + 8) * kUMp / TruthReal(p.eq1_rad) + kOracleRel;
    EXPECT_LE(std::abs(p.rel_dev_v3_zero), static_cast<double>(tol));
  }
}

TEST(Figure1, MeasuredWorstElevationIsTheOraclesSphereMaximum) {
  const double quarter_pi = boost::math::constants::pi<double>() / 4;
  for (const auto& p : extras().figure1().points) {
    SCOPED_TRACE("delta " + p.delta_decimal);
    // Each evaluation carries the alignment vector's rounding, ≤ (1024 + 16)·u absolute with
    // v's two nonzero inputs; the search keeps the largest evaluated value, so it can exceed
    // the true maximum by that noise and fall short by the quadratic loss over the final
    // bracket (2^-80 rad: ~ε·2^-160, far below) plus noise-driven missteps of the same size.
    const TruthReal tol = 4 * (1024 + 16) * kUMp / TruthReal(p.sphere_max_rad) + kOracleRel;
    EXPECT_LE(std::abs(p.rel_dev_sphere), static_cast<double>(tol));
    // The maximum lies at h = V1² + V2² = 1/2 + O(δ²) (oracle/memo_equations.hpp).
    EXPECT_NEAR(p.measured_elevation_rad, quarter_pi, 1e-3);
  }
}

TEST(Figure1, FindingF1SphereMaximumIsThreeOverFourDeltaTimesEquationOne) {
  // ε(V3 = 0) = δ − atan δ ≈ δ³/3 and the sphere maximum ≈ δ²/4: their ratio is 3/(4δ)
  // up to relative O(δ²) (4e-6 at δ = 0.002).
  const auto& p = extras().figure1().points.back();
  EXPECT_NEAR(p.sphere_max_rad / p.eq1_rad * 4 * p.delta_rad / 3, 1.0, 1e-4);
  EXPECT_GT(p.sphere_max_rad / p.eq1_rad, 100);
}

TEST(Figure2, HasEquationThreeMeasuredAndSimulatedSeries) {
  const auto& f = extras().figure2().figure;
  EXPECT_EQ(f.id, "figure-2");
  EXPECT_TRUE(f.log_x && f.log_y);
  ASSERT_EQ(f.series.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& s = f.series[i];
    ASSERT_EQ(s.points.size(), 5u) << s.label;
    for (const auto& [x, y] : s.points) EXPECT_GT(y, 0) << s.label;
    expect_increasing(s);
  }
  EXPECT_NE(f.caption.find("uniform on the unit sphere"), std::string::npos);
  EXPECT_NE(f.caption.find("200 star pairs"), std::string::npos);
}

TEST(Figure2, InTheFlightFormatTheBoundaryLiesWithinTheTruncationBudgetOfEquationThree) {
  const auto& f = extras().figure2().figure;
  EXPECT_NE(f.series.back().label.find("(AP-101 hfp32)"), std::string::npos);
  // approx_dp's computed cosine at the boundary is (1 + δ²) cos ρ̄ with at most
  // k = hfp_cosine_budget(dpcheck::variants::Design::approx_dp) units U = 16^-6 of truncation (its
  // derivation counts the dot, c, s and the guard-digit subtraction, plus TOL12's unit, which only
  // widens it). The boundary, where the computed value reaches 1, therefore lies between acos((1 +
  // kU)/(1 + δ²)) and acos((1 − kU)/(1 + δ²)); where the lower end is not real (kU > δ²) a boundary
  // of 0, no point drawn, is allowed.
  const double kU = dpcheck::properties::hfp_cosine_budget(dpcheck::variants::Design::approx_dp) *
                    std::pow(16.0, -6);
  int drawn = 0;
  for (const auto& p : extras().figure2().points) {
    SCOPED_TRACE("delta " + p.delta_decimal);
    const long double d2 = static_cast<long double>(p.delta_rad) * p.delta_rad;
    const long double hi = std::acos((1 - kU) / (1 + d2));
    const long double lo = (1 + kU) / (1 + d2) < 1 ? std::acos((1 + kU) / (1 + d2)) : 0.0L;
    EXPECT_LE(p.measured_hfp32_rad, hi);
    EXPECT_GE(p.measured_hfp32_rad, lo);
    drawn += p.measured_hfp32_rad > 0;
  }
  EXPECT_EQ(f.series.back().points.size(), static_cast<std::size_t>(drawn));
  EXPECT_GT(drawn, 0);
}

TEST(Figure2, MeasuredLargestAngleReadAsZeroIsEquationThree) {
  for (const auto& p : extras().figure2().points) {
    SCOPED_TRACE("delta " + p.delta_decimal);
    // The computed cosine 1·V1' + δ·V2' carries a few mp50 roundings plus Boost's cos and
    // sin of ρ̄ (allowed 1024 ulp each, as in tests/memo): |Δc| ≤ 2100·u. The boundary
    // cos ρ̄ = 1/(1 + δ²) then moves by Δc/sin ρ̄, relative Δc/(ρ̄ sin ρ̄).
    const TruthReal rho(p.eq3_rad);
    const TruthReal tol = 2100 * kUMp / (rho * sin(rho)) + kOracleRel;
    EXPECT_LE(std::abs(p.rel_dev), static_cast<double>(tol));
  }
  EXPECT_LT(extras().figure2().max_abs_rel_dev, 1e-30);
}

TEST(Figure2, MirroredEndPointsExceedEquationThreeByTheClosedForm) {
  // U, V mirrored across the x-y plane read as zero up to tan(ρ̄/2) = δ/√2 (derivation in
  // test_simulation.cpp): 2·atan(δ/√2) = eq. (3)·(1 + δ²/4 + O(δ⁴)). The variant's
  // measured excess must match the closed form to the measurement's resolution.
  for (const auto& p : extras().figure2().points) {
    SCOPED_TRACE("delta " + p.delta_decimal);
    const TruthReal d(p.delta_decimal);
    const TruthReal expected = 2 * atan(d / sqrt(TruthReal(2))) / dpcheck::oracle::eq::eq3(d) - 1;
    const TruthReal rho(p.eq3_rad);
    const TruthReal resolution = 2 * 2100 * kUMp / (rho * sin(rho));
    EXPECT_LE(abs(TruthReal(p.straddle_excess_rel) - expected),
              resolution + abs(expected) * std::numeric_limits<double>::epsilon());
    EXPECT_GT(p.straddle_excess_rel, 0);
  }
}

TEST(Figure2, SimulatedMeanStaysBelowTheMaximum) {
  const auto& r = extras().figure2();
  ASSERT_EQ(r.simulation.size(), r.points.size());
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    EXPECT_LE(r.simulation[k].mean_error_rad, r.points[k].eq3_rad);
    EXPECT_EQ(r.simulation[k].delta_decimal, r.points[k].delta_decimal);
  }
}

TEST(Figure3, OneCurvePerCaseAndVariantOfItsTest) {
  const auto& r = extras().figure3();
  const auto& f = r.figure;
  EXPECT_EQ(f.id, "figure-3");
  EXPECT_FALSE(f.log_x || f.log_y);
  // Default cases: two inner-product cases × the three cosine-test variants, one
  // cross-product case × the one sine-test variant; and the first case's three variants
  // again in the AP-101's short format (drawn, not compared).
  ASSERT_EQ(f.series.size(), 10u);
  int flight = 0;
  for (const auto& s : f.series) flight += s.label.find("(AP-101 hfp32)") != std::string::npos;
  EXPECT_EQ(flight, 3);
  ASSERT_EQ(r.curves.size(), 7u);
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const auto& c = r.curves[i];
    const auto& s = f.series[i];
    ASSERT_EQ(s.points.size(), 5u);
    EXPECT_EQ(s.points.front().first, 0.0);
    // The marker tells the variants apart, colour and line the cases.
    EXPECT_EQ(s.marker == f.series[0].marker, c.variant == "approx_dp") << s.label;
    EXPECT_EQ(s.hue == f.series[0].hue && s.dash == f.series[0].dash,
              c.case_name == r.curves[0].case_name)
        << s.label;
    EXPECT_EQ(s.label.find("(assumption)") != std::string::npos, c.assumption) << s.label;
    EXPECT_EQ(c.test == "cross_product", c.variant == "cross_product");
    for (const auto& p : c.points) EXPECT_TRUE(p.monotone) << c.variant << " " << p.delta_decimal;
    if (c.variant == "approx_dp") expect_increasing(s);
  }
}

TEST(Figure3, MeasuredSensitivityIsTheOraclesWithinTheRoundingWindow) {
  // properties/lambda_window.hpp: the exact boundary widened by the rounding budget of each
  // variant's decision in double (derived for |δ| <= 0.01; the grid stops at 0.002).
  const dv::Config c = figures_config();
  for (const auto& curve : extras().figure3().curves) {
    const auto tc = std::find_if(c.tol_cases.begin(), c.tol_cases.end(),
                                 [&](const auto& t) { return t.name == curve.case_name; });
    ASSERT_NE(tc, c.tol_cases.end());
    for (const auto& p : curve.points) {
      SCOPED_TRACE(curve.case_name + " " + curve.variant + " delta " + p.delta_decimal);
      const auto a = dv::memo_at(p.delta_decimal, *tc, c.interval_s);
      const auto w = dpcheck::properties::window_for<double>(
          dpcheck::variants::registry().design_of(curve.variant), p.delta_decimal, a, c.interval_s);
      ASSERT_TRUE(w.has_value());
      // rel_dev is against the same oracle value the window is centred on.
      EXPECT_LE(std::abs(p.rel_dev), static_cast<double>(w->rel_halfwidth()) * (1 + 1e-6));
    }
  }
}

TEST(Figure3, ApproxDpAtTheLargestDeltaIsTheMemosDegradedSensitivity) {
  // The reference curve's end point is eq. (5) at δ = 0.002: the memo's 0.065 deg/s.
  const auto& c = extras().figure3().curves.front();
  ASSERT_EQ(c.variant, "approx_dp");
  EXPECT_NEAR(c.points.back().measured_deg_s, memo_test::sts1().lambda_approx_deg_s.value,
              1e-9 * memo_test::sts1().lambda_approx_deg_s.value);
  EXPECT_LT(extras().figure3().max_abs_rel_dev_eq5, 1e-8);
}

TEST(Figures, TwoRunsAreIdentical) {
  const dv::Config c = figures_config();
  const auto a = dv::make_figures(c);
  const auto b = dv::make_figures(c);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].caption, b[i].caption);
    ASSERT_EQ(a[i].series.size(), b[i].series.size());
    for (std::size_t j = 0; j < a[i].series.size(); ++j) {
      EXPECT_EQ(a[i].series[j].label, b[i].series[j].label);
      EXPECT_EQ(a[i].series[j].points, b[i].series[j].points);  // bitwise doubles
    }
  }
}

TEST(Figures, ExtrasAtTheRequirementsDelta) {
  dv::FigureExtras x;
  const auto figures = dv::make_figures(figures_config(), &x);
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].id, "figure-1");
  EXPECT_EQ(figures[1].id, "figure-2");
  EXPECT_EQ(figures[2].id, "figure-3");
  EXPECT_EQ(x.figure2.figure.caption, figures[1].caption);
  EXPECT_EQ(x.simulation_at_delta.delta_decimal, "0.002");
  EXPECT_GT(x.simulation_at_delta.fraction_above_one, 0);
  // δ²/4 to first order (see MirroredEndPointsExceedEquationThreeByTheClosedForm).
  EXPECT_NEAR(x.eq3_at_delta.straddle_excess_rel / (0.002 * 0.002 / 4), 1.0, 1e-4);
  EXPECT_NEAR(x.eq3_at_delta.plane_rad, memo_test::sts1().eps_los_max_rad.value,
              1e-15 * x.eq3_at_delta.plane_rad);
}

TEST(Measurements, ExactDpHasNoDirectionErrorAndNoZeroReading) {
  // The exact rotation's alignment vector is the oracle's up to mp50 rounding (cos δ and
  // sin δ from Boost, allowed 1024 ulp each).
  const auto& e = variant("exact_dp");
  EXPECT_LT(dpcheck::analysis::alignment_error(e, "0.002", {Mp(1), Mp(0), Mp(0)}), 4096 * kUMp);
  // Without the stretch only rounding reads an angle as zero: below sqrt(2·(few u)).
  EXPECT_LT(dpcheck::analysis::largest_angle_read_as_zero(
                e, "0.002", dpcheck::analysis::LosGeometry::memo_plane),
            Mp("1e-23"));
  EXPECT_THROW(dpcheck::analysis::largest_angle_read_as_zero(
                   variant("cross_product"), "0.002", dpcheck::analysis::LosGeometry::memo_plane),
               std::invalid_argument);
}
