// Stage 3. Skinning in the shader: the student's skinning.vert on every vertex of the model,
// captured by transform feedback, with the reference's bone transforms uploaded by the grader.

#include "checks/checks.hpp"
#include "checks/compare.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <functional>

namespace grader {
namespace {

struct skinned {
    glm::vec3 position, normal;
};
using frame = std::vector<skinned>;

// Not the app's matrix alone: a translation and a turn that no skinning mistake can hide behind.
glm::mat4 test_model_matrix() {
    return glm::rotate(glm::translate(glm::mat4(1.f), {0.3f, -0.2f, 0.5f}), glm::radians(-90.f),
                       glm::vec3(1, 0, 0));
}

std::vector<frame> read_frames(const std::string& payload, std::size_t sets, std::size_t vertices) {
    wire_reader in(payload);
    if (in.u32() != sets || in.u32() != vertices) throw wire_error("wrong counts in the reply");
    std::vector<frame> result(sets, frame(vertices));
    for (frame& f : result)
        for (skinned& v : f) v.position = in.vec3(), v.normal = in.vec3();
    in.expect_end();
    return result;
}

// How the shader's two bones are combined; the known mistakes change one piece of it.
struct skinning_rule {
    bool translate_normals = false, apply_model = true, model_first = false, one_bone = false,
         equal_weights = false, ignore_scale = false;
};

frame skin_on_cpu(const model& m, const std::vector<bone_pose>& bones, const glm::mat4& model_matrix,
                  skinning_rule rule) {
    frame f(m.skin.vertices.size());
    const glm::mat4 applied = rule.apply_model ? model_matrix : glm::mat4(1.f);
    for (std::size_t i = 0; i < f.size(); ++i) {
        const vertex& v = m.skin.vertices[i];
        glm::vec3 p(0.f), n(0.f);
        const glm::vec3 rest =
            rule.model_first ? glm::vec3(model_matrix * glm::vec4(v.position, 1.f)) : v.position;
        float w[2] = {v.bone_weight[0] / 255.f, v.bone_weight[1] / 255.f};
        if (rule.one_bone) w[0] = 1.f, w[1] = 0.f;
        if (rule.equal_weights) w[0] = w[1] = 0.5f;
        for (int k = 0; k < 2; ++k) {
            bone_pose b = bones[v.bone_id[k]];
            if (rule.ignore_scale) b.scale = 1.f;
            p += w[k] * apply(b, rest);
            n += w[k] * (rule.translate_normals ? apply(b, v.normal) : apply_to_direction(b, v.normal));
        }
        f[i].position = rule.model_first ? p : glm::vec3(applied * glm::vec4(p, 1.f));
        // Moving `model` before the bones is a mistake students make for positions; normals keep it.
        f[i].normal = glm::normalize(glm::mat3(applied) * n);
    }
    return f;
}

// Index of the first vertex out of tolerance, or -1.
int first_wrong(const frame& want, const frame& got, float position_tol, float normal_tol) {
    for (std::size_t i = 0; i < want.size(); ++i)
        if (!(glm::length(want[i].position - got[i].position) <= position_tol) ||
            !(glm::length(want[i].normal - got[i].normal) <= normal_tol))
            return static_cast<int>(i);
    return -1;
}

struct mistake {
    const char* diagnosis;
    skinning_rule rule;
};

const std::vector<mistake> known_mistakes{
    {"translation applied to normals: a normal is a direction, so use only scale and rotation for it",
     {.translate_normals = true}},
    {"the model matrix is missing: apply `model` after the skeletal transforms", {.apply_model = false}},
    {"the model matrix is applied in the wrong place: first the bones, then `model`", {.model_first = true}},
    {"one bone only: the second bone in in_bone_id.y and the weights in in_bone_weight are not used",
     {.one_bone = true}},
    {"the weights are ignored: weigh each bone's result with in_bone_weight", {.equal_weights = true}},
    {"the scale is ignored: a bone maps p to bone_scale * rotate(bone_rotation, p) + bone_translation",
     {.ignore_scale = true}},
};

} // namespace

check_result check_stage3(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals) {
    check_result result = start_check(context, "stage3", "Stage 3. Skinning in the shader");
    const glm::mat4 model_matrix = test_model_matrix();
    fw::byte_writer request;
    for (int i = 0; i < 16; ++i) request.f32(glm::value_ptr(model_matrix)[i]);
    request.u32(static_cast<std::uint32_t>(reference_globals.size()));
    for (const auto& g : reference_globals) put_bone_poses(request, g);

    const std::size_t vertices = context.human.skin.vertices.size();
    const task_reply expected_reply = context.reference.run(task::skinning, request.data());
    if (!expected_reply.ok) throw grader_error("the reference failed stage 3: " + expected_reply.problem);
    const std::vector<frame> expected =
        read_frames(expected_reply.payload, reference_globals.size(), vertices);

    const task_reply reply = context.student_shader.run(task::skinning, request.data());
    if (!reply.ok) {
        if (reply.status == reply_status::shader_error) {
            result.outcome = verdict::error;
            result.diagnosis = "the shader does not compile or link";
            result.details = log_lines(reply.problem, 8);
            return result;
        }
        return errored(result, reply);
    }
    std::vector<frame> got;
    try {
        got = read_frames(reply.payload, reference_globals.size(), vertices);
    } catch (const wire_error& e) {
        return errored(result, reply, std::string("sent a malformed reply: ") + e.what());
    }

    const float pos_tol = context.config.tolerance.vertex_position,
                normal_tol = context.config.tolerance.vertex_normal;
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const int v = first_wrong(expected[k], got[k], pos_tol, normal_tol);
        if (v < 0) continue;
        // The skeleton's shader passes the rest pose through `model`: the identity transforms' output.
        const frame rest = skin_on_cpu(context.human, std::vector<bone_pose>(max_bones), model_matrix, {});
        bool unskinned = true;
        for (std::size_t j = 0; j < got.size() && unskinned; ++j)
            unskinned = first_wrong(rest, got[j], pos_tol, normal_tol) < 0;
        if (unskinned)
            return failed(result, verdict::not_implemented,
                          "not implemented yet: the vertices stay in the rest pose", {});

        std::string diagnosis = "the skinned vertices differ from the reference's";
        for (const mistake& m : known_mistakes) {
            bool matches = true;
            for (std::size_t j = 0; j < got.size() && matches; ++j)
                matches = first_wrong(skin_on_cpu(context.human, reference_globals[j], model_matrix, m.rule),
                                      got[j], 10 * pos_tol, 10 * normal_tol) < 0;
            if (matches) {
                diagnosis = m.diagnosis;
                break;
            }
        }
        const vertex& input = context.human.skin.vertices[v];
        const std::string which =
            k < 6 ? "poses[" + std::to_string(k) + "]" : "random pose " + std::to_string(k - 5);
        return failed(
            result, verdict::fail, diagnosis,
            {"first wrong: vertex " + std::to_string(v) + " (bones " + std::to_string(input.bone_id[0]) +
                 ", " + std::to_string(input.bone_id[1]) + ", weights " +
                 std::to_string(input.bone_weight[0]) + "/255, " + std::to_string(input.bone_weight[1]) +
                 "/255) in " + which,
             "position: expected " + describe(expected[k][v].position) + ", got " +
                 describe(got[k][v].position),
             "normal: expected " + describe(expected[k][v].normal) + ", got " + describe(got[k][v].normal),
             "tolerance: " + number(pos_tol) + " for positions, " + number(normal_tol) +
                 " for unit normals"});
    }
    return passed(result);
}

} // namespace grader
