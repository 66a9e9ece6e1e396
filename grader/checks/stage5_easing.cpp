// Stage 5. Easing. The slides ask for "some easing function, for example 3t^2 - 2t^3": any
// function that eases passes, graded on the properties an easing must have (checks/timing.hpp),
// sampled at 1,001 points of [0, 1]. One that slows at one end only gets half the points.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/timing.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <algorithm>
#include <array>

namespace grader {
namespace {

// The student's easing over the reference's, at about 200 of the parameters in [0, 1] in order: what
// the HTML report plots. Empty when the reference's values cannot be had.
sampled_curve easing_curve(const grading_context& context, const easing_answers& got) {
    const task_reply own = context.reference.run(task::ease, easing_request(got.parameters));
    if (!own.ok) return {};
    wire_reader in(own.payload);
    std::vector<std::array<float, 3>> points; // x, reference, student
    for (std::size_t k = 0; k < got.parameters.size(); ++k) {
        const float reference = in.f32();
        if (got.parameters[k] >= 0 && got.parameters[k] <= 1)
            points.push_back({got.parameters[k], reference, got.values[k]});
    }
    std::sort(points.begin(), points.end());
    sampled_curve curve;
    const std::size_t step = std::max<std::size_t>(1, points.size() / 200);
    for (std::size_t k = 0; k < points.size(); k += step) {
        curve.x.push_back(points[k][0]), curve.reference.push_back(points[k][1]);
        curve.student.push_back(points[k][2]);
    }
    if (!points.empty() && curve.x.back() != points.back()[0]) // the end, t = 1, always
        curve.x.push_back(points.back()[0]), curve.reference.push_back(points.back()[1]),
            curve.student.push_back(points.back()[2]);
    return curve;
}

} // namespace

check_result check_stage5(const grading_context& context) {
    check_result result = start_check(context, "stage5", tr("Stage 5. Easing"));
    const easing_answers got = ask_easing(context);
    if (!got.reply.ok) return errored(result, got.reply);
    if (!got.malformed.empty()) return errored(result, got.reply, got.malformed);
    result.curve = easing_curve(context, got);

    const easing_analysis a = analyse_easing(got.parameters, got.values, context.config.tolerance.easing,
                                             ask_known_easings(context.reference, got.parameters));
    if (a.identity)
        return failed(result, verdict::not_implemented,
                      tr("not implemented yet: no easing, ease(t) returns t"), {});
    // The known easing's name is the slides' term (smoothstep, ...): it stays as it is.
    if (!a.known.empty()) result.notes.push_back(tr("easing: {0}", {a.known}));
    if (a.valid()) {
        if (a.known.empty())
            result.notes.push_back(tr("easing: a function of its own, which eases at both ends"));
        return passed(result);
    }

    std::string diagnosis;
    std::vector<std::string> details;
    for (const easing_fault& f : a.faults) {
        diagnosis = diagnosis.empty() ? f.diagnosis : tr("{0}; and {1}", {diagnosis, f.diagnosis});
        details.push_back(f.detail);
    }
    if (a.faults.empty()) {
        const std::string slope =
            tr("slope over [0, 0.01]: {0}, over [0.99, 1]: {1} (linear: 1)",
               {number(static_cast<float>(a.start_slope)), number(static_cast<float>(a.end_slope))});
        if (!a.slows_at_start && !a.slows_at_end)
            diagnosis =
                tr("does not ease: it slows neither out of the current pose (near t = 0) nor into the next "
                   "(near t = 1); try 3t^2 - 2t^3");
        else if (!a.slows_at_end)
            diagnosis =
                tr("does not slow into the next pose: near t = 1 it is as fast as linear or faster (an "
                   "ease-in only); an easing slows at both ends, e.g. 3t^2 - 2t^3");
        else
            diagnosis =
                tr("does not slow out of the current pose: near t = 0 it is as fast as linear or faster (an "
                   "ease-out only); an easing slows at both ends, e.g. 3t^2 - 2t^3");
        details.push_back(slope);
        failed(result, verdict::fail, diagnosis, details);
        if (a.slows_at_start != a.slows_at_end) result.points = result.max_points / 2;
        return result;
    }
    return failed(result, verdict::fail, diagnosis, details);
}

} // namespace grader
