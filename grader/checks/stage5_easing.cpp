// Stage 5. Easing. The slides ask for "some easing function, for example 3t^2 - 2t^3": any
// function that eases passes, graded on the properties an easing must have (checks/timing.hpp),
// sampled at 1,001 points of [0, 1]. One that slows at one end only gets half the points.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/timing.hpp"

namespace grader {

check_result check_stage5(const grading_context& context) {
    check_result result = start_check(context, "stage5", "Stage 5. Easing");
    const easing_answers got = ask_easing(context);
    if (!got.reply.ok) return errored(result, got.reply);
    if (!got.malformed.empty()) return errored(result, got.reply, got.malformed);

    const easing_analysis a = analyse_easing(got.parameters, got.values, context.config.tolerance.easing);
    if (a.identity)
        return failed(result, verdict::not_implemented, "not implemented yet: no easing, ease(t) returns t",
                      {});
    if (!a.known.empty()) result.notes.push_back("easing: " + a.known);
    if (a.valid()) {
        if (a.known.empty())
            result.notes.push_back("easing: a function of its own, which eases at both ends");
        return passed(result);
    }

    std::string diagnosis;
    std::vector<std::string> details;
    for (const easing_fault& f : a.faults) {
        diagnosis += (diagnosis.empty() ? "" : "; and ") + f.diagnosis;
        details.push_back(f.detail);
    }
    if (a.faults.empty()) {
        const std::string slope = "slope over [0, 0.01]: " + number(static_cast<float>(a.start_slope)) +
                                  ", over [0.99, 1]: " + number(static_cast<float>(a.end_slope)) +
                                  " (linear: 1)";
        if (!a.slows_at_start && !a.slows_at_end)
            diagnosis =
                "does not ease: it slows neither out of the current pose (near t = 0) nor into the next "
                "(near t = 1); try 3t^2 - 2t^3";
        else if (!a.slows_at_end)
            diagnosis = "does not slow into the next pose: near t = 1 it is as fast as linear or faster (an "
                        "ease-in only); an easing slows at both ends, e.g. 3t^2 - 2t^3";
        else
            diagnosis =
                "does not slow out of the current pose: near t = 0 it is as fast as linear or faster (an "
                "ease-out only); an easing slows at both ends, e.g. 3t^2 - 2t^3";
        details.push_back(slope);
        failed(result, verdict::fail, diagnosis, details);
        if (a.slows_at_start != a.slows_at_end) result.points = result.max_points / 2;
        return result;
    }
    return failed(result, verdict::fail, diagnosis, details);
}

} // namespace grader
