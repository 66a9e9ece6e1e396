#pragma once
// The report for CI test views (GitLab's test report, Jenkins, GitHub test-reporter actions): each
// check is a test case, so a CI page shows which stage fails without opening the log.

#include "core/report.hpp"

#include <string>

namespace grader {

// One <testsuite name="skinning-grader">, one <testcase> per check; "fail" and "not implemented"
// are <failure>s, "error" is an <error>. Well-formed XML 1.0 whatever bytes the student's program
// produced; no timestamps or durations, so the same report gives the same bytes.
std::string to_junit_xml(const grade_report& report);

} // namespace grader
