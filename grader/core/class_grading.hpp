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

// Grades each of `folders` (class_folders) into out_dir/<folder>/, `jobs` at a time (each confined
// as alone), and sums the class up in out_dir/class.csv, class.json and class.md, in the order of
// `folders`, printing one line per student to `progress` as each is done (on a `terminal`, a
// progress bar instead). A folder without the two files is graded zero, with the reason. A
// submission whose reports in out_dir were made with the same settings (grade_request::settings)
// and files is not graded again, unless `force`: a batch stopped halfway goes on where it was.
// Returns whether everyone passed everything.
bool grade_class(const grade_request& request, const std::vector<std::filesystem::path>& folders,
                 const std::filesystem::path& out_dir, unsigned jobs, bool force, bool terminal,
                 std::ostream& progress);

} // namespace grader
