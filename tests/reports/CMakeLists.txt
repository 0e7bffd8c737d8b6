# Report writers: golden files, escaping, determinism, the JUnit schema, the atomic report
# directory. Golden files: tests/reports/golden/ (regenerate: DPCHECK_UPDATE_GOLDEN=1).
add_library(dpcheck_reports_testing STATIC fixture_record.cpp golden.cpp xml_check.cpp)
target_link_libraries(dpcheck_reports_testing PUBLIC dpcheck::options dpcheck::reports GTest::gtest)
target_compile_definitions(dpcheck_reports_testing
  PRIVATE DPCHECK_REPORTS_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

dpcheck_add_test(test_reports
  SOURCES test_svg_writer.cpp test_json_writer.cpp test_markdown_writer.cpp
          test_html_writer.cpp test_junit_writer.cpp test_report_dir.cpp test_summary.cpp
          test_case_text.cpp
  LIBS dpcheck_reports_testing LABELS reports)

# A browser start takes seconds: its own executable, so it can be run or skipped on its own
# (ctest -R Chromium / -E Chromium). One label only: dpcheck_add_test passes LABELS through
# PROPERTIES unquoted, where a second label would be read as a property name.
dpcheck_add_test(test_reports_browser SOURCES test_html_chromium.cpp
  LIBS dpcheck_reports_testing LABELS reports)
