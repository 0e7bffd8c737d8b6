// junit.xml: golden output, validity against the Ant JUnit schema, and the mapping of
// verdicts to testcases documented in junit_writer.hpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fixture_record.hpp"
#include "golden.hpp"
#include "reports/junit_writer.hpp"
#include "xml_check.hpp"

namespace dpcheck::reports {
namespace {

std::filesystem::path schema_path() {
  const char* src = std::getenv("DPCHECK_SOURCE_DIR");
  if (src == nullptr) return {};
  return std::filesystem::path(src) / ".." / "shared" / "schemas" / "junit.xsd";
}

std::string suite_line(const std::string& xml, const std::string& name) {
  const auto p = xml.find("<testsuite name=\"" + name + "\"");
  return p == std::string::npos ? "" : xml.substr(p, xml.find('\n', p) - p);
}

TEST(Junit, Golden) { EXPECT_GOLDEN("junit.xml", to_junit_xml(testing::fixture_record())); }

TEST(Junit, ValidAgainstTheAntSchema) {
  const auto schema = schema_path();
  if (schema.empty() || !std::filesystem::exists(schema)) {
    GTEST_SKIP() << "schema not found (DPCHECK_SOURCE_DIR/../shared/schemas/junit.xsd): " << schema
                 << " — NOT validated";
  }
  if (!testing::have_program("xmllint")) GTEST_SKIP() << "xmllint not installed — NOT validated";
  EXPECT_EQ(testing::xml_schema_error(to_junit_xml(testing::fixture_record()), schema), "");

  // The schema check itself must be able to fail: drop a required attribute.
  std::string broken = to_junit_xml(testing::fixture_record());
  broken.replace(broken.find(" hostname=\"dpcheck\""), 19, "");
  EXPECT_NE(testing::xml_schema_error(broken, schema), "");

  // Control characters and hostile text in every field still give a valid file.
  auto r = testing::fixture_record();
  r.case_name = std::string("ctl \x01\x1f end ") + testing::kHostile;
  r.requirements[0].requirement_id = "   ";
  r.requirements[0].variant = "";
  r.gates[0].id = "\n";
  EXPECT_EQ(testing::xml_schema_error(to_junit_xml(r), schema), "");
}

TEST(Junit, GatesAndFailuresAreCountedPerSuite) {
  const std::string xml = to_junit_xml(testing::fixture_record());
  // gates: 5 gates, the baseline gate failed.
  EXPECT_NE(
      suite_line(xml, "dpcheck.gates").find(R"(tests="5" failures="1" errors="0" skipped="0")"),
      std::string::npos)
      << suite_line(xml, "dpcheck.gates");
  // gated: 3 memo rows, exact_dp LOS, exact_dp cosine, R-REGRESS-1 (failed), R-GEO-1 (not
  // shown: skipped), R-CFG-1.
  EXPECT_NE(
      suite_line(xml, "dpcheck.gated").find(R"(tests="8" failures="1" errors="0" skipped="1")"),
      std::string::npos)
      << suite_line(xml, "dpcheck.gated");
  // evaluated: approx_dp LOS and cosine fail (skipped, not gated), unitized LOS passes,
  // R-NORM-1 not evaluated (skipped), the not-resolvable property run (skipped), exact_dp's
  // verdict in the plan DOUBLE (information, passed).
  EXPECT_NE(
      suite_line(xml, "dpcheck.evaluated").find(R"(tests="6" failures="0" errors="0" skipped="4")"),
      std::string::npos)
      << suite_line(xml, "dpcheck.evaluated");
}

// Issue 20: every requirement testcase of a variant judged in a plan names the plan, and the
// variant's other plans follow as information cases.
TEST(Junit, TestcasesNameThePlanTheyWereJudgedIn) {
  const std::string xml = to_junit_xml(testing::fixture_record());
  EXPECT_NE(xml.find(R"(<testcase name="R-REGRESS-1 baseline.compare [plan SCALAR]")"),
            std::string::npos);
  EXPECT_NE(
      xml.find(
          R"(<testcase name="plan DOUBLE: R-LOS-SENS, R-LOS-CHAIN" classname="exact_dp" time="0"/>)"),
      std::string::npos)
      << xml;
  // A variant without plan verdicts keeps its plain name.
  EXPECT_NE(xml.find(R"(<testcase name="R-LOS-SENS-1 prop.los_sensitivity" classname="approx_dp")"),
            std::string::npos);
}

TEST(Junit, TestcasesNameTheRequirementAndVariant) {
  const std::string xml = to_junit_xml(testing::fixture_record());
  EXPECT_NE(xml.find(R"(<testcase name="R-LOS-SENS-1 prop.los_sensitivity" classname="approx_dp")"),
            std::string::npos);
  const auto fail = xml.find(
      R"(<testcase name="R-REGRESS-1 baseline.compare [plan SCALAR]" classname="exact_dp")");
  ASSERT_NE(fail, std::string::npos);
  const std::string failure = xml.substr(fail, xml.find("</testcase>", fail) - fail);
  for (const char* part : {"expected: |current − baseline|", "measured: accuracy.exact_dp.f32",
                           "tolerance: 0.1 ulps", "type=\"requirement-failed\""}) {
    EXPECT_NE(failure.find(part), std::string::npos) << part << " in " << failure;
  }
  EXPECT_NE(xml.find(R"(<skipped message="evaluated, not gated: fails: expected: λ ≤ 1.01)"),
            std::string::npos);
  EXPECT_NE(xml.find("FINDING R-MEMO-1 [oracle]"), std::string::npos);
  EXPECT_NE(xml.find("FINDING F-1 Eq. (1) is not the direction-error maximum"), std::string::npos);
}

// Issue 20: a property run that could not resolve what it tests is skipped with its reason,
// never a pass, and a row whose only evidence in a gated scalar it was says "not shown".
TEST(Junit, NotResolvableIsSkippedWithItsReason) {
  const std::string xml = to_junit_xml(testing::fixture_record());
  const auto run = xml.find(R"(<testcase name="prop.geo_stretch hfp32" classname="exact_dp")");
  ASSERT_NE(run, std::string::npos) << xml;
  EXPECT_EQ(
      xml.find("<skipped message=\"not resolvable in hfp32: allowance at least the effect", run),
      xml.find("<skipped", run));
  const auto row =
      xml.find(R"(<testcase name="R-GEO-1 prop.geo_stretch [plan SCALAR]" classname="exact_dp")");
  ASSERT_NE(row, std::string::npos);
  EXPECT_EQ(xml.find("<skipped message=\"not shown in hfp32: prop.geo_stretch not resolvable", row),
            xml.find("<skipped", row));
}

TEST(Junit, PropertiesCarrySeedCommitAndDeterministicHeader) {
  const std::string xml = to_junit_xml(testing::fixture_record());
  EXPECT_NE(xml.find(R"(<property name="seed" value="20240917"/>)"), std::string::npos);
  EXPECT_NE(
      xml.find(R"(<property name="commit" value="e980f1b6c2d3a4b5c6d7e8f90123456789abcdef"/>)"),
      std::string::npos);
  EXPECT_NE(xml.find(R"(timestamp="2024-09-17T12:00:00" hostname="dpcheck")"), std::string::npos);
  EXPECT_EQ(xml.find("<script"), std::string::npos);
  EXPECT_EQ(xml, to_junit_xml(testing::fixture_record()));
}

TEST(Junit, RejectsADateTheSchemaCannotHold) {
  auto r = testing::fixture_record();
  r.provenance.date_utc = "17 Sep 2024";
  EXPECT_THROW(to_junit_xml(r), std::invalid_argument);
}

TEST(Junit, WellFormedXml) {
  if (!testing::have_program("xmllint")) GTEST_SKIP() << "xmllint not installed — NOT checked";
  EXPECT_EQ(testing::xml_wellformed_error(to_junit_xml(testing::fixture_record())), "");
}

}  // namespace
}  // namespace dpcheck::reports
