# The report writers: the grade_report a grading run produces, written for a terminal (console), for
# machines (JSON, schema in REPORT_SCHEMA.md), for CI test views (JUnit XML) and for CI job summaries
# (Markdown). They only read the report, so they build and test without the rest of the grader.

# GLOBAL: tests/test_reports reads the JSON back with it, from a directory that is not below this one.
find_package(nlohmann_json 3 REQUIRED GLOBAL)

add_library(grader_report STATIC
  check_text.cpp
  class_tables.cpp
  classroom_results.cpp
  gradescope_results.cpp
  html_report.cpp
  display_text.cpp
  console.cpp
  json_report.cpp
  junit_report.cpp
  markdown_report.cpp
  report_changes.cpp
  prairielearn_results.cpp
  report_files.cpp
)
# The grader folder, named from here rather than from PROJECT_SOURCE_DIR so that the library also
# builds inside a project of its own.
target_include_directories(grader_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(grader_report PUBLIC grader_report_model PRIVATE nlohmann_json::nlohmann_json)
