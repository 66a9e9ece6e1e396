#pragma once
// The report for a CI job summary page (GitHub's $GITHUB_STEP_SUMMARY, GitLab's Markdown
// artifacts): the total, a table of the checks, then what went wrong under each failing one.

#include "core/report.hpp"

#include <string>

namespace grader {

// GitHub-flavoured Markdown. Student text is escaped so that it renders as the characters it holds:
// it cannot end a table cell, open a link or a code span, or close a code block early.
std::string to_markdown(const grade_report& report);

} // namespace grader
