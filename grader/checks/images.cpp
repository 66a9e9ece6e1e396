// End to end: the student's whole pipeline (stages 1, 2, 4, 5 and the shader) rendered at the set
// times, against the reference's frames. Equivalent maths gives slightly different edges, so a
// pixel matches when it lies within the range of the reference's pixels in a small neighbourhood
// (as the Khronos conformance tests allow), give or take a tolerance per channel.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/image_plugin.hpp"
#include "model/byte_writer.hpp"

#include <cstdio>

namespace grader {
namespace {

std::string time_name(float t) {
    char text[32];
    std::snprintf(text, sizeof text, "t_%.3f", static_cast<double>(t));
    return text;
}

} // namespace

check_result check_images(const grading_context& context) {
    check_result result = start_check(context, "images", "Images: the whole animation");
    const int w = context.config.image_width, h = context.config.image_height;
    const std::vector<float>& times = context.config.image_times;
    fw::byte_writer request;
    request.i32(w), request.i32(h);
    request.u32(static_cast<std::uint32_t>(times.size()));
    for (float t : times) request.f32(t);

    const task_reply want = context.reference.run(task::frames, request.data());
    if (!want.ok) throw grader_error("the reference failed to render: " + want.problem);
    const task_reply got = context.student.run(task::frames, request.data());
    if (!got.ok) {
        if (got.status == reply_status::shader_error)
            return errored(result, got, "the shader does not compile or link (see stage 3)");
        return errored(result, got);
    }
    const std::size_t frame_bytes = static_cast<std::size_t>(w) * h * 4;
    if (got.payload.size() != frame_bytes * times.size()) {
        return errored(result, got, "sent images of the wrong size");
    }

    const std::filesystem::path dir = context.out_dir / "images";
    std::filesystem::create_directories(dir);
    const grader_compare_frame_fn compare = image_comparison();
    const tolerances& tol = context.config.tolerance;
    int matching = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const std::string name = time_name(times[k]);
        const auto frame = [&](const std::string& payload) {
            return reinterpret_cast<const unsigned char*>(payload.data()) + k * frame_bytes;
        };
        grader_frame_comparison c{};
        char error[512] = "";
        if (compare(frame(got.payload), frame(want.payload), w, h, tol.image_neighbourhood, tol.image_channel,
                    (dir / ("student_" + name + ".png")).c_str(),
                    (dir / ("reference_" + name + ".png")).c_str(), (dir / ("diff_" + name + ".png")).c_str(),
                    &c, error, sizeof error) != 0)
            throw grader_error(error);
        if (c.fraction <= tol.image_failing_fraction) {
            ++matching;
            continue;
        }
        result.details.push_back("time " + number(times[k]) + ": " + std::to_string(c.failing) + " pixels (" +
                                 number(static_cast<float>(100.0 * c.fraction)) +
                                 "%) differ; see images/diff_" + name + ".png");
    }
    if (matching == static_cast<int>(times.size())) return passed(result);
    result.outcome = verdict::fail;
    result.points = result.max_points * matching / static_cast<double>(times.size());
    result.diagnosis = std::to_string(times.size() - matching) + " of " + std::to_string(times.size()) +
                       " frames differ from the reference's";
    return result;
}

} // namespace grader
