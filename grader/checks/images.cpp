// End to end: the student's whole pipeline (stages 1, 2, 4, 5 and the shader) rendered at the set
// times, against the reference's frames. Equivalent maths gives slightly different edges, so a
// pixel matches when it lies within the range of the reference's pixels in a small neighbourhood
// (as the Khronos conformance tests allow), give or take a tolerance per channel.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "model/byte_writer.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>

namespace grader {
namespace {

OIIO::ImageBuf to_buffer(const std::string& rgba, int width, int height) {
    OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, rgba.data());
    return buffer;
}

struct frame_comparison {
    long failing = 0; // pixels outside the neighbourhood's range by more than the tolerance
    double fraction = 0.0;
    OIIO::ImageBuf diff; // |student - reference|, brightened
};

frame_comparison compare_frame(const OIIO::ImageBuf& student, const OIIO::ImageBuf& reference,
                               const tolerances& tol) {
    const int window = 2 * tol.image_neighbourhood + 1;
    const OIIO::ImageBuf high = OIIO::ImageBufAlgo::dilate(reference, window, window);
    const OIIO::ImageBuf low = OIIO::ImageBufAlgo::erode(reference, window, window);
    // The student's pixel pulled into [low, high]: equal to it wherever it matches some neighbour.
    const OIIO::ImageBuf nearest = OIIO::ImageBufAlgo::max(OIIO::ImageBufAlgo::min(student, high), low);
    const auto stats = OIIO::ImageBufAlgo::compare(student, nearest, tol.image_channel, tol.image_channel);
    frame_comparison c;
    c.failing = static_cast<long>(stats.nfail);
    const auto& spec = student.spec();
    c.fraction = static_cast<double>(stats.nfail) / (static_cast<double>(spec.width) * spec.height);
    const float gain[4] = {4.f, 4.f, 4.f, 0.f}, opaque[4] = {0.f, 0.f, 0.f, 1.f};
    c.diff = OIIO::ImageBufAlgo::mad(OIIO::ImageBufAlgo::absdiff(student, reference),
                                     OIIO::cspan<float>(gain), OIIO::cspan<float>(opaque));
    return c;
}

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
        if (got.status == reply_status::shader_error) {
            task_reply shader = got;
            shader.problem = "the shader does not compile or link (see stage 3)";
            return errored(result, shader);
        }
        return errored(result, got);
    }
    const std::size_t frame_bytes = static_cast<std::size_t>(w) * h * 4;
    if (got.payload.size() != frame_bytes * times.size()) {
        task_reply bad = got;
        bad.problem = "sent images of the wrong size";
        return errored(result, bad);
    }

    const std::filesystem::path dir = context.out_dir / "images";
    std::filesystem::create_directories(dir);
    int matching = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const OIIO::ImageBuf student = to_buffer(got.payload.substr(k * frame_bytes, frame_bytes), w, h);
        const OIIO::ImageBuf reference = to_buffer(want.payload.substr(k * frame_bytes, frame_bytes), w, h);
        const frame_comparison c = compare_frame(student, reference, context.config.tolerance);
        const std::string name = time_name(times[k]);
        student.write((dir / ("student_" + name + ".png")).string());
        reference.write((dir / ("reference_" + name + ".png")).string());
        c.diff.write((dir / ("diff_" + name + ".png")).string());
        if (c.fraction <= context.config.tolerance.image_failing_fraction) {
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
