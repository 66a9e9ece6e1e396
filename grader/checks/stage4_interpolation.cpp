// Stage 4. Interpolation: choose_poses at the set times, then interpolate on single bones.
// Half the points each.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "runner/wire.hpp"
#include "stages.hpp" // the types only: the student's functions run in the child

#include <algorithm>
#include <cmath>

namespace grader {
namespace {

constexpr int pose_count = 6;

std::vector<pose_blend> read_blends(const std::string& payload, std::size_t n) {
    wire_reader in(payload);
    std::vector<pose_blend> result(n);
    for (pose_blend& b : result) b.current = in.i32(), b.next = in.i32(), b.t = in.f32();
    in.expect_end();
    return result;
}

std::string describe(const pose_blend& b) {
    return "current " + std::to_string(b.current) + ", next " + std::to_string(b.next) + ", t " + number(b.t);
}

// Why a choice is wrong, in the student's terms; empty when it matches.
std::string choice_diagnosis(const pose_blend& want, const pose_blend& got, float time, float tol) {
    const bool t_ok = std::abs(want.t - got.t) <= tol;
    if (got.current == want.current && got.next == want.next && t_ok) return {};
    if (got.current >= pose_count || got.next >= pose_count || got.current < 0 || got.next < 0)
        return "no wrap-around after the last pose: at time " + number(time) +
               " the poses must be taken modulo " + std::to_string(pose_count);
    if (got.current == want.current && got.next == want.next && std::abs(want.t - (1.f - got.t)) <= tol)
        return "the parameter is reversed: t should grow from 0 at the current pose to 1 at the next";
    if (got.current == want.current && got.next != want.next && t_ok)
        return "the next pose is wrong: next = (current + 1), wrapping to 0 after the last pose";
    if (got.current == 0 && got.next == 0)
        return "always pose 0: compute the current pose from the time, e.g. floor(time)";
    return "the pose or parameter chosen differs from the reference's";
}

struct interpolation_case {
    bone_pose a, b;
    float t;
};

glm::quat turn(float degrees, glm::vec3 axis) {
    return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// Pairs that tell slerp from lerp and nlerp (120 degrees apart), the short way from the long one
// (a negative dot product), plus every bone of each consecutive pair of the model's poses.
std::vector<interpolation_case> interpolation_cases(const model& m) {
    std::vector<interpolation_case> cases{
        {{turn(0, {0, 0, 1}), 1.f, {0, 0, 0}}, {turn(120, {0, 0, 1}), 2.f, {1, 2, 3}}, 0.25f},
        {{turn(10, {1, 1, 0}), 0.8f, {0, 1, 0}}, {turn(130, {1, 1, 0}), 1.2f, {0, 0, 1}}, 0.6f},
        {{turn(170, {0, 1, 0}), 1.f, {0, 0, 0}}, {-turn(200, {0, 1, 0}), 1.f, {0, 0, 0}}, 0.5f},
        {{turn(20, {1, 0, 0}), 1.f, {0, 0, 0}}, {-turn(100, {1, 0, 0}), 1.f, {0, 0, 0}}, 0.3f},
    };
    for (std::size_t k = 0; k < m.poses.size(); ++k)
        for (std::size_t i = 0; i < m.bones.size(); ++i)
            cases.push_back({m.poses[k][i], m.poses[(k + 1) % m.poses.size()][i], 0.35f});
    return cases;
}

bone_pose with_rotation(const interpolation_case& c, glm::quat q) {
    return {q, glm::mix(c.a.scale, c.b.scale, c.t), glm::mix(c.a.translation, c.b.translation, c.t)};
}

struct mistake {
    const char* diagnosis;
    bone_pose (*predict)(const interpolation_case&);
};

const std::vector<mistake> known_mistakes{
    {"rotations lerped without normalising: use glm::slerp (a lerped quaternion is not a rotation)",
     [](const interpolation_case& c) {
         return with_rotation(c, c.a.rotation * (1 - c.t) + c.b.rotation * c.t);
     }},
    {"rotations lerped and normalised (nlerp): close, but not constant speed; use glm::slerp",
     [](const interpolation_case& c) {
         const glm::quat b = glm::dot(c.a.rotation, c.b.rotation) < 0 ? -c.b.rotation : c.b.rotation;
         return with_rotation(c, glm::normalize(c.a.rotation * (1 - c.t) + b * c.t));
     }},
    {"rotations lerped and normalised (nlerp), without the shortest path either; use glm::slerp",
     [](const interpolation_case& c) {
         return with_rotation(c, glm::normalize(c.a.rotation * (1 - c.t) + c.b.rotation * c.t));
     }},
    {"the shortest path is not taken: when dot(a, b) < 0, negate one quaternion before slerping (glm::slerp "
     "does)",
     [](const interpolation_case& c) {
         const float cos_angle = std::clamp(glm::dot(c.a.rotation, c.b.rotation), -1.f, 1.f),
                     angle = std::acos(cos_angle);
         if (std::sin(angle) < 1e-4f) return with_rotation(c, c.a.rotation);
         const glm::quat q =
             (std::sin((1 - c.t) * angle) * c.a.rotation + std::sin(c.t * angle) * c.b.rotation) /
             std::sin(angle);
         return with_rotation(c, q);
     }},
    {"the parameter is reversed: t = 0 must give the first transform, t = 1 the second",
     [](const interpolation_case& c) {
         return bone_pose{glm::slerp(c.b.rotation, c.a.rotation, c.t), glm::mix(c.b.scale, c.a.scale, c.t),
                          glm::mix(c.b.translation, c.a.translation, c.t)};
     }},
    {"always one pose: interpolate returns its first transform; blend the two with slerp and mix",
     [](const interpolation_case& c) { return c.a; }},
    {"always one pose: interpolate returns its second transform; blend the two with slerp and mix",
     [](const interpolation_case& c) { return c.b; }},
};

check_result& half(check_result& r, double fraction) {
    r.points = r.max_points * fraction;
    return r;
}

} // namespace

check_result check_stage4(const grading_context& context) {
    check_result result = start_check(context, "stage4", "Stage 4. Interpolation between the poses");
    const std::vector<float>& times = context.config.times;
    fw::byte_writer choose_request;
    choose_request.i32(pose_count);
    choose_request.u32(static_cast<std::uint32_t>(times.size()));
    for (float t : times) choose_request.f32(t);

    const std::vector<interpolation_case> cases = interpolation_cases(context.human);
    fw::byte_writer interpolate_request;
    interpolate_request.u32(static_cast<std::uint32_t>(cases.size()));
    for (const auto& c : cases)
        put_bone_pose(interpolate_request, c.a), put_bone_pose(interpolate_request, c.b),
            interpolate_request.f32(c.t);

    const task_reply want_choice = context.reference.run(task::choose, choose_request.data());
    const task_reply want_interp = context.reference.run(task::interpolate, interpolate_request.data());
    if (!want_choice.ok || !want_interp.ok) throw grader_error("the reference failed stage 4");
    const auto expected_blends = read_blends(want_choice.payload, times.size());
    wire_reader expected_in(want_interp.payload);
    std::vector<bone_pose> expected_poses;
    for (std::size_t i = 0; i < cases.size(); ++i) expected_poses.push_back(expected_in.pose());

    const task_reply got_choice = context.student.run(task::choose, choose_request.data());
    const task_reply got_interp = context.student.run(task::interpolate, interpolate_request.data());
    if (!got_choice.ok) return errored(result, got_choice);
    if (!got_interp.ok) return errored(result, got_interp);

    std::vector<pose_blend> blends;
    std::vector<bone_pose> poses;
    try {
        blends = read_blends(got_choice.payload, times.size());
        wire_reader in(got_interp.payload);
        for (std::size_t i = 0; i < cases.size(); ++i) poses.push_back(in.pose());
        in.expect_end();
    } catch (const wire_error& e) {
        return errored(result, got_choice, std::string("sent a malformed reply: ") + e.what());
    }

    bool stub_choice = true, stub_interp = true;
    for (const pose_blend& b : blends) stub_choice &= b.current == 0 && b.next == 0 && b.t == 0.f;
    for (std::size_t i = 0; i < cases.size(); ++i)
        stub_interp &= matrix_difference(poses[i], cases[i].a) == 0.f;
    if (stub_choice && stub_interp)
        return failed(result, verdict::not_implemented, "not implemented yet", {});

    const float tol = context.config.tolerance.parameter;
    std::string choice_problem;
    std::vector<std::string> details;
    for (std::size_t i = 0; i < times.size() && choice_problem.empty(); ++i) {
        choice_problem = choice_diagnosis(expected_blends[i], blends[i], times[i], tol);
        if (!choice_problem.empty())
            details = {"choose_poses, first wrong at time " + number(times[i]) + " (" +
                           std::to_string(pose_count) + " poses)",
                       "expected " + describe(expected_blends[i]), "got      " + describe(blends[i])};
    }

    const float interp_tol = context.config.tolerance.interpolated;
    std::string interp_problem;
    for (std::size_t i = 0; i < cases.size() && interp_problem.empty(); ++i) {
        if (matrix_difference(expected_poses[i], poses[i]) <= interp_tol) continue;
        interp_problem = "interpolate differs from the reference's";
        for (const mistake& m : known_mistakes) {
            bool matches = true;
            for (std::size_t j = 0; j < cases.size() && matches; ++j)
                matches = matrix_difference(m.predict(cases[j]), poses[j]) <= 10 * interp_tol;
            if (matches) {
                interp_problem = m.diagnosis;
                break;
            }
        }
        details.push_back("interpolate, first wrong: from " + describe(cases[i].a) + " to " +
                          describe(cases[i].b) + " at t = " + number(cases[i].t));
        for (const std::string& line : describe_difference(expected_poses[i], poses[i], interp_tol))
            details.push_back(line);
    }
    if (choice_problem.empty() && interp_problem.empty()) return passed(result);
    const double earned = (choice_problem.empty() ? 0.5 : 0.0) + (interp_problem.empty() ? 0.5 : 0.0);
    std::string diagnosis = choice_problem.empty()   ? interp_problem
                            : interp_problem.empty() ? choice_problem
                                                     : choice_problem + "; and " + interp_problem;
    failed(result, verdict::fail, diagnosis, details);
    return half(result, earned);
}

} // namespace grader
