// Stage 6's ways of dual-quaternion skinning, right or wrong: each vertex asked, in each set of
// bone transforms, moved every way, with `model` applied after (as stage 3's right place). The
// numbering is stage6_dual_quaternions.cpp's, which names each way.

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/quaternion.hpp>

namespace grader {
namespace {

// A quaternion as the shader holds it, (w, x, y, z), with the shader's arithmetic: glm's product
// and its rotation of a vector are the same formulas, and neither assumes unit length.
struct dual_quaternion {
    glm::quat real, dual;
};

enum class dual_part { right, untransformed, wrong_order };

dual_quaternion of_bone(const bone_pose& b, dual_part way) {
    const glm::quat t(0.f, b.translation.x, b.translation.y, b.translation.z);
    const glm::quat& q = b.rotation;
    return {q, way == dual_part::untransformed ? 0.5f * t
               : way == dual_part::wrong_order ? 0.5f * (q * t)
                                               : 0.5f * (t * q)};
}

// v + 2 cross(u, cross(u, v) + w v): the skeleton's rotate(), right for a unit q only.
glm::vec3 rotate(const glm::quat& q, const glm::vec3& v) {
    const glm::vec3 u(q.x, q.y, q.z);
    return v + 2.f * glm::cross(u, glm::cross(u, v) + q.w * v);
}

// 2 * dual * conjugate(real), its vector part.
glm::vec3 translation_of(const dual_quaternion& d) {
    const glm::quat t = 2.f * (d.dual * glm::conjugate(d.real));
    return {t.x, t.y, t.z};
}

struct blend_way {
    bool shortest_path = true, normalise_real = true, normalise_dual = true;
    dual_part dual = dual_part::right;
};

dual_quaternion blended(const vertex& v, const std::vector<bone_pose>& bones, const blend_way& way) {
    const dual_quaternion a = of_bone(bones[v.bone_id[0]], way.dual),
                          b = of_bone(bones[v.bone_id[1]], way.dual);
    const float w0 = v.bone_weight[0] / 255.f;
    float w1 = v.bone_weight[1] / 255.f;
    if (way.shortest_path && glm::dot(a.real, b.real) < 0.f) w1 = -w1;
    dual_quaternion d{w0 * a.real + w1 * b.real, w0 * a.dual + w1 * b.dual};
    const float length = glm::length(d.real);
    if (way.normalise_real) d.real = d.real / length;
    if (way.normalise_dual) d.dual = d.dual / length;
    return d;
}

float blended_scale(const vertex& v, const std::vector<bone_pose>& bones) {
    return v.bone_weight[0] / 255.f * bones[v.bone_id[0]].scale +
           v.bone_weight[1] / 255.f * bones[v.bone_id[1]].scale;
}

// A vertex's position by the blend `d`, its translation times `translation_factor`.
glm::vec3 moved(const dual_quaternion& d, const glm::vec3& p, float scale, float translation_factor = 1.f) {
    return rotate(d.real, scale * p) + translation_factor * translation_of(d);
}

// Stage 3's linear blend, the two bones' results weighed.
glm::vec3 linear_blend(const vertex& v, const std::vector<bone_pose>& bones, const glm::vec3& x, bool point) {
    glm::vec3 sum(0.f);
    for (int k = 0; k < 2; ++k) {
        const bone_pose& b = bones[v.bone_id[k]];
        sum += v.bone_weight[k] / 255.f *
               (b.scale * rotate(b.rotation, x) + (point ? b.translation : glm::vec3(0.f)));
    }
    return sum;
}

std::array<glm::vec3, dq_point_way_count> point_ways(const vertex& v, const std::vector<bone_pose>& bones) {
    const dual_quaternion right = blended(v, bones, {});
    const float s = blended_scale(v, bones);
    const glm::vec3 p = v.position;
    return {
        moved(right, p, s),
        moved(blended(v, bones, {.shortest_path = false}), p, s),
        moved(blended(v, bones, {.normalise_real = false, .normalise_dual = false}), p, s),
        moved(blended(v, bones, {.normalise_dual = false}), p, s),
        moved(right, p, s, 0.5f),
        moved(right, p, s, 2.f),
        moved(right, p, s, -1.f),
        moved(blended(v, bones, {.dual = dual_part::untransformed}), p, s),
        moved(blended(v, bones, {.dual = dual_part::wrong_order}), p, s),
        moved(right, p, 1.f),
        s * moved(right, p, 1.f),
        linear_blend(v, bones, p, true),
    };
}

std::array<glm::vec3, dq_normal_way_count> normal_ways(const vertex& v, const std::vector<bone_pose>& bones) {
    const dual_quaternion right = blended(v, bones, {});
    const glm::vec3 n = v.normal;
    return {
        rotate(right.real, n),
        rotate(blended(v, bones, {.shortest_path = false}).real, n),
        rotate(blended(v, bones, {.normalise_real = false, .normalise_dual = false}).real, n),
        moved(right, n, blended_scale(v, bones)),
        n,
        linear_blend(v, bones, n, false),
    };
}

} // namespace

std::string dq_skinning_ways_reply(const model& human, const std::string& request) {
    wire_reader in(request);
    const glm::mat4 model_matrix = in.mat4();
    in.mat4(), in.mat4(); // view and projection: the check compares world space
    std::vector<std::uint32_t> asked(in.u32());
    for (std::uint32_t& i : asked)
        if ((i = in.u32()) >= human.skin.vertices.size()) throw wire_error("a vertex beyond the model's");
    std::vector<std::vector<bone_pose>> sets(in.u32());
    for (auto& set : sets) set = in.poses(max_bones);
    in.expect_end();

    const glm::mat3 turn(model_matrix);
    fw::byte_writer out;
    out.u32(static_cast<std::uint32_t>(sets.size())), out.u32(static_cast<std::uint32_t>(asked.size()));
    for (const auto& bones : sets)
        for (const std::uint32_t i : asked) {
            const vertex& v = human.skin.vertices[i];
            if (v.bone_id[0] >= bones.size() || v.bone_id[1] >= bones.size())
                throw wire_error("fewer bones sent than the model's vertices use");
            for (const glm::vec3& p : point_ways(v, bones))
                out.vec3(glm::vec3(model_matrix * glm::vec4(p, 1.f)));
            for (const glm::vec3& n : normal_ways(v, bones)) {
                const glm::vec3 turned = turn * n;
                const float length = glm::length(turned);
                out.vec3(length > 0.f ? turned / length : turned);
            }
        }
    return out.data();
}

} // namespace grader
