// Stage 2. Bone uniforms: find_bone_uniforms and upload_bone_uniforms on the grader's own probe
// program, read back through the grader's own locations.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "runner/wire.hpp"

#include <array>
#include <cmath>

namespace grader {
namespace {

using table = std::array<int, max_bones>;

struct uniform_reply {
    std::array<table, 3> student, truth; // rotation, translation, scale
    std::vector<bone_pose> values;       // read back after the student's upload
};

uniform_reply read_reply(const std::string& payload) {
    wire_reader in(payload);
    uniform_reply r;
    for (auto* tables : {&r.student, &r.truth})
        for (table& t : *tables)
            for (int& location : t) location = in.i32();
    for (int i = 0; i < max_bones; ++i) r.values.push_back(in.pose());
    in.expect_end();
    return r;
}

// Distinct, recognisable values per bone: every component differs, so a swap shows.
std::vector<bone_pose> known_transforms() {
    std::vector<bone_pose> poses;
    for (int i = 0; i < max_bones; ++i) {
        const float a = 0.1f + 0.02f * static_cast<float>(i);
        const glm::quat q = glm::normalize(
            glm::quat(std::cos(a), 0.3f * std::sin(a), 0.5f * std::sin(a), 0.8f * std::sin(a)));
        poses.push_back({q,
                         1.f + 0.01f * static_cast<float>(i + 1),
                         {0.1f * static_cast<float>(i), -0.5f, 2.f + 0.03f * static_cast<float>(i)}});
    }
    return poses;
}

bool near(float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance;
}

bool same_rotation(const glm::quat& got, const glm::quat& sent, float tol) {
    return near(got.w, sent.w, tol) && near(got.x, sent.x, tol) && near(got.y, sent.y, tol) &&
           near(got.z, sent.z, tol);
}

// The rotation read back holds (x, y, z, w) in the (w, x, y, z) slots.
bool xyzw_order(const glm::quat& got, const glm::quat& sent, float tol) {
    return near(got.w, sent.x, tol) && near(got.x, sent.y, tol) && near(got.y, sent.z, tol) &&
           near(got.z, sent.w, tol);
}

// What the runner puts in every uniform before the student's upload (runner/bone_uniforms.hpp).
bool untouched(const glm::quat& q) {
    return q.w == -7.f && q.x == -7.f;
}

} // namespace

check_result check_stage2(const grading_context& context) {
    check_result result = start_check(context, "stage2", "Stage 2. Bone uniforms");
    const std::vector<bone_pose> sent = known_transforms();
    fw::byte_writer request;
    put_bone_poses(request, sent);
    const task_reply reply = context.student.run(task::uniforms, request.data());
    if (!reply.ok) return errored(result, reply);
    uniform_reply r;
    try {
        r = read_reply(reply.payload);
    } catch (const wire_error& e) {
        return errored(result, reply, std::string("sent a malformed reply: ") + e.what());
    }
    const float tol = context.config.tolerance.uniform_value;
    const char* names[3] = {"bone_rotation", "bone_translation", "bone_scale"};

    bool nothing = true;
    for (const table& t : r.student)
        for (int location : t) nothing &= location == -1;
    for (const bone_pose& v : r.values) nothing &= untouched(v.rotation) && v.scale == -7.f;
    if (nothing) return failed(result, verdict::not_implemented, "not implemented yet", {});

    // Locations first: a swapped or misspelt array shows here, before any value.
    for (int a = 0; a < 3; ++a)
        for (int i = 0; i < max_bones; ++i) {
            if (r.student[a][i] == r.truth[a][i]) continue;
            std::string diagnosis =
                std::string("wrong location for ") + names[a] + "[" + std::to_string(i) + "]";
            for (int b = 0; b < 3; ++b)
                if (b != a && r.student[a][i] == r.truth[b][i] && r.student[a][i] != -1)
                    diagnosis = std::string("arrays swapped: the location of ") + names[b] + "[" +
                                std::to_string(i) + "] is stored as " + names[a];
            if (r.student[a][i] == -1)
                diagnosis = std::string("no location for ") + names[a] + "[" + std::to_string(i) +
                            "]: the name must be exactly \"" + names[a] + "[" + std::to_string(i) + "]\"";
            return failed(result, verdict::fail, diagnosis,
                          {"expected location " + std::to_string(r.truth[a][i]) + ", got " +
                           std::to_string(r.student[a][i])});
        }

    for (int i = 0; i < max_bones; ++i) {
        const bone_pose& got = r.values[i];
        const bone_pose& want = sent[i];
        const bool rotation_ok = same_rotation(got.rotation, want.rotation, tol);
        const bool translation_ok = glm::length(got.translation - want.translation) <= tol;
        const bool scale_ok = near(got.scale, want.scale, tol);
        if (rotation_ok && translation_ok && scale_ok) continue;
        std::vector<std::string> details{"first wrong: bone " + std::to_string(i) + " of " +
                                         std::to_string(max_bones) + " sent"};
        for (const std::string& line : describe_difference(want, got, tol)) details.push_back(line);
        std::string diagnosis = "the values read back differ from the transforms uploaded";
        if (untouched(got.rotation) && got.scale == -7.f && i > 0)
            diagnosis = "only some bones uploaded: bones 0.." + std::to_string(i - 1) + " are set, bone " +
                        std::to_string(i) + " is not; upload every bone of bone_poses";
        else if (untouched(got.rotation) && got.scale == -7.f)
            diagnosis = "nothing uploaded: call glUniform4f/3f/1f with the locations found";
        else if (!rotation_ok && xyzw_order(got.rotation, want.rotation, tol))
            diagnosis = "quaternion sent as (x, y, z, w): the shader expects (w, x, y, z), so pass q.w, q.x, "
                        "q.y, q.z";
        else if (rotation_ok && translation_ok && got.scale == -7.f)
            diagnosis = "scale missing: bone_scale is never uploaded";
        else if (got.translation == glm::vec3(-7.f) && got.scale == -7.f)
            diagnosis =
                "arrays swapped or missing: neither bone_translation nor bone_scale holds what was uploaded";
        else if (!translation_ok && rotation_ok && scale_ok)
            diagnosis = "the translation is wrong: bone_translation[i] gets the translation of bone i";
        return failed(result, verdict::fail, diagnosis, details);
    }
    return passed(result);
}

} // namespace grader
