// A variant of a kind the memo does not have, added through the registry alone: the exact DP
// matrix with unitized end points. Every property, figure and analysis must treat it by its
// traits (variants::Traits): not as exact_dp, not as unitized_endpoints, but as the generic
// design, with the checks that follow from its end-point treatment and matrix form alone.
// Each test adds it to the production registry for its own duration (the fixture), as a
// user's registration line would at start-up.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/lambda_attitude.hpp"
#include "properties/driver.hpp"
#include "properties/property.hpp"
#include "reports/run_record.hpp"
#include "variants/building_blocks.hpp"
#include "variants/registry.hpp"
#include "verify/config.hpp"
#include "verify/evidence.hpp"
#include "verify/figures.hpp"
#include "verify/progress.hpp"
#include "verify/run_verify.hpp"
#include "verify/system.hpp"

namespace dpcheck::variants {

/// Memo fixes 1 and 2 at once: the exact rotation, then unitized end points, U.V > TOL12.
struct ExactUnitized
    : blocks::Assembled<blocks::ExactMatrix, blocks::UnitizedEndpoints, blocks::InnerProductTest> {
  static constexpr std::string_view name = "exact_unitized";
  static constexpr std::string_view summary =
      "Exact DP rotation and unitized end points, accept when U.V > TOL12";
};
}  // namespace dpcheck::variants

namespace {
namespace new_kind_test {  // named: the unity build puts the verify tests in one unit

namespace dv = dpcheck::verify;
namespace dp = dpcheck::properties;
namespace vs = dpcheck::variants;

/// The same kind, broken: it declares unitized end points but stretches them by 1e-3 (its
/// end points are the exact rotation's, scaled). Only a judge that reads the declared
/// traits holds it to length 1; one keyed on "exact_dp" would hold it to |v|.
struct StretchedEndpoints {
  template <class T>
  static vs::Vec3<T> endpoint(const vs::Mat3<T>& dp, const vs::Vec3<T>& v) {
    return (dp * v) * T(1.001);
  }
};
struct ClaimsUnitized : vs::blocks::Assembled<vs::blocks::ExactMatrix, StretchedEndpoints,
                                              vs::blocks::InnerProductTest> {
  static constexpr std::string_view name = "claims_unitized";
  static constexpr std::string_view summary = "exact_unitized with end points stretched 1e-3";
  static constexpr vs::Traits traits{vs::MatrixForm::exact, vs::EndpointForm::unitized,
                                     vs::LosKind::cosine};
};

/// The production registry with the new kind added, for one test; restored after it.
class NewKind : public ::testing::Test {
 protected:
  NewKind() : saved_(vs::registry()) {
    vs::registry().add(50, vs::make_entry<vs::ExactUnitized>());
  }
  ~NewKind() override { vs::registry() = saved_; }

 private:
  vs::Registry saved_;
};

const vs::Entry& new_kind() {
  const vs::Entry* e = vs::registry().find("exact_unitized");
  if (e == nullptr) throw std::runtime_error("exact_unitized not registered");
  return *e;
}

TEST_F(NewKind, ItsTraitsComeFromItsPiecesAndMakeNoMemoDesign) {
  const vs::Entry& e = new_kind();
  EXPECT_EQ(e.traits,
            (vs::Traits{vs::MatrixForm::exact, vs::EndpointForm::unitized, vs::LosKind::cosine}));
  EXPECT_EQ(e.design(), vs::Design::generic);
  EXPECT_EQ(e.role, "exact_unitized");
  // Each production variant is the one memo design its pieces make, and the new kind is
  // none of them: it is not mistaken for exact_dp (same matrix) or unitized_endpoints (same
  // end points).
  for (const vs::Entry& p : vs::registry().entries()) {
    if (p.name == e.name) continue;
    EXPECT_EQ(vs::to_string(p.design()), p.name);
    EXPECT_NE(p.design(), e.design()) << p.name;
    EXPECT_EQ(vs::registry().first_of(p.design()), &p);
  }
  // A piece that declares no form makes the design generic too.
  EXPECT_EQ(vs::design_of({vs::MatrixForm::other, vs::EndpointForm::raw, vs::LosKind::cosine}),
            vs::Design::generic);
}

TEST_F(NewKind, GetsTheGenericPropertiesAndPassesThem) {
  const vs::Entry& e = new_kind();
  std::vector<std::string> applied;
  for (const dp::PropertyDef& p : dp::catalogue())
    if (p.applies(e)) {
      applied.push_back(p.id);
      EXPECT_EQ(p.expectation(e), dp::Expectation::holds) << p.id;
    }
  const std::vector<std::string> generic{"P-NORM-UNIT",        "P-COS-LE-1",    "P-DIR-SPHERE",
                                         "P-DECIDE-ORACLE",    "P-DECIDE-RULE", "P-DEGRADATION",
                                         "P-GEO-DECIDE-ORACLE"};
  EXPECT_EQ(applied, generic);
  dp::RunSettings settings;
  settings.cases = 200;
  for (const dp::PropertyDef& p : dp::catalogue()) {
    if (!p.applies(e)) continue;
    for (dp::Scalar s : {dp::Scalar::f64, dp::Scalar::h32}) {
      const auto o = dp::run_property(p, e, s, settings);
      EXPECT_TRUE(o.as_expected) << p.id << " " << dp::name(s) << ": "
                                 << (o.counterexample ? o.counterexample->message : o.error);
    }
  }
}

TEST_F(NewKind, PNormUnitHoldsItsEndPointsToTheTreatmentItDeclares) {
  // Declared unitized, stretched by 1e-3: P-NORM-UNIT's unit check (by the end-point trait)
  // finds it; its alignment vectors alone would pass.
  const vs::Entry bad = vs::make_entry<ClaimsUnitized>();
  const dp::PropertyDef* p = dp::find_property("P-NORM-UNIT");
  ASSERT_NE(p, nullptr);
  ASSERT_TRUE(p->applies(bad));
  dp::RunSettings settings;
  settings.cases = 50;
  const auto o = dp::run_property(*p, bad, dp::Scalar::f64, settings);
  EXPECT_FALSE(o.as_expected);
  ASSERT_TRUE(o.counterexample.has_value());
  EXPECT_NE(o.counterexample->message.find("unitized end point"), std::string::npos)
      << o.counterexample->message;
}

TEST_F(NewKind, Figure3DrawsItWithTheFifthMarkerAndNoMemoReference) {
  dv::Config c = dv::default_config();
  c.delta_points = 3;
  const dv::Figure3Result r = dv::figure3(c);
  int seen = 0;
  for (const dv::LambdaCurve& curve : r.curves) {
    const vs::Design d = vs::registry().design_of(curve.variant);
    if (curve.variant == "exact_unitized") {
      ++seen;
      EXPECT_EQ(curve.reference, "") << "a generic design has no derived reference";
      EXPECT_TRUE(curve.dashed);
      for (const auto& p : curve.points) EXPECT_TRUE(std::isfinite(p.measured_deg_s));
    } else {
      EXPECT_NE(d, vs::Design::generic) << curve.variant;
      EXPECT_FALSE(curve.reference.empty()) << curve.variant;
    }
  }
  const auto cosine_cases =
      std::count_if(c.tol_cases.begin(), c.tol_cases.end(),
                    [](const auto& tc) { return tc.test != "cross_product"; });
  EXPECT_EQ(seen, cosine_cases) << "one curve per inner-product tolerance case";
  int markers = 0;
  for (const auto& s : r.figure.series)
    if (s.label.find("exact_unitized") != std::string::npos) {
      ++markers;
      EXPECT_EQ(s.marker, 4) << s.label;
    }
  EXPECT_GE(markers, 1);
}

TEST_F(NewKind, TheAnalysesGiveItTheWidestCosineAllowanceAndItPasses) {
  vs::Registry reg;
  reg.add(0, vs::make_entry<vs::ExactUnitized>());
  dv::Config c = dv::default_config();
  c.cases = 200;
  std::ostringstream sink;
  dv::Progress quiet(sink, dv::Progress::Mode::quiet);
  const auto checks = dv::check_accuracy(c, reg, quiet).checks;
  bool norm = false, angle = false;
  for (const auto& k : checks) {
    if (k.variant != "exact_unitized") continue;
    EXPECT_TRUE(k.passed) << k.check << ": " << k.detail;
    norm = norm || k.check == "ENDPOINT-NORM";
    if (k.check == "LOS-ANGLE-ERR") {
      angle = true;
      // The generic cosine design: unitized_endpoints' budget and its distortion bound.
      EXPECT_NE(k.expected.find("unitized distortion bound"), std::string::npos) << k.expected;
    }
  }
  EXPECT_TRUE(norm);
  EXPECT_TRUE(angle);
  // λ versus outer roll: measured, but not held to approx_dp's or exact_dp's derivation.
  const auto curves =
      dpcheck::analysis::lambda_vs_outer_roll(dv::attitude_config(c), {&new_kind()});
  ASSERT_FALSE(curves.empty());
  for (const auto& la : curves) {
    EXPECT_FALSE(la.checked) << la.tracker;
    EXPECT_EQ(la.not_measurable, 0) << la.tracker;
  }
}

TEST_F(NewKind, TheGatePassesItAndFailsItsBrokenCopy) {
  dv::Config c = dv::default_config();
  c.cases = 200;
  c.plan = "DOUBLE";
  std::ostringstream sink;
  dv::Progress quiet(sink, dv::Progress::Mode::quiet);
  const auto good = dv::gate_candidate(c, new_kind(), quiet);
  std::string why;
  for (const auto& r : good.rows)
    if (r.verdict != dpcheck::reports::RequirementResult::Verdict::pass)
      why += r.requirement_id + ": " + r.detail + "\n";
  EXPECT_TRUE(good.gate.passed) << why;
  const auto bad = dv::gate_candidate(c, vs::make_entry<ClaimsUnitized>(), quiet);
  EXPECT_FALSE(bad.gate.passed);
  EXPECT_NE(bad.gate.detail.find("P-NORM-UNIT fails"), std::string::npos) << bad.gate.detail;
}

}  // namespace new_kind_test
}  // namespace
