#pragma once
// A class's results in one table each, made from the students' reports: class.csv and class.json
// (every check's points, the status, the first diagnosis), class.md, and the files a course
// platform imports: Moodle's grading worksheet and Canvas's gradebook CSV.

#include "core/report.hpp"
#include "similarity/similarity.hpp"

#include <string>
#include <vector>

namespace grader {

struct class_row {
    std::string key;      // the folder of the student's reports
    std::string name, id; // from the platform's file names (id empty for a plain folder)
    std::string platform; // "folder", "archive", "moodle" or "canvas"
    bool late = false;
    grade_report report;
};

// How a platform's grade is made from the points, and what its import needs besides.
struct gradebook_settings {
    double max_grade = 0;   // the assignment's maximum grade on the platform; 0: the grader's max points
    std::string assignment; // Canvas's column: "Title (assignment id)", as its gradebook export names it
    std::string graded_at;  // Moodle's "Last modified (grade)": a date its importer reads
};

// "passed", "failed" (a check did not pass) or "error" (a check could not run, or nothing to grade).
std::string class_status(const grade_report& report);

// The first check that did not pass, in the student's terms, on one line ("Stage 1. Static pose:
// not implemented yet"): the line a gradebook shows. Empty when every check passed.
std::string first_diagnosis(const grade_report& report);

// `ids`: the check ids that get a column, in order.
std::string class_csv(const std::vector<class_row>& rows, const std::vector<std::string>& ids);
// With `similarity`, its pairs too ("similarity": the settings and the pairs, each with its
// passages' lines).
std::string class_json(const std::vector<class_row>& rows, const class_similarity* similarity = nullptr);
std::string class_markdown(const std::vector<class_row>& rows, const std::vector<std::string>& ids);

// The students from Moodle's download, as its offline grading worksheet: Identifier ("Participant
// N"), Full name, Grade, Maximum grade, Last modified (grade), Feedback comments. Empty when no row
// is Moodle's.
std::string moodle_worksheet(const std::vector<class_row>& rows, const gradebook_settings& settings);

// The students from Canvas's download, as its gradebook import: Student, ID, SIS User ID, SIS
// Login ID, Section, then the assignment's column, after a "Points Possible" row. Anonymous
// submissions have no user id to match and are left out. Empty when no row is Canvas's.
std::string canvas_gradebook(const std::vector<class_row>& rows, const gradebook_settings& settings);

} // namespace grader
