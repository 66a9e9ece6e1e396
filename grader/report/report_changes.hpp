#pragma once
// What changed between two gradings of the same work (grade --watch): a check that started or
// stopped passing, a new diagnosis, points won or lost, and the total. One line each, in the
// student's words.

#include "core/report.hpp"

#include <string>
#include <vector>

namespace grader {

// The checks of `now` that differ from `before` (in the order of `now`), then the total's line:
// "Total: 45/100 → 70/100", or "No change: 70/100" when nothing differs.
std::vector<std::string> report_changes(const grade_report& before, const grade_report& now);

} // namespace grader
