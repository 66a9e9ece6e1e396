#pragma once
// GitHub Classroom's points: the runners that classroom-resources/autograding-grading-reporter
// reads, each a result in the format of Classroom's own graders (version 1: a status, the maximum,
// tests with their scores).
//
// The reporter says the points twice, and differently. Its notice, which Classroom records, is
// "Points X/Y": the sum of every test's score over the sum of the runners' maxima. Its log (a line
// per runner and a table) gives each runner (tests passed / tests) * its maximum, whatever the
// scores. So that the log cannot show a student other points than Classroom records, every runner
// here has one test, which either passes and scores the runner's whole maximum or scores 0: each
// check is a runner of its own, and a check with part of its points is two, the points it earned
// (a passed test) and those it lost (a failed one). tests/test_platform_results.cpp checks that
// the two sums agree.
//
// The file: one runner a line, its id (letters and digits, which the reporter's runners input
// takes), a space, its result as one line of JSON. ci-grade.sh puts each result, base64-encoded,
// into the job's environment as <ID>_RESULTS, where the reporter looks, and the ids, joined by
// commas, into the step's output `runners`, which the workflow passes to the reporter.

#include "core/report.hpp"

#include <string>

namespace grader {

// The runners of a grading: the checks in the report's order. Scores keep at most two decimals.
std::string classroom_results(const grade_report& report);

// The grader could not grade: one runner with status "error", the reason as its test's message,
// zero points of `max_points` (the reporter counts no runner whose maximum is 0, and Classroom
// would then show nothing instead of a zero).
std::string classroom_failure(const std::string& problem, double max_points);

} // namespace grader
