#include "core/report.hpp"

#include <algorithm>
#include <numeric>

namespace grader {

const char* to_string(verdict v) {
    switch (v) {
    case verdict::pass:
        return "pass";
    case verdict::fail:
        return "fail";
    case verdict::not_implemented:
        return "not implemented";
    case verdict::error:
        return "error";
    }
    // A value cast from a bad integer: say so rather than read past the switch.
    return "error";
}

std::string model_summary::text() const {
    return folder + " (" + std::to_string(bones) + " bones, " + std::to_string(poses) + " poses, " +
           std::to_string(vertices) + " vertices)";
}

double grade_report::points() const {
    return std::accumulate(checks.begin(), checks.end(), 0.0,
                           [](double sum, const check_result& c) { return sum + c.points; });
}

double grade_report::max_points() const {
    return std::accumulate(checks.begin(), checks.end(), 0.0,
                           [](double sum, const check_result& c) { return sum + c.max_points; });
}

// An empty report means nothing was graded (the grader itself broke), which must not read as success.
bool grade_report::all_passed() const {
    return !checks.empty() && std::all_of(checks.begin(), checks.end(),
                                          [](const check_result& c) { return c.outcome == verdict::pass; });
}

} // namespace grader

namespace grader {

std::string hidden_summary::text() const {
    auto count = [](std::size_t n, const std::string& what) {
        return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    std::string t = "seed " + std::to_string(seed) + ", " +
                    count(static_cast<std::size_t>(random_poses), "random pose") + ", " +
                    count(times.size(), "set time") + ", " + count(image_times.size(), "image time");
    for (std::size_t k = 0; k < models.size(); ++k) t += (k == 0 ? "; also on " : ", ") + models[k];
    return t;
}

} // namespace grader
