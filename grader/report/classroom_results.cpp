#include "report/classroom_results.hpp"

#include "messages/translate.hpp"
#include "report/check_text.hpp"
#include "report/display_text.hpp"
#include "report/json_output.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <vector>

namespace grader {
namespace {

using json = nlohmann::ordered_json;

const char* status(verdict v) {
    return v == verdict::pass ? "pass" : v == verdict::error ? "error" : "fail";
}

// The check's id in letters and digits ("stage1.hidden": "stage1hidden"), the only characters the
// reporter's runners input takes; a suffix keeps it apart from the ids already given.
std::string runner_id(const std::string& check_id, const std::string& suffix, std::set<std::string>& taken) {
    std::string base;
    for (const char c : check_id)
        if (std::isalnum(static_cast<unsigned char>(c))) base += c;
    base = (base.empty() ? "check" : base) + suffix;
    std::string id = base;
    for (int n = 2; !taken.insert(id).second; ++n) id = base + std::to_string(n);
    return id;
}

// A runner of one test: it scores the runner's whole maximum when its status is "pass", else 0.
// `runner_status` is the check's: the reporter marks the job failed when a runner's is "fail".
std::string runner_line(const std::string& id, const char* runner_status, const json& max_score,
                        const std::string& name, const char* test_status, const std::string& message) {
    json test;
    test["name"] = display::valid_utf8(name);
    test["status"] = test_status;
    test["score"] = std::string_view(test_status) == "pass" ? max_score : json(0);
    test["message"] = display::valid_utf8(message);
    test["line_no"] = 0;
    json j;
    j["version"] = 1;
    j["status"] = runner_status;
    j["max_score"] = max_score;
    j["tests"] = json::array({test});
    return id + " " + json_text(j, -1);
}

// A check's points in hundredths, so that its two parts add up to its maximum exactly.
struct check_points {
    double earned = 0, max = 0, lost = 0; // lost: the maximum of the lost part's runner
    bool split = false;                   // part of the points: two runners
};

check_points points_of(const check_result& c) {
    const long long earned = std::llround(c.points * 100), max = std::llround(c.max_points * 100);
    check_points p;
    p.earned = static_cast<double>(earned) / 100;
    p.max = static_cast<double>(max) / 100;
    p.lost = static_cast<double>(max - earned) / 100;
    p.split = earned > 0 && earned < max;
    return p;
}

// The reporter adds the runners' maxima up left to right in doubles. With the checks split, the sum
// must still be what the checks' maxima add up to, bit for bit, or this student's maximum would be
// recorded as 150.00000000000003 among everyone else's 150. Where the hundredths do not give that
// (a few cases in a hundred), each lost part is the difference itself instead (exact when the two
// sums are within a factor of two), or an ulp from it: its cell then shows 0.03999999999999989.
void keep_the_maximum(std::vector<check_points>& checks) {
    double whole = 0, split = 0;
    for (const check_points& c : checks) {
        whole += c.max;
        split = c.split ? split + c.earned + c.lost : split + c.max;
    }
    if (split == whole) return;
    double sum = 0;
    for (check_points& c : checks) {
        const double after = sum + c.max;
        if (c.split && sum + c.earned + c.lost != after) {
            const double after_earned = sum + c.earned;
            c.lost = after - after_earned;
            for (int step = 0; step < 4 && after_earned + c.lost != after; ++step)
                c.lost = std::nextafter(c.lost, after_earned + c.lost < after ? HUGE_VAL : -HUGE_VAL);
        }
        sum = after;
    }
}

} // namespace

std::string classroom_results(const grade_report& report) {
    std::vector<check_points> points;
    for (const check_result& c : report.checks) {
        check_points p = points_of(c);
        // Classroom's maximum is its runners' max_score summed (those of 0 left out): a bonus
        // stage's runner is worth what it earned, so that the bonus adds to the points and never
        // to what a student without it could have had.
        if (c.bonus) p.max = p.earned, p.lost = 0, p.split = false;
        points.push_back(p);
    }
    keep_the_maximum(points);
    std::string text;
    std::set<std::string> taken;
    for (std::size_t i = 0; i < report.checks.size(); ++i) {
        const check_result& c = report.checks[i];
        const check_points& p = points[i];
        // A failed bonus stage fails nobody's job: the reporter fails it for a runner's "fail".
        const char* verdict_status = c.bonus && c.outcome != verdict::error ? "pass" : status(c.outcome);
        const std::string message = check_summary(c);
        if (!p.split) {
            // All the points or none (a check worth 0 passes as its verdict says).
            const bool scores = p.max > 0 ? p.earned >= p.max : c.outcome == verdict::pass;
            text += runner_line(runner_id(c.id, "", taken), verdict_status, json_points(p.max), c.title,
                                scores ? "pass" : status(c.outcome), message);
            continue;
        }
        const double lost_points = points_of(c).lost; // in hundredths, for people
        const std::string of_max = display::format_points(p.max);
        text += runner_line(
            runner_id(c.id, "earned", taken), verdict_status, json_points(p.earned),
            tr("{0}: {1} of {2} points earned", {c.title, display::format_points(p.earned), of_max}), "pass",
            message);
        // json_points would round an adjusted maximum back to its hundredths.
        text += runner_line(
            runner_id(c.id, "lost", taken), verdict_status,
            p.lost == lost_points ? json_points(p.lost) : json(p.lost),
            tr("{0}: {1} of {2} points lost", {c.title, display::format_points(lost_points), of_max}),
            verdict_status, message);
    }
    return text;
}

std::string classroom_failure(const std::string& problem, double max_points) {
    return runner_line("grading", "error", json_points(std::round(max_points * 100) / 100), tr("Grading"),
                       "error", tr("The grader could not grade this submission: {0}", {problem}));
}

} // namespace grader
