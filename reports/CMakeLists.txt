# The report writers: pure functions of a RunRecord (run_record.hpp) to Markdown, HTML,
# JSON, JUnit XML and SVG, plus the atomic writer of the report directory.
add_library(dpcheck_reports
  text_escape.cpp
  number_format.cpp
  svg_writer.cpp
  json_writer.cpp
  report_document.cpp
  summary_document.cpp
  board_screen.cpp
  section_titles.cpp
  report_text.cpp
  case_text.cpp
  system_section.cpp
  markdown_writer.cpp
  html_writer.cpp
  junit_writer.cpp
  report_dir.cpp)
add_library(dpcheck::reports ALIAS dpcheck_reports)
target_link_libraries(dpcheck_reports
  PUBLIC dpcheck::options dpcheck::text nlohmann_json::nlohmann_json fmt::fmt)
