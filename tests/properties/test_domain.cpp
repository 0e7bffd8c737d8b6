// The operating domain (properties/domain.hpp) in the driver: cases and substituted limits
// outside it are checked and reported as information, never as a failure; inside it a
// broken accept rule still fails. A guard U.V > 0 copied into the inner-product test is
// exact for every TOL12 >= 0 and wrong only for limits no LOS rate test uses (pairs 90 deg
// or more apart): the domain is what separates it from a guard U.V > 0.9, wrong for
// mission limits in [1/2, 0.9). (P-DECIDE-RULE judges outside the rounding margin of U.V,
// so the versine forms, which differ from U.V > TOL12 only within it, pass everywhere.)
#include <gtest/gtest.h>

#include <cmath>

#include "properties/driver.hpp"
#include "properties/generators.hpp"
#include "variants/all.hpp"
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"

namespace dp = dpcheck::properties;
namespace dv = dpcheck::variants;
namespace g = dpcheck::properties::gen;
namespace vb = dpcheck::variants::blocks;

namespace {

template <int kGuardTenths>
struct GuardedTest : vb::InnerProductTest {
  template <class T>
  static bool accepts(const dv::Vec3<T>& u, const dv::Vec3<T>& v, const dv::Thresholds<T>& th) {
    const T x = u.dot(v);
    return x > T(kGuardTenths) / T(10) && x > th.tol12;
  }
};
struct Guarded : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, GuardedTest<0>> {
  static constexpr std::string_view name = "guarded";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "test: U.V > 0 and U.V > TOL12";
};
struct Guarded09 : vb::Assembled<vb::ExactMatrix, vb::RawEndpoints, GuardedTest<9>> {
  static constexpr std::string_view name = "guarded_0_9";
  using impersonates = ::dpcheck::variants::ExactDp;
  static constexpr std::string_view summary = "test: U.V > 0.9 and U.V > TOL12";
};

dp::Domain los_domain() {
  dp::Domain d;
  d.tol12_min = 0.5;
  d.tol12_max = 1;
  d.delta_max_rad = 0.01;
  d.scalars = {"float", "double", "long-double", "mp50"};
  d.text = "TOL12 in [0.5, 1)";
  return d;
}

dp::RunSettings settings() {
  dp::RunSettings s;
  s.cases = 300;
  return s;
}

const dp::PropertyDef& rule() {
  const dp::PropertyDef* p = dp::find_property("P-DECIDE-RULE");
  EXPECT_NE(p, nullptr);
  return *p;
}

}  // namespace

TEST(Domain, LimitsAndCases) {
  const dp::Domain d = los_domain();
  EXPECT_TRUE(d.tol12_in(0.5));
  EXPECT_TRUE(d.tol12_in(0.99999999999999989));
  EXPECT_FALSE(d.tol12_in(1.0));
  EXPECT_FALSE(d.tol12_in(std::nextafter(0.5, 0.0)));
  EXPECT_FALSE(d.tol12_in(0.0f));
  // sin(acos 0.5) = sqrt(3)/2: the sine limits run over (0, sqrt(3)/2].
  EXPECT_TRUE(d.sin_tol_in(0.8660254));
  EXPECT_FALSE(d.sin_tol_in(0.8660255));
  EXPECT_FALSE(d.sin_tol_in(0.0));
  EXPECT_TRUE(d.sin_tol_in(1e-30));
  dp::PassCase c;
  c.delta = 0.002;
  c.tol12 = 0.99;
  c.u = {1, 0, 0};
  c.v = {0, 1, 0};
  EXPECT_TRUE(d.contains(c));
  c.delta = 0.02;
  EXPECT_FALSE(d.contains(c));
  c.delta = 0.002;
  c.tol12 = 0.25;
  EXPECT_FALSE(d.contains(c));
  dp::Domain close = d;
  close.separation_max_rad = 1;
  c.tol12 = 0.99;
  EXPECT_FALSE(close.contains(c));  // 90 deg apart
  EXPECT_TRUE(dp::Domain::unrestricted().tol12_in(-1.5));
  EXPECT_TRUE(dp::Domain::unrestricted().gates_in(dp::Scalar::f32));
  dp::Domain doubles = d;
  doubles.scalars = {"double"};
  EXPECT_FALSE(doubles.gates_in(dp::Scalar::f32));
  EXPECT_TRUE(doubles.gates_in(dp::Scalar::f64));
}

TEST(Domain, TheGuardedRewriteFailsOnlyOutsideTheDomain) {
  const dv::Entry e = dv::make_entry<Guarded>();
  for (dp::Scalar s : {dp::Scalar::f32, dp::Scalar::f64}) {
    // Unrestricted, limits below 0 (pairs more than 90 deg apart) break the rule: the guard
    // rejects every U.V <= 0. This is the false FAIL the domain removes.
    const dp::Outcome wide = dp::run_property(rule(), e, s, settings());
    EXPECT_EQ(wide.status, dp::Outcome::Status::failed) << dp::name(s);
    ASSERT_TRUE(wide.counterexample) << dp::name(s);
    EXPECT_NE(wide.counterexample->message.find("rejects with the limit"), std::string::npos)
        << wide.counterexample->message;
    // On the domain it passes, and what it broke outside is still counted and shown.
    const dp::Outcome in = dp::run_property(rule(), e, s, settings(), los_domain());
    EXPECT_EQ(in.status, dp::Outcome::Status::passed)
        << dp::name(s) << ": " << (in.counterexample ? in.counterexample->message : in.error);
    EXPECT_EQ(in.domain, "TOL12 in [0.5, 1)");
    EXPECT_GT(in.outside, 0) << dp::name(s);
    EXPECT_GT(in.outside_failed, 0) << dp::name(s);
    EXPECT_NE(in.outside_example.find("outside the domain"), std::string::npos)
        << in.outside_example;
    // Most cases lie where the test is used: by the weights (rule_weights in
    // props_decisions.cpp) about a fifth lie outside: half the domain-edge straddles, most
    // wide pairs, every antiparallel one.
    EXPECT_LT(in.outside, in.cases_run / 3) << dp::name(s);
  }
}

TEST(Domain, ABrokenRuleStillFailsInsideTheDomain) {
  const dv::Entry e = dv::make_entry<Guarded09>();
  for (dp::Scalar s : {dp::Scalar::f32, dp::Scalar::f64}) {
    const dp::Outcome o = dp::run_property(rule(), e, s, settings(), los_domain());
    ASSERT_EQ(o.status, dp::Outcome::Status::failed) << dp::name(s);
    ASSERT_TRUE(o.counterexample);
    // The shrunk counterexample is a gating one: replayed on the domain it still fails
    // and is not marked outside.
    const auto input = dp::parse_fields(o.counterexample->fields);
    ASSERT_TRUE(input);
    const dp::Verdict v = dp::check_case(rule(), e, s, *input, los_domain());
    EXPECT_EQ(v.kind, dp::Verdict::Kind::fails) << v.message;
    EXPECT_FALSE(v.outside) << v.message;
  }
}

TEST(Domain, TheEdgeClassStraddlesTheDomainsSmallestLimit) {
  g::Weights w;
  w.separation = {0, 0, 0, 0, 0, 0, 0, 1};
  const dp::Domain d = los_domain();
  rc::Random r(7);
  const double edge = std::acos(0.5);
  int near = 0;
  for (int i = 0; i < 500; ++i) {
    const dp::PassCase c = g::pass_case(w, d)(r.split(), rc::kNominalSize).value();
    EXPECT_EQ(c.region.rfind("straddle-domain-edge/", 0), 0u) << c.region;
    const double dot = c.u[0] * c.v[0] + c.u[1] * c.v[1] + c.u[2] * c.v[2];
    const double angle = std::acos(std::fmin(1.0, dot));
    // offsets 10^-0.5 .. 10^-12 relative around 60 deg
    EXPECT_NEAR(angle, edge, edge * 0.32 + 1e-12) << dp::to_fields(c);
    if (std::fabs(angle - edge) < edge * 1e-6) ++near;
  }
  EXPECT_GT(near, 100);
}
