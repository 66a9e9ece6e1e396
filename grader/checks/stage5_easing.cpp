// Stage 5. Easing: ease sampled over [0, 1], and at the parameters the set times give.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "runner/wire.hpp"

#include <cmath>

namespace grader {

check_result check_stage5(const grading_context& context) {
    check_result result = start_check(context, "stage5", "Stage 5. Easing");
    std::vector<float> samples;
    for (int i = 0; i <= 20; ++i) samples.push_back(static_cast<float>(i) / 20.f);
    for (float time : context.config.times) samples.push_back(time - std::floor(time));
    fw::byte_writer request;
    request.u32(static_cast<std::uint32_t>(samples.size()));
    for (float t : samples) request.f32(t);

    const task_reply want = context.reference.run(task::ease, request.data());
    if (!want.ok) throw grader_error("the reference failed stage 5: " + want.problem);
    const task_reply got = context.student.run(task::ease, request.data());
    if (!got.ok) return errored(result, got);

    std::vector<float> expected, actual;
    try {
        wire_reader e(want.payload), a(got.payload);
        for (std::size_t i = 0; i < samples.size(); ++i)
            expected.push_back(e.f32()), actual.push_back(a.f32());
        a.expect_end();
    } catch (const wire_error& e) {
        return errored(result, got, std::string("sent a malformed reply: ") + e.what());
    }

    const float tol = context.config.tolerance.easing;
    bool identity = true, matches = true;
    std::size_t first = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        identity &= std::abs(actual[i] - samples[i]) <= tol;
        const bool ok = std::abs(actual[i] - expected[i]) <= tol;
        if (!ok && matches) first = i;
        matches &= ok;
    }
    if (matches) return passed(result);
    if (identity)
        return failed(result, verdict::not_implemented, "not implemented yet: no easing, ease(t) returns t",
                      {});

    std::string diagnosis = "a different easing: expected 3t^2 - 2t^3 (smoothstep)";
    if (std::abs(actual[0]) > tol || std::abs(actual[20] - 1.f) > tol)
        diagnosis = "the easing must keep the ends: ease(0) = 0 and ease(1) = 1";
    return failed(result, verdict::fail, diagnosis,
                  {"first wrong: ease(" + number(samples[first]) + ")", "expected " + number(expected[first]),
                   "got      " + number(actual[first]), "tolerance: " + number(tol)});
}

} // namespace grader
