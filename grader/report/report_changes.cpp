#include "report/report_changes.hpp"

#include "messages/translate.hpp"
#include "report/display_text.hpp"

namespace grader {
namespace {

const check_result* find_check(const grade_report& report, const std::string& id) {
    for (const check_result& c : report.checks)
        if (c.id == id) return &c;
    return nullptr;
}

std::string score(const check_result& c) {
    return display::format_score(c.points, c.max_points);
}

} // namespace

std::vector<std::string> report_changes(const grade_report& before, const grade_report& now) {
    std::vector<std::string> lines;
    for (const check_result& c : now.checks) {
        const check_result* was = find_check(before, c.id);
        if (!was) {
            lines.push_back(c.title + ": " + (c.outcome == verdict::pass ? tr("passes") : c.diagnosis) +
                            " (" + score(c) + ")");
            continue;
        }
        const bool passes = c.outcome == verdict::pass, passed = was->outcome == verdict::pass;
        if (passes && !passed)
            lines.push_back(tr("{0}: passes now ({1})", {c.title, score(c)}));
        else if (!passes && passed)
            lines.push_back(tr("{0}: no longer passes ({1}): {2}", {c.title, score(c), c.diagnosis}));
        else if (!passes && c.diagnosis != was->diagnosis)
            lines.push_back(
                tr("{0}: {1} ({2}; before: {3})", {c.title, c.diagnosis, score(c), was->diagnosis}));
        else if (c.points != was->points)
            lines.push_back(tr("{0}: {1} points, before {2}", {c.title, score(c), score(*was)}));
    }
    const std::string total = display::format_score(now.points(), now.max_points());
    if (lines.empty()) return {tr("No change: {0}", {total})};
    lines.push_back(
        tr("Total: {0} → {1}", {display::format_score(before.points(), before.max_points()), total}));
    return lines;
}

} // namespace grader
