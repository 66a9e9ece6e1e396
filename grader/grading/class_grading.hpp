#pragma once
// Grading a whole class: every folder in a folder is one student's submission.

#include "grading/grade.hpp"
#include "intake/class_layout.hpp"
#include "report/class_tables.hpp"
#include "similarity/similarity.hpp"

#include <filesystem>
#include <ostream>
#include <vector>

namespace grader {

// Grades each student of `listing` (list_class) into out_dir/<key>/, `jobs` at a time (each confined
// as alone; their archives unpacked into out_dir/<key>/submission/, intake/gather.hpp), and sums
// the class up in out_dir/class.csv, class.json and class.md, in the listing's order, printing one
// line per student to `progress` as each is done (on a `terminal`, a progress bar instead). A
// submission without the two files, with two candidates for one, or with an archive that cannot
// be unpacked is graded zero, with the reason. A
// submission whose reports in out_dir were made with the same settings (grade_request::settings)
// and files is not graded again, unless `force`: a batch stopped halfway goes on where it was.
// With `similarity`, every pair of submissions is then compared (similarity/compare_submissions.hpp)
// and the pairs that look copied go into class.json and index.html.
// Returns whether everyone passed everything.
bool grade_class(const grade_request& request, const class_listing& listing,
                 const gradebook_settings& gradebook, bool html, const std::filesystem::path& out_dir,
                 unsigned jobs, bool force, bool terminal, std::ostream& progress,
                 const similarity_settings* similarity = nullptr);

} // namespace grader
