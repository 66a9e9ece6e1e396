#pragma once
// The summary read in the terminal right after grading: a table of the checks, what went wrong under
// each failing one, the total. The full text of every detail is in the other reports.

#include "core/report.hpp"

#include <iosfwd>

namespace grader {

// `colour`: ANSI colours for the verdicts. The caller decides (a terminal, no NO_COLOR), because a
// log file or a CI page shows escape codes as garbage. Lines fit in 100 columns.
void write_console(std::ostream& out, const grade_report& report, bool colour);

} // namespace grader
