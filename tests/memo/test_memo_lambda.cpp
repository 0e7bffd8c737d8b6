// λ measured from each variant's own accept decision (properties::measure_lambda), in each
// scalar type, against the oracle's eq. (5) (approx_dp) or eq. (4) (the memo's fixes),
// within windows derived from the rounding of the decision (tests/memo/lambda_window.hpp).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>

#include "properties/lambda_window.hpp"
#include "properties/sensitivity.hpp"
#include "tests/memo/sts1_point.hpp"
#include "variants/registry.hpp"

namespace dp = dpcheck::properties;
namespace dv = dpcheck::variants;
using dp::Mp;
using dp::Window;

namespace {

template <class T>
std::string scalar_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, long double>) return "long_double";
  return "Mp";
}

struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return scalar_name<T>();
  }
};

Mp deg_s_to_rad(const Mp& deg_s, const Mp& interval) {
  return deg_s * interval * boost::math::constants::pi<Mp>() / 180;
}

const dv::Entry& variant(std::string_view name) {
  const dv::Entry* e = dv::registry().find(name);
  if (e == nullptr) throw std::runtime_error("variant not registered: " + std::string(name));
  return *e;
}

/// The derived window for variant name in scalar T at δ = sign·0.002 (properties/lambda_window).
template <class T>
Window window_for(std::string_view name, char sign) {
  const std::string delta = (sign == '-' ? "-" : "") + memo_test::kDelta;
  const auto w = dp::window_for<T>(dpcheck::variants::registry().design_of(name), delta,
                                   memo_test::sts1(sign), memo_test::kInterval);
  if (!w) throw std::runtime_error("no derived window for " + std::string(name));
  return *w;
}

/// Measures variant name in T at δ = sign·0.002, scanning the whole derived window (and
/// as far again beyond it) for a non-monotone decision.
template <class T>
dp::LambdaMeasurement measure(std::string_view name, char sign, const Window& w) {
  dp::ScanOptions scan;
  scan.coarse_rel_halfwidth = 2 * static_cast<double>(w.rel_halfwidth());
  scan.coarse_points = 400;
  scan.fine_steps = 32;
  const std::string delta = (sign == '-' ? "-" : "") + memo_test::kDelta;
  return dp::measure_lambda<T>(variant(name), delta, memo_test::sts1(sign).tol12.decimal,
                               memo_test::kInterval, scan);
}

std::string sci(const Mp& x, int digits) { return x.str(digits, std::ios_base::scientific); }

}  // namespace

template <class T>
class MemoLambda : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double, Mp>;
TYPED_TEST_SUITE(MemoLambda, Scalars, ScalarNames);

TYPED_TEST(MemoLambda, EachVariantKeepsItsExactArithmeticBoundary) {
  using T = TypeParam;
  const Mp interval(memo_test::kInterval);
  const Mp lambda_ideal(memo_test::sts1().lambda_ideal_deg_s.decimal);
  std::cout
      << "MEMO-RESULT | variant | scalar | sign of delta | lambda deg/s | rel. error vs "
         "exact-arithmetic boundary | derived tolerance | monotone | lambda/lambda_ideal - 1\n";
  for (const char* name : {"approx_dp", "exact_dp", "unitized_endpoints", "cross_product"}) {
    for (const char sign : {'+', '-'}) {
      SCOPED_TRACE(std::string(name) + " " + scalar_name<T>() + " delta " + sign);
      const Window w = window_for<T>(name, sign);
      const auto m = measure<T>(name, sign, w);
      ASSERT_TRUE(m.ok) << m.note;
      // The measured boundary and every decision the scan saw lie inside the derived
      // window: nothing accepted above w.hi, nothing rejected below w.lo.
      EXPECT_TRUE(w.contains(m.theta_star)) << "theta* " << sci(m.theta_star, 12) << " outside ["
                                            << sci(w.lo, 12) << ", " << sci(w.hi, 12) << "]";
      EXPECT_LE(m.highest_accept, w.hi) << "accepted above the window";
      EXPECT_GE(m.lowest_reject, w.lo) << "rejected below the window";

      const Mp target = dp::rad_over_interval_to_deg_s(w.centre, interval);
      const Mp rel_err = m.lambda_deg_s / target - 1;
      const Mp mixed = (m.highest_accept - m.lowest_reject) / w.centre;
      std::cout << "MEMO-RESULT | " << name << " | " << scalar_name<T>() << " | " << sign << " | "
                << m.lambda_deg_s.str(17) << " | " << sci(rel_err, 3) << " | "
                << sci(w.rel_halfwidth(), 3) << " | "
                << (m.monotone() ? "yes" : "no, mixed over " + sci(mixed, 2) + " rel") << " | "
                << sci(m.lambda_deg_s / lambda_ideal - 1, 6) << "\n";
      this->RecordProperty(std::string("lambda_") + name + "_" + scalar_name<T>() + sign,
                           m.lambda_deg_s.str(20));

      if (std::string_view(name) == "approx_dp") {
        // The memo's anomaly seen in the variant's own behaviour: its window does not
        // reach λ_ideal's, so a variant that kept λ_ideal would fail the check above.
        EXPECT_GT(w.lo, window_for<T>("exact_dp", sign).hi);
      }
      if (std::string_view(name) == "cross_product") {
        // Finding: with the small-angle matrix |U×V| = (1 + δ²)·sin θ, so the cross-product
        // test is not exactly λ_ideal but λ_ideal·(1 − ~δ²): 4.0e-6 relative below it,
        // i.e. slightly stricter (safe side), outside every scalar's rounding window.
        EXPECT_LT(w.hi, deg_s_to_rad(lambda_ideal, interval));
        EXPECT_LT(m.lambda_deg_s, lambda_ideal);
      }
    }
  }
}

TYPED_TEST(MemoLambda, DegradationMeasuredFromVariantBehaviour) {
  using T = TypeParam;
  const auto& a = memo_test::sts1();
  const Mp degradation(a.degradation.decimal);
  for (const char sign : {'+', '-'}) {
    SCOPED_TRACE(scalar_name<T>() + " delta " + sign);
    const Window wa = window_for<T>("approx_dp", sign);
    const Window we = window_for<T>("exact_dp", sign);
    const auto ma = measure<T>("approx_dp", sign, wa);
    const auto me = measure<T>("exact_dp", sign, we);
    ASSERT_TRUE(ma.ok && me.ok) << ma.note << me.note;
    const Mp measured = ma.theta_star / me.theta_star - 1;
    // Both boundaries lie in their windows, so the ratio lies between the windows'
    // extreme ratios; the oracle's degradation (certified) must be inside the same range.
    const Mp lo = wa.lo / we.hi - 1, hi = wa.hi / we.lo - 1;
    EXPECT_TRUE(lo <= measured && measured <= hi) << "measured " << measured.str(12) << " outside ["
                                                  << lo.str(12) << ", " << hi.str(12) << "]";
    const Mp tol = std::max(hi - degradation, degradation - lo);
    EXPECT_LE(abs(measured - degradation), tol);
    std::cout << "MEMO-DEGRADATION | " << scalar_name<T>() << " | " << sign << " | "
              << (measured * 100).str(12) << "% | oracle " << (degradation * 100).str(12)
              << "% | tol " << sci(tol * 100, 3) << " %-points\n";
    this->RecordProperty(std::string("degradation_") + scalar_name<T>() + sign, measured.str(20));
  }
}

TEST(MeasureLambda, ReportsABrokenBracket) {
  // TOL12 = 1.5 cannot be met even by parallel end points (U·V = 1 + δ²), and its
  // sin_tol is NaN, which no comparison accepts: nothing is accepted at θ = 0.
  for (const char* name : {"approx_dp", "cross_product"}) {
    const auto m =
        dp::measure_lambda<double>(variant(name), memo_test::kDelta, "1.5", memo_test::kInterval);
    EXPECT_FALSE(m.ok) << name;
    EXPECT_FALSE(m.note.empty()) << name;
  }
}
