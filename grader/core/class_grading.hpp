#pragma once
// Grading a whole class: every folder in a folder is one student's submission.

#include "core/grade.hpp"

#include <filesystem>
#include <ostream>

namespace grader {

// Grades each folder of `class_dir` into out_dir/<folder>/ and sums the class up in
// out_dir/class.csv and out_dir/class.md, printing one line per student to `progress`. A folder
// without the two files is graded zero, with the reason. Returns whether everyone passed
// everything; throws grader_error when the class folder cannot be read.
bool grade_class(grade_request request, const std::filesystem::path& class_dir,
                 const std::filesystem::path& out_dir, std::ostream& progress);

} // namespace grader
