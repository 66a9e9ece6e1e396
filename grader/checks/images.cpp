// End to end: the student's whole pipeline (stages 1, 2, 4, 5 and the shader) rendered at the set
// times, against the reference's frames. Equivalent maths gives slightly different edges, so a
// pixel matches when it lies within the range of the reference's pixels in a small neighbourhood
// (as the Khronos conformance tests allow), give or take a tolerance per channel.
// Where the student took another valid pose rate or easing than the reference's (the slides leave
// both open), the reference is drawn with the student's: a choice the slides allow costs nothing.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/timing.hpp"
#include "images/image_plugin.hpp"
#include "model/byte_writer.hpp"
#include "runner/wire.hpp"

#include <cmath>
#include <cstdio>

namespace grader {
namespace {

std::string time_name(float t) {
    char text[32];
    std::snprintf(text, sizeof text, "t_%.3f", static_cast<double>(t));
    return text;
}

struct drawn_frame {
    pose_blend blend;
    float eased = 0;
    const unsigned char* rgba = nullptr;
};

std::vector<drawn_frame> read_frames(const std::string& payload, std::size_t count, std::size_t frame_bytes) {
    wire_reader in(payload);
    std::vector<drawn_frame> frames(count);
    for (drawn_frame& f : frames) {
        f.blend.current = in.i32(), f.blend.next = in.i32(), f.blend.t = in.f32(), f.eased = in.f32();
        const std::string_view pixels = in.view(frame_bytes);
        f.rgba = reinterpret_cast<const unsigned char*>(pixels.data());
    }
    in.expect_end();
    return frames;
}

// The student's choices, where they are valid ones: the rate (1 when it is not one) and whether
// the reference should take the student's eased parameter.
struct student_choices {
    double rate = 1;
    bool own_easing = false;
    std::vector<std::string> notes;
};

student_choices choices(const grading_context& context) {
    student_choices c;
    const float tol = context.config.tolerance.parameter;
    const int pose_count = static_cast<int>(context.human.poses.size());
    const rate_answers rate = ask_rate(context, pose_count);
    if (rate.reply.ok && rate.malformed.empty()) {
        const pose_rate r = find_pose_rate(rate.times, rate.blends, pose_count, tol);
        if (r.constant && r.rate != 1) {
            c.rate = r.rate;
            c.notes.push_back("the reference was drawn at the student's pose rate, " + describe_rate(r.rate));
        }
    }
    const easing_answers easing = ask_easing(context);
    if (!easing.reply.ok || !easing.malformed.empty()) return c;
    const easing_analysis a =
        analyse_easing(easing.parameters, easing.values, context.config.tolerance.easing);
    if (!a.valid()) return c;
    // The same easing as the reference's needs no special frames (and keeps its cached ones).
    const task_reply own = context.reference.run(task::ease, easing_request(easing.parameters));
    if (!own.ok) throw grader_error("the reference failed stage 5: " + own.problem);
    wire_reader in(own.payload);
    for (float value : easing.values)
        if (std::abs(in.f32() - value) > context.config.tolerance.easing) {
            c.own_easing = true;
            c.notes.push_back("the reference was drawn with the student's easing" +
                              (a.known.empty() ? std::string() : " (" + a.known + ")"));
            break;
        }
    return c;
}

void put_frame(fw::byte_writer& request, float time, double rate, int pose_count,
               const drawn_frame* student) {
    if (rate == 1 && !student) {
        request.u32(static_cast<std::uint32_t>(frame_kind::at_time)), request.f32(time);
        return;
    }
    const pose_blend b = blend_at(rate, time, pose_count);
    request.u32(static_cast<std::uint32_t>(student ? frame_kind::at_eased_blend : frame_kind::at_blend));
    request.i32(b.current), request.i32(b.next), request.f32(b.t);
    if (student) request.f32(student->eased);
}

} // namespace

check_result check_images(const grading_context& context) {
    check_result result = start_check(context, "images", "Images: the whole animation");
    const int w = context.config.image_width, h = context.config.image_height;
    const int pose_count = static_cast<int>(context.human.poses.size());
    const std::vector<float>& times = context.config.image_times;
    const std::size_t frame_bytes = static_cast<std::size_t>(w) * h * 4;

    fw::byte_writer student_request;
    student_request.i32(w), student_request.i32(h);
    student_request.u32(static_cast<std::uint32_t>(times.size()));
    for (float t : times) put_frame(student_request, t, 1, pose_count, nullptr);
    const task_reply got = context.student.run(task::frames, student_request.data());
    if (!got.ok) {
        if (got.status == reply_status::shader_error)
            return errored(result, got, "the shader does not compile or link (see stage 3)");
        return errored(result, got);
    }
    std::vector<drawn_frame> student_frames;
    try {
        student_frames = read_frames(got.payload, times.size(), frame_bytes);
    } catch (const wire_error&) {
        return errored(result, got, "sent images of the wrong size");
    }

    const student_choices chosen = choices(context);
    result.notes = chosen.notes;
    fw::byte_writer reference_request;
    reference_request.i32(w), reference_request.i32(h);
    reference_request.u32(static_cast<std::uint32_t>(times.size()));
    for (std::size_t k = 0; k < times.size(); ++k) {
        // The student's eased value belongs to the parameter at the student's rate; where its
        // choose_poses went elsewhere, the reference eases that parameter itself.
        const pose_blend b = blend_at(chosen.rate, times[k], pose_count);
        const bool same_t = std::abs(student_frames[k].blend.t - b.t) <=
                            parameter_tolerance(chosen.rate, times[k], context.config.tolerance.parameter);
        put_frame(reference_request, times[k], chosen.rate, pose_count,
                  chosen.own_easing && same_t ? &student_frames[k] : nullptr);
    }
    const task_reply want = context.reference.run(task::frames, reference_request.data());
    if (!want.ok) throw grader_error("the reference failed to render: " + want.problem);
    const std::vector<drawn_frame> reference_frames = read_frames(want.payload, times.size(), frame_bytes);

    const std::filesystem::path dir = context.out_dir / "images";
    std::filesystem::create_directories(dir);
    const grader_compare_frame_fn compare = image_comparison();
    const tolerances& tol = context.config.tolerance;
    int matching = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const std::string name = time_name(times[k]);
        grader_frame_comparison c{};
        char error[512] = "";
        if (compare(student_frames[k].rgba, reference_frames[k].rgba, w, h, tol.image_neighbourhood,
                    tol.image_channel, (dir / ("student_" + name + ".png")).c_str(),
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
