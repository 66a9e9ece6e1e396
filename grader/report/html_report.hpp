#pragma once
// The report for people in a browser. Each student's report.html sits beside their images/: the
// stages with points, verdict, diagnosis and details; the reference's, the student's and the
// difference frames at each set time; the animation strip, both programs side by side; the easing
// curve over the reference's; the worst bones and vertices. A class gets index.html: a table that
// sorts, a student a row (linked to their page) with the first diagnosis under it, a stage a column
// (its hidden check's points in the same cell), and two pictures (the totals' histogram, the share
// of the class that failed each check). Self-contained: the pictures are files beside the pages,
// the styles and the small script inline, nothing from the network.

#include "core/report.hpp"
#include "report/class_tables.hpp"
#include "similarity/similarity.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// A student's page. `class_index`: the link back to the class's index.html ("../index.html"), or
// empty for a submission graded alone. The curve's picture is "easing.svg" beside the page.
std::string student_page(const grade_report& report, const std::string& class_index = "");

// Stage 5's curve: the student's easing over the reference's, on [0, 1] x [0, 1] and beyond where
// the values go. Empty when the curve has no points.
std::string easing_plot_svg(const sampled_curve& curve);

// The class's index.html; `ids` the checks shown, "<id>.hidden" in the column of "<id>" (however
// many: it fits a window 1280 pixels wide with 20). Each row links to <key>/report.html. Its
// pictures are histogram.svg and failures.svg beside it. With `similarity`, a section of the pairs
// of submissions that look copied, below the table.
std::string class_index_page(const std::vector<class_row>& rows, const std::vector<std::string>& ids,
                             const class_similarity* similarity = nullptr);

// How many students got each tenth of the points.
std::string totals_histogram_svg(const std::vector<class_row>& rows);

// For each check of `ids`, the share of the class that did not pass it.
std::string failure_shares_svg(const std::vector<class_row>& rows, const std::vector<std::string>& ids);

// student_page into out_dir/report.html, and its easing.svg.
void write_student_html(const grade_report& report, const std::filesystem::path& out_dir,
                        const std::string& class_index = "");

// class_index_page into out_dir/index.html, with histogram.svg and failures.svg.
void write_class_html(const std::vector<class_row>& rows, const std::vector<std::string>& ids,
                      const std::filesystem::path& out_dir, const class_similarity* similarity = nullptr);

} // namespace grader
