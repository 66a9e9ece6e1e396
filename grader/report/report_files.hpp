#pragma once
// The report files of one graded submission: report.json, report.xml (JUnit), report.md, each
// written aside and renamed into place (base/replace_file.hpp).

#include "base/replace_file.hpp"
#include "core/report.hpp"

#include <filesystem>
#include <string>

namespace grader {

void write_reports(const grade_report& report, const std::filesystem::path& out_dir);

} // namespace grader
