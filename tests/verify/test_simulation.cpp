// The shared inputs of the verify analyses (δ grids, the pair sampler) and Figure 2's
// simulation: its pairs follow the stated distribution and its results obey the bounds the
// memo's construction implies.
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>

#include "analysis/pair_sampler.hpp"
#include "oracle/memo_equations.hpp"
#include "verify/simulation.hpp"

namespace dv = dpcheck::verify;
namespace da = dpcheck::analysis;
using da::MpVec;
using da::TruthReal;
using dv::Mp;

namespace {

/// Unit roundoff of mp50.
const Mp kUnitRoundoffMp = std::numeric_limits<Mp>::epsilon() / 2;

Mp dot(const MpVec& a, const MpVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

dv::Config simulation_config() {
  dv::Config c = dv::default_config();
  c.delta_points = 5;
  c.simulation_pairs = 300;
  return c;
}

}  // namespace

TEST(DeltaGrid, LinearRunsFromZeroToTheConfiguredTextInEqualSteps) {
  const auto g = dv::linear_delta_grid("0.002", 21);
  ASSERT_EQ(g.size(), 21u);
  EXPECT_EQ(g.front(), "0");
  EXPECT_EQ(g.back(), "0.002");
  for (int k = 0; k < 21; ++k)
    // 0.002·k/20 = k·1e-4 is a short decimal: the 15-digit text is that decimal exactly.
    EXPECT_EQ(Mp(g[k]), Mp(std::to_string(k) + "e-4")) << g[k];
}

TEST(DeltaGrid, LogSpansTheStatedDecadesInEqualRatios) {
  const auto g = dv::log_delta_grid("0.002", 7);
  ASSERT_EQ(g.size(), 7u);
  EXPECT_EQ(g.back(), "0.002");
  // Each text has 15 significant digits, so each ratio is exact to about 1e-14.
  const Mp ratio = pow(Mp(10), Mp(dv::kLogDecades) / 6);
  for (int k = 0; k + 1 < 7; ++k)
    EXPECT_LT(abs(Mp(g[k + 1]) / Mp(g[k]) / ratio - 1), Mp("1e-14")) << g[k] << " " << g[k + 1];
  EXPECT_LT(abs(Mp(g.front()) / Mp("2e-6") - 1), Mp("1e-14"));
}

TEST(DeltaGrid, RejectsFewerThanTwoPoints) {
  EXPECT_THROW(dv::linear_delta_grid("0.002", 1), std::invalid_argument);
  EXPECT_THROW(dv::log_delta_grid("0.002", 1), std::invalid_argument);
}

TEST(PairSampler, SameSeedSameNumbersOtherSeedOtherNumbers) {
  da::PairSampler a(42), b(42), c(43);
  for (int i = 0; i < 50; ++i) {
    const MpVec x = a.unit_vector(), y = b.unit_vector(), z = c.unit_vector();
    EXPECT_EQ(x, y);
    EXPECT_NE(x, z);
  }
  EXPECT_NE(da::analysis_seed(1, "figure-2-simulation"),
            da::analysis_seed(1, "variant-comparison"));
  EXPECT_EQ(da::analysis_seed(7, "x"), da::analysis_seed(7, "x"));
}

TEST(PairSampler, DirectionsAreUnitPerpendicularAndTurnedByTheAngle) {
  da::PairSampler s(19791001);
  for (int i = 0; i < 200; ++i) {
    const MpVec u = s.unit_vector();
    const MpVec w = s.perpendicular(u);
    // Normalising is a 3-term dot, a sqrt and a division: a few units of mp50 roundoff;
    // Boost's sqrt is allowed 1024 (no documented bound), as in tests/memo.
    EXPECT_LT(abs(dot(u, u) - 1), 2048 * kUnitRoundoffMp);
    EXPECT_LT(abs(dot(w, w) - 1), 2048 * kUnitRoundoffMp);
    EXPECT_LT(abs(dot(u, w)), 2048 * kUnitRoundoffMp);
    const Mp rho = Mp("1e-3") * (i + 1);
    const MpVec v = da::PairSampler::turned(u, w, rho);
    const dpcheck::oracle::RVec3<TruthReal> a{da::to_truth(u[0]), da::to_truth(u[1]),
                                              da::to_truth(u[2])};
    const dpcheck::oracle::RVec3<TruthReal> b{da::to_truth(v[0]), da::to_truth(v[1]),
                                              da::to_truth(v[2])};
    // The angle is set by the components to their rounding: absolute ~1e-47 here.
    EXPECT_LT(abs(da::true_angle(a, b) - da::to_truth(rho)), TruthReal("1e-45"));
  }
}

TEST(PairSampler, UnitVectorsAreUniformOnTheSphere) {
  // For a uniform direction each coordinate is uniform on [−1, 1]: mean 0, variance 1/3,
  // and the fraction with z > 1/2 is 1/4. Bounds at 5 standard errors of n = 4000 draws
  // (fixed seed, so deterministic; a biased sampler misses them by far more).
  da::PairSampler s(7);
  const int n = 4000;
  double sum_z = 0, sum_x2 = 0;
  int above = 0;
  for (int i = 0; i < n; ++i) {
    const auto u = da::to_double(s.unit_vector());
    sum_z += u[2];
    sum_x2 += u[0] * u[0];
    above += u[2] > 0.5;
  }
  EXPECT_LT(std::abs(sum_z / n), 5 * std::sqrt(1.0 / 3 / n));
  EXPECT_LT(std::abs(sum_x2 / n - 1.0 / 3), 5 * std::sqrt(4.0 / 45 / n));  // var of x² is 4/45
  EXPECT_LT(std::abs(static_cast<double>(above) / n - 0.25), 5 * std::sqrt(0.25 * 0.75 / n));
}

TEST(PairSampler, ToTruthIsExact) {
  // 1/3 in mp50 is m/2^k with m odd and 3m = 2^k ± 1, so 3·x − 1 is exactly ±2^-k. A
  // conversion through max_digits10 decimal digits would leave a remainder that is not a
  // power of two.
  const Mp third = Mp(1) / 3;
  const TruthReal r = abs(3 * da::to_truth(third) - 1);
  ASSERT_NE(r, 0);
  int e = 0;
  EXPECT_EQ(frexp(r, &e), TruthReal(0.5));
  EXPECT_EQ(da::to_truth(Mp(-0.75)), TruthReal(-0.75));
  EXPECT_EQ(da::to_truth(Mp(0)), TruthReal(0));
}

TEST(Simulation, PairsFollowTheDefinition) {
  const dv::Config c = simulation_config();
  const Mp rho_ref = dv::simulation_rho_ref(c);
  // ρ_ref = λ_ideal · interval: 0.041 deg/s · 3.2 s in rad.
  EXPECT_LT(abs(rho_ref / (Mp("0.041") * Mp("3.2") * boost::math::constants::pi<Mp>() / 180) - 1),
            Mp("1e-40"));
  const auto pairs = dv::simulation_pairs(c, rho_ref);
  ASSERT_EQ(static_cast<int>(pairs.size()), c.simulation_pairs);
  double sum = 0;
  for (const auto& p : pairs) {
    EXPECT_GE(p.true_angle_rad, 0);
    // Rounding U and V to double moves the angle by ~1e-16: ρ̄ stays within [0, ρ_ref].
    EXPECT_LE(p.true_angle_rad, static_cast<double>(rho_ref) * (1 + 1e-12));
    sum += p.true_angle_rad;
  }
  // Uniform on [0, ρ_ref]: mean ρ_ref/2, standard error ρ_ref/sqrt(12 n); 5 of them.
  const double n = c.simulation_pairs, r = static_cast<double>(rho_ref);
  EXPECT_LT(std::abs(sum / n - r / 2), 5 * r / std::sqrt(12 * n));
}

TEST(Simulation, IsDeterministic) {
  const dv::Config c = simulation_config();
  const auto grid = dv::log_delta_grid(c.delta_max_rad, c.delta_points);
  const auto a = dv::simulate_los_error(c, grid);
  const auto b = dv::simulate_los_error(c, grid);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].mean_error_rad, b[k].mean_error_rad);
    EXPECT_EQ(a[k].max_error_rad, b[k].max_error_rad);
    EXPECT_EQ(a[k].cosines_above_one, b[k].cosines_above_one);
  }
  dv::Config other = c;
  other.seed += 1;
  EXPECT_NE(dv::simulate_los_error(other, grid).back().mean_error_rad, a.back().mean_error_rad);
}

TEST(Simulation, ErrorsStayWithinTheLargestErrorTheGeometryAllows) {
  const dv::Config c = simulation_config();
  const auto grid = dv::log_delta_grid(c.delta_max_rad, c.delta_points);
  const auto sim = dv::simulate_los_error(c, grid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    SCOPED_TRACE("delta " + grid[k]);
    const TruthReal d(grid[k]);
    const double eq3 = static_cast<double>(dpcheck::oracle::eq::eq3(d));
    // The computed cosine is cos ρ̄ + δ²(U1V1 + U2V2) = (1 + δ²) cos ρ̄ − δ² U3V3. It is
    // largest for a given ρ̄ when U3V3 = −sin²(ρ̄/2) (U, V mirrored across the x-y plane),
    // reaching 1 at tan(ρ̄/2) = δ/√2; above 1 the angle reads 0 and the error is ρ̄. So no
    // error exceeds 2·atan(δ/√2) in exact arithmetic. In double the cosine carries a few
    // ulps (< 8u) of rounding, which acos can turn into at most sqrt(2·8u) of angle.
    const double bound = static_cast<double>(2 * atan(d / sqrt(TruthReal(2)))) +
                         std::sqrt(16 * std::numeric_limits<double>::epsilon() / 2);
    EXPECT_LE(sim[k].max_error_rad, bound);
    EXPECT_LE(sim[k].mean_error_rad, eq3);  // the memo's maximum bounds the mean
    EXPECT_GT(sim[k].mean_error_rad, 0);
    EXPECT_EQ(sim[k].pairs, c.simulation_pairs);
  }
  EXPECT_GT(sim.back().fraction_above_one, sim.front().fraction_above_one);
}

TEST(Simulation, FractionOfCosinesAboveOneMatchesTheGeometry) {
  // A pair reads above 1 when ρ̄²/2 < δ²·h (first order), h = U1V1 + U2V2 ≈ 1 − U3², so
  // P(above | U3 = z) = min(1, δ·sqrt(2(1 − z²))/ρ_ref) with z uniform on [−1, 1]. At
  // δ = 0.002 that is integrated below; the simulation must match to 5 binomial errors.
  dv::Config c = dv::default_config();
  const auto sim = dv::simulate_los_error(c, {"0.002"}).front();
  const double rho_ref = static_cast<double>(dv::simulation_rho_ref(c));
  const int steps = 20000;
  double expected = 0;
  for (int i = 0; i < steps; ++i) {
    const double z = (i + 0.5) / steps;  // symmetric in z: integrate over [0, 1]
    expected += std::min(1.0, 0.002 * std::sqrt(2 * (1 - z * z)) / rho_ref) / steps;
  }
  const double n = sim.pairs;
  EXPECT_NEAR(sim.fraction_above_one, expected, 5 * std::sqrt(expected * (1 - expected) / n));
}

TEST(Simulation, DefinitionStatesItsParameters) {
  const dv::Config c = simulation_config();
  const std::string d = dpcheck::narrative::simulation_definition(
      dv::simulation_setup(c), static_cast<double>(dv::simulation_rho_ref(c)));
  EXPECT_NE(d.find("300 star pairs"), std::string::npos) << d;
  EXPECT_NE(d.find("uniform on the unit sphere"), std::string::npos);
  EXPECT_NE(d.find("read as ρ = 0"), std::string::npos);
  EXPECT_NE(d.find(std::to_string(da::analysis_seed(c.seed, "figure-2-simulation"))),
            std::string::npos);
}
