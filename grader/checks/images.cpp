// End to end: the student's whole pipeline (stages 1, 2, 4, 5 and the shader) rendered at the set
// times, against the reference's frames. Equivalent maths gives slightly different edges, so a
// pixel matches when it lies within the range of the reference's pixels in a small neighbourhood
// (as the Khronos conformance tests allow), give or take a tolerance per channel.
// Where the student took another valid pose rate or easing than the reference's (the slides leave
// both open), the student's frames are drawn at the reference's moments: a choice the slides allow
// costs nothing, and the reference's frames are the same for every student.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "checks/timing.hpp"
#include "images/image_plugin.hpp"
#include "messages/translate.hpp"
#include "model/byte_writer.hpp"
#include "runner/wire.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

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

// The student's choices, where they are other valid ones than the reference's: then the student's
// frames are drawn at the reference's moments, so that a choice the slides allow costs nothing.
struct student_choices {
    bool other_rate = false; // a constant pose rate, not the reference's 1 pose per time unit
    bool own_easing = false; // a valid easing, not the reference's
    // A constant pose rate other than 1, with a mistake in choose_poses that stage 4 names (a pose
    // count written into the code, ...): the student's frames are drawn at the poses and t that
    // its choose_poses gives at time / rate, the reference's moment at the student's rate, so that
    // the mistake costs the frames it would cost at the reference's rate, and the rate none.
    double mistaken_rate = 0;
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
            c.other_rate = true;
            c.notes.push_back(
                tr("another valid pose rate (stage 4): the frames are drawn at the reference's poses and t"));
        }
        const std::vector<rate_candidate> mistaken =
            candidate_rates(rate.times, rate.blends, pose_count, tol);
        if (!r.constant && !mistaken.empty() && mistaken.front().rate != 1) {
            c.mistaken_rate = mistaken.front().rate;
            c.notes.push_back(
                tr("another valid pose rate ({0}) with a mistake in choose_poses (stage 4): the "
                   "frames are drawn at the poses and t it chooses at time / rate",
                   {describe_rate(c.mistaken_rate)}));
        }
    }
    const easing_answers easing = ask_easing(context);
    if (!easing.reply.ok || !easing.malformed.empty()) return c;
    const easing_analysis a =
        analyse_easing(easing.parameters, easing.values, context.config.tolerance.easing,
                       ask_known_easings(context.reference, easing.parameters));
    if (!a.valid()) return c;
    const task_reply own = context.reference.run(task::ease, easing_request(easing.parameters));
    if (!own.ok) throw grader_error(tr("the reference failed stage 5: {0}", {own.problem}));
    wire_reader in(own.payload);
    for (float value : easing.values)
        if (std::abs(in.f32() - value) > context.config.tolerance.easing) {
            c.own_easing = true;
            c.notes.push_back(
                tr("another valid easing (stage 5): the frames are drawn with the reference's eased t"));
            break;
        }
    return c;
}

// What the student's choose_poses gives at each time / mistaken_rate; none without one.
std::vector<pose_blend> mistaken_moments(const grading_context& context, const student_choices& chosen,
                                         const std::vector<float>& times) {
    if (chosen.mistaken_rate == 0) return {};
    std::vector<float> scaled;
    for (float t : times) scaled.push_back(static_cast<float>(t / chosen.mistaken_rate));
    const rate_answers a = ask_choose(context, static_cast<int>(context.human.poses.size()), scaled);
    if (!a.reply.ok || !a.malformed.empty()) return {};
    return a.blends;
}

// What is wrong with the poses and parameter a frame was drawn at, in the student's terms, or
// empty: a pose the model does not have (the runner then draws nothing), a t that is no number in
// [0, 1], an eased t that is no number. Only the student's own answers can be wrong (the reference's
// poses and t, drawn where the student chose another valid rate, are the reference's).
std::string answer_problem(const drawn_frame& f, int pose_count) {
    const pose_blend& b = f.blend;
    for (const int index : {b.current, b.next})
        if (index < 0 || index >= pose_count)
            return tr("choose_poses gave pose {0}, but the poses are 0 to {1} (current {2}, next {3}): wrap "
                      "around with % pose_count",
                      {std::to_string(index), std::to_string(pose_count - 1), std::to_string(b.current),
                       std::to_string(b.next)});
    if (!std::isfinite(b.t) || b.t < 0 || b.t > 1)
        return tr("choose_poses gave t {0}: t must lie in [0, 1]", {number(b.t)});
    if (!std::isfinite(f.eased))
        return tr("ease({0}) gave {1}, which is not a number", {number(b.t), number(f.eased)});
    return "";
}

bool drawn(const drawn_frame& f, int pose_count) {
    return f.blend.current >= 0 && f.blend.current < pose_count && f.blend.next >= 0 &&
           f.blend.next < pose_count;
}

// At a set time as the student's program draws it; or, where the student chose another valid rate
// or easing, at the reference's poses and t (eased by the student's own easing unless that is the
// valid other one). With a mistaken rate, at the student's `moment` where it is not the reference's.
void put_frame(fw::byte_writer& request, float time, const student_choices& chosen,
               const drawn_frame& reference, const pose_blend* moment, int pose_count, float tol) {
    if (moment) {
        const pose_blend want = expected_blend(1, time, pose_count, *moment, tol);
        if (moment->current != want.current || moment->next != want.next ||
            std::abs(moment->t - want.t) > parameter_tolerance(chosen.mistaken_rate, time, tol)) {
            request.u32(static_cast<std::uint32_t>(frame_kind::at_blend));
            request.i32(moment->current), request.i32(moment->next), request.f32(moment->t);
            return;
        }
    }
    if (!chosen.other_rate && !chosen.own_easing && !moment) {
        request.u32(static_cast<std::uint32_t>(frame_kind::at_time)), request.f32(time);
        return;
    }
    request.u32(
        static_cast<std::uint32_t>(chosen.own_easing ? frame_kind::at_eased_blend : frame_kind::at_blend));
    request.i32(reference.blend.current), request.i32(reference.blend.next), request.f32(reference.blend.t);
    if (chosen.own_easing) request.f32(reference.eased);
}

// The animation strip of the HTML report: the reference's whole cycle (one pose per time unit, so
// as many units as poses), small. Graded nowhere; drawn for people to see the motion side by side.
constexpr int strip_frames = 12, strip_size = 96;

std::vector<strip_picture> draw_strip(const grading_context& context, const student_choices& chosen,
                                      grader_compare_frame_fn compare) {
    const float cycle = static_cast<float>(context.human.poses.size());
    std::vector<float> times;
    for (int k = 0; k < strip_frames; ++k) times.push_back(cycle * static_cast<float>(k) / strip_frames);
    fw::byte_writer reference_request;
    reference_request.i32(strip_size), reference_request.i32(strip_size);
    reference_request.u32(static_cast<std::uint32_t>(times.size()));
    for (float t : times)
        reference_request.u32(static_cast<std::uint32_t>(frame_kind::at_time)), reference_request.f32(t);
    const std::size_t frame_bytes = static_cast<std::size_t>(strip_size) * strip_size * 4;
    const task_reply want = context.reference.run(task::frames, reference_request.data());
    if (!want.ok) throw grader_error(tr("the reference failed to render: {0}", {want.problem}));
    const std::vector<drawn_frame> reference = read_frames(want.payload, times.size(), frame_bytes);
    fw::byte_writer student_request;
    student_request.i32(strip_size), student_request.i32(strip_size);
    student_request.u32(static_cast<std::uint32_t>(times.size()));
    const std::vector<pose_blend> moments = mistaken_moments(context, chosen, times);
    for (std::size_t k = 0; k < times.size(); ++k)
        put_frame(student_request, times[k], chosen, reference[k], moments.empty() ? nullptr : &moments[k],
                  static_cast<int>(context.human.poses.size()), context.config.tolerance.parameter);
    const task_reply got = context.student.run(task::frames, student_request.data());
    std::vector<drawn_frame> student;
    try {
        if (got.ok) student = read_frames(got.payload, times.size(), frame_bytes);
    } catch (const wire_error&) {
    }
    if (student.empty()) return {}; // the set times' frames already say what went wrong
    // One picture of all the frames side by side for each program (a sprite sheet the page steps
    // through): three files to write instead of three per frame.
    const std::size_t row = static_cast<std::size_t>(strip_size) * 4, sheet_row = row * times.size();
    std::vector<unsigned char> student_sheet(sheet_row * strip_size), reference_sheet(student_sheet.size());
    for (std::size_t k = 0; k < times.size(); ++k)
        for (int y = 0; y < strip_size; ++y) {
            std::memcpy(&student_sheet[y * sheet_row + k * row], student[k].rgba + y * row, row);
            std::memcpy(&reference_sheet[y * sheet_row + k * row], reference[k].rgba + y * row, row);
        }
    const std::filesystem::path dir = context.out_dir / "images";
    grader_frame_comparison c{};
    char error[512] = "";
    if (compare(student_sheet.data(), reference_sheet.data(), strip_size * strip_frames, strip_size, 0, 0,
                (dir / "strip_student.png").c_str(), (dir / "strip_reference.png").c_str(),
                (dir / "strip_diff.png").c_str(), &c, error, sizeof error) != 0)
        throw grader_error(error);
    std::vector<strip_picture> strip;
    for (std::size_t k = 0; k < times.size(); ++k)
        strip.push_back({times[k], "images/strip_reference.png", "images/strip_student.png"});
    return strip;
}

} // namespace

check_result check_images(const grading_context& context) {
    check_result result = start_check(context, "images", tr("Images: the whole animation"));
    const int w = context.config.image_width, h = context.config.image_height;
    const std::vector<float>& times = context.config.image_times;
    const std::size_t frame_bytes = static_cast<std::size_t>(w) * h * 4;

    // The reference's frames, at the set times as its own program draws them: the same request
    // for every student, so that the student kit's golden data holds them.
    fw::byte_writer reference_request;
    reference_request.i32(w), reference_request.i32(h);
    reference_request.u32(static_cast<std::uint32_t>(times.size()));
    for (float t : times)
        reference_request.u32(static_cast<std::uint32_t>(frame_kind::at_time)), reference_request.f32(t);
    const task_reply want = context.reference.run(task::frames, reference_request.data());
    if (!want.ok) throw grader_error(tr("the reference failed to render: {0}", {want.problem}));
    const std::vector<drawn_frame> reference_frames = read_frames(want.payload, times.size(), frame_bytes);

    const student_choices chosen = choices(context);
    result.notes = chosen.notes;
    fw::byte_writer student_request;
    student_request.i32(w), student_request.i32(h);
    student_request.u32(static_cast<std::uint32_t>(times.size()));
    const std::vector<pose_blend> moments = mistaken_moments(context, chosen, times);
    for (std::size_t k = 0; k < times.size(); ++k)
        put_frame(student_request, times[k], chosen, reference_frames[k],
                  moments.empty() ? nullptr : &moments[k], static_cast<int>(context.human.poses.size()),
                  context.config.tolerance.parameter);
    const task_reply got = context.student.run(task::frames, student_request.data());
    if (!got.ok) {
        if (got.status == reply_status::shader_error)
            return errored(result, got, tr("the shader does not compile or link (see stage 3)"));
        return errored(result, got);
    }
    std::vector<drawn_frame> student_frames;
    try {
        student_frames = read_frames(got.payload, times.size(), frame_bytes);
    } catch (const wire_error&) {
        return errored(result, got, tr("sent images of the wrong size"));
    }

    const std::filesystem::path dir = context.out_dir / "images";
    std::filesystem::create_directories(dir);
    const grader_compare_frame_fn compare = image_comparison();
    const tolerances& tol = context.config.tolerance;
    const int pose_count = static_cast<int>(context.human.poses.size());
    std::string first_problem; // what the student's code answered that cannot be drawn right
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
        const bool matches = c.fraction <= tol.image_failing_fraction;
        result.frames.push_back({times[k], "images/reference_" + name + ".png",
                                 "images/student_" + name + ".png", "images/diff_" + name + ".png",
                                 c.fraction, matches});
        if (matches) {
            ++matching;
            continue;
        }
        const std::string problem = answer_problem(student_frames[k], pose_count);
        if (first_problem.empty() && !problem.empty())
            first_problem = tr("at time {0}: {1}", {number(times[k]), problem});
        if (!drawn(student_frames[k], pose_count))
            result.details.push_back(tr("time {0}: nothing drawn: {1}", {number(times[k]), problem}));
        else
            result.details.push_back(tr("time {0}: {1} pixels ({2}%) differ; see images/diff_{3}.png",
                                        {number(times[k]), std::to_string(c.failing),
                                         number(static_cast<float>(100.0 * c.fraction)), name}));
        if (drawn(student_frames[k], pose_count) && !problem.empty())
            result.details.push_back(tr("at time {0}: {1}", {number(times[k]), problem}));
    }
    if (context.config.animation_strip && !context.config.hidden_inputs)
        result.strip = draw_strip(context, chosen, compare);
    if (matching == static_cast<int>(times.size())) return passed(result);
    result.outcome = verdict::fail;
    result.points = result.max_points * matching / static_cast<double>(times.size());
    result.diagnosis = tr("{0} of {1} frames differ from the reference's",
                          {std::to_string(times.size() - matching), std::to_string(times.size())});
    if (!first_problem.empty()) result.diagnosis += "; " + first_problem;
    return result;
}

} // namespace grader
