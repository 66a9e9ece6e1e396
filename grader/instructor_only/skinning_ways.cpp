// Stage 3's ways of moving a vertex by one bone, right or wrong, for points and for normals, and
// the normals' ways that move by the two bones' blended matrix. The numbering is
// stage3_skinning.cpp's, which names each way and does the rest of a shader's work (the weights,
// `model`, the camera) with these outputs.

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/quaternion.hpp>

#include <array>

namespace grader {
namespace {

using move = glm::vec3 (*)(const bone_pose& b, const glm::vec3& v);
using blended_move = glm::vec3 (*)(const glm::mat3& skin, const glm::vec3& v);

// The rotation a shader applies when it takes bone_rotation (w, x, y, z) for (x, y, z, w): its
// "w" is z, its axis part (w, x, y).
glm::quat misread(const glm::quat& q) {
    return glm::quat(q.z, q.w, q.x, q.y);
}

// A bone's 3x3 matrix, as a shader builds it: bone_scale * rotation.
glm::mat3 bone_linear(const bone_pose& b) {
    return b.scale * glm::mat3_cast(b.rotation);
}

const std::array<move, point_skinning_way_count> point_moves{
    [](const bone_pose& b, const glm::vec3& p) { return apply(b, p); },
    [](const bone_pose& b, const glm::vec3& p) { return b.rotation * p + b.translation; },
    [](const bone_pose& b, const glm::vec3& p) { return apply_to_direction(b, p); },
    [](const bone_pose& b, const glm::vec3& p) { return b.scale * p + b.translation; },
    [](const bone_pose& b, const glm::vec3& p) { return b.scale * (b.rotation * p + b.translation); },
    [](const bone_pose& b, const glm::vec3& p) { return b.scale * (b.rotation * (p + b.translation)); },
    [](const bone_pose& b, const glm::vec3& p) {
        return b.scale * (glm::conjugate(b.rotation) * p) + b.translation;
    },
    [](const bone_pose& b, const glm::vec3& p) {
        return b.scale * (misread(b.rotation) * p) + b.translation;
    },
    [](const bone_pose&, const glm::vec3& p) { return p; },
};

const std::array<move, normal_skinning_way_count> normal_moves{
    [](const bone_pose& b, const glm::vec3& n) { return apply_to_direction(b, n); },
    [](const bone_pose& b, const glm::vec3& n) { return b.rotation * n; },
    [](const bone_pose& b, const glm::vec3& n) { return apply(b, n); },
    [](const bone_pose&, const glm::vec3& n) { return n; },
    [](const bone_pose& b, const glm::vec3& n) { return b.scale * (glm::conjugate(b.rotation) * n); },
    [](const bone_pose& b, const glm::vec3& n) { return b.scale * (misread(b.rotation) * n); },
    [](const bone_pose& b, const glm::vec3& n) { return (b.rotation * n) / b.scale; },
    [](const bone_pose& b, const glm::vec3& n) { return (glm::conjugate(b.rotation) * n) / b.scale; },
};

const std::array<blended_move, blended_normal_way_count> blended_normal_moves{
    [](const glm::mat3& skin, const glm::vec3& n) { return glm::transpose(glm::inverse(skin)) * n; },
    [](const glm::mat3& skin, const glm::vec3& n) { return glm::inverse(skin) * n; },
};

struct asked_vertex {
    std::uint32_t index;
    std::vector<glm::vec2> weights; // the weighings' weights, for the blended ways
};

} // namespace

std::string skinning_ways_reply(const model& human, const std::string& request) {
    wire_reader in(request);
    const glm::mat4 model_matrix = in.mat4();
    in.mat4(), in.mat4(); // view and projection: the checks apply them
    std::vector<std::vector<bone_pose>> sets(in.u32());
    for (auto& set : sets) set = in.poses(max_bones);
    std::vector<asked_vertex> asked(in.u32());
    for (asked_vertex& a : asked) {
        a.index = in.u32();
        if (a.index >= human.skin.vertices.size()) throw wire_error("a vertex beyond the model's");
        a.weights.resize(in.u32());
        for (glm::vec2& w : a.weights) w.x = in.f32(), w.y = in.f32();
    }
    in.expect_end();

    const glm::mat3 turn(model_matrix);
    fw::byte_writer out;
    out.u32(static_cast<std::uint32_t>(sets.size())), out.u32(static_cast<std::uint32_t>(asked.size()));
    for (const auto& bones : sets)
        for (const asked_vertex& a : asked) {
            const vertex& v = human.skin.vertices[a.index];
            if (v.bone_id[0] >= bones.size() || v.bone_id[1] >= bones.size())
                throw wire_error("fewer bones sent than the model's vertices use");
            const bone_pose &first = bones[v.bone_id[0]], &second = bones[v.bone_id[1]];
            // As given, and moved by `model` first (a shader that applies it before the bones).
            for (const bool model_first : {false, true}) {
                const glm::vec3 point = model_first ? glm::vec3(model_matrix * glm::vec4(v.position, 1.f))
                                                    : v.position,
                                normal = model_first ? turn * v.normal : v.normal;
                for (const move m : point_moves) out.vec3(m(first, point)), out.vec3(m(second, point));
                for (const move m : normal_moves) out.vec3(m(first, normal)), out.vec3(m(second, normal));
                for (const glm::vec2 w : a.weights)
                    for (const blended_move m : blended_normal_moves)
                        out.vec3(m(w.x * bone_linear(first) + w.y * bone_linear(second), normal));
            }
        }
    return out.data();
}

} // namespace grader
