#pragma once
// Grading a whole class: every folder in a folder is one student's submission.

#include "core/grade.hpp"

#include <filesystem>
#include <ostream>
#include <vector>

namespace grader {

// The submission folders of `class_dir` (every folder in it), sorted; throws grader_error when it
// is no folder or holds none.
std::vector<std::filesystem::path> class_folders(const std::filesystem::path& class_dir);

// Grades each of `folders` (class_folders) into out_dir/<folder>/ and sums the class up in
// out_dir/class.csv and out_dir/class.md, printing one line per student to `progress`. A folder
// without the two files is graded zero, with the reason. Returns whether everyone passed
// everything.
bool grade_class(grade_request request, const std::vector<std::filesystem::path>& folders,
                 const std::filesystem::path& out_dir, std::ostream& progress);

} // namespace grader
