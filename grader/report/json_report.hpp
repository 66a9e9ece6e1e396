#pragma once
// The report for machines: a gradebook import, a CI step that reads the points. The format is
// "skinning-grader-report/1", described field by field in REPORT_SCHEMA.md next to this file.

#include "core/report.hpp"

#include <string>

namespace grader {

inline constexpr const char* json_report_schema = "skinning-grader-report/1";

// Deterministic: keys in a fixed order, 2-space indent, a final newline, the same bytes for the same
// report. Whole numbers of points print as integers ("20", not "20.0").
std::string to_json(const grade_report& report);

// The checks and points of a report.json written by to_json, read back (a class graded again
// reuses the reports of submissions it graded before). Throws std::runtime_error when the text is
// not such a report.
grade_report from_json(const std::string& text);

} // namespace grader
