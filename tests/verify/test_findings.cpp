// Finding F-6 says what it rests on: the HAL/S run-time routines as coded, with the figure
// the idealized square root and UNIT give beside it.
#include <gtest/gtest.h>

#include <algorithm>

#include "verify/findings.hpp"

namespace {

using dpcheck::reports::Finding;
using dpcheck::reports::RunRecord;

const Finding* finding_by_id(const std::vector<Finding>& fs, const std::string& id) {
  const auto it = std::find_if(fs.begin(), fs.end(), [&](const Finding& f) { return f.id == id; });
  return it == fs.end() ? nullptr : &*it;
}

RunRecord f6_record() {
  RunRecord r;
  r.flight.cosine_step_fraction = 0.0114;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.guard-digit"] = 0.01597;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.wide"] = 0.01146;
  r.metrics["lambda_excess.unitized_endpoints.double"] = 3e-11;
  return r;
}

TEST(Findings, F6StatesTheRoutinesAsCodedAndTheIdealizedFigure) {
  RunRecord r = f6_record();
  r.metrics["lambda_excess.unitized_endpoints.hfp32.guard-digit.idealized"] = 0.32309;
  r.metrics["lambda_excess.unitized_endpoints.hfp32.wide.idealized"] = 0.32309;
  const auto fs = dpcheck::verify::write_findings(r);
  const Finding* f6 = finding_by_id(fs, "F-6");
  ASSERT_NE(f6, nullptr);
  EXPECT_NE(f6->text.find("+1.6% (guard digit) / +1.15% (wide add)"), std::string::npos)
      << f6->text;
  EXPECT_NE(f6->text.find("as coded"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("RT-SQRT"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("X'41100002'"), std::string::npos) << f6->text;
  EXPECT_NE(f6->text.find("exact root truncated, and UNIT as V/sqrt(V.V), unitized_endpoints "
                          "accepts +32.3% (guard digit) / +32.3% (wide add)"),
            std::string::npos)
      << f6->text;
}

TEST(Findings, F6WithoutTheIdealizedMeasurementClaimsNoCause) {
  const auto fs = dpcheck::verify::write_findings(f6_record());
  const Finding* f6 = finding_by_id(fs, "F-6");
  ASSERT_NE(f6, nullptr);
  EXPECT_EQ(f6->text.find("idealized"), std::string::npos) << f6->text;
  EXPECT_EQ(f6->text.find("2^-20"), std::string::npos) << f6->text;
}

}  // namespace
