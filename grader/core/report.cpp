#include "core/report.hpp"

#include "messages/translate.hpp"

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

const char* to_string(error_cause c) {
    switch (c) {
    case error_cause::grader:
        return "grader";
    case error_cause::machine:
        return "machine";
    case error_cause::submission:
        return "submission";
    case error_cause::none:
        break;
    }
    return "";
}

std::string model_summary::text() const {
    return folder + " (" + plural(bones, "{0} bone|{0} bones") + ", " + plural(poses, "{0} pose|{0} poses") +
           ", " + plural(vertices, "{0} vertex|{0} vertices") + ")";
}

double grade_report::points() const {
    return std::accumulate(checks.begin(), checks.end(), 0.0,
                           [](double sum, const check_result& c) { return sum + c.points; });
}

double grade_report::max_points() const {
    return std::accumulate(checks.begin(), checks.end(), 0.0, [](double sum, const check_result& c) {
        return c.bonus ? sum : sum + c.max_points;
    });
}

// An empty report means nothing was graded (the grader itself broke), which must not read as success.
bool grade_report::all_passed() const {
    return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const check_result& c) {
        return c.bonus || c.outcome == verdict::pass;
    });
}

} // namespace grader

namespace grader {

std::string hidden_summary::text() const {
    const auto n = [](std::size_t size) { return static_cast<long long>(size); };
    std::string t = tr("seed {0}", {std::to_string(seed)}) + ", " +
                    plural(random_poses, "{0} random pose|{0} random poses") + ", " +
                    plural(n(times.size()), "{0} set time|{0} set times") + ", " +
                    plural(n(image_times.size()), "{0} image time|{0} image times");
    for (std::size_t k = 0; k < models.size(); ++k)
        t += k == 0 ? tr("; also on {0}", {models[k]}) : ", " + models[k];
    return t;
}

} // namespace grader
