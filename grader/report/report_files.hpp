#pragma once
// The report files of one graded submission: report.json, report.xml (JUnit), report.md.

#include "core/report.hpp"

#include <filesystem>
#include <string>

namespace grader {

// Writes `text` to `file`; throws grader_error naming the file when it cannot.
void write_file(const std::filesystem::path& file, const std::string& text);

void write_reports(const grade_report& report, const std::filesystem::path& out_dir);

} // namespace grader
