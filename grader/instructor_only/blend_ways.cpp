// Stage 4's ways of blending one part of a transform, right or wrong: the rotation, and the scale
// and translation, which are mixed the same way and go wrong the same ways. The numbering is
// stage4_interpolation.cpp's, which names each way.

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace grader {
namespace {

glm::quat slerp_long_way(const glm::quat& a, const glm::quat& b, float t) {
    const float angle = std::acos(std::clamp(glm::dot(a, b), -1.f, 1.f));
    if (std::sin(angle) < 1e-4f) return a;
    return (std::sin((1 - t) * angle) * a + std::sin(t * angle) * b) / std::sin(angle);
}

glm::quat blend_rotation(std::size_t way, const glm::quat& a, const glm::quat& b, float t) {
    switch (way) {
    case 0:
        return glm::slerp(a, b, t);
    case 1:
        return a * (1 - t) + b * t;
    case 2:
        return glm::normalize(a * (1 - t) + (glm::dot(a, b) < 0 ? -b : b) * t);
    case 3:
        return glm::normalize(a * (1 - t) + b * t);
    case 4:
        return slerp_long_way(a, b, t);
    case 5:
        return glm::slerp(b, a, t);
    case 6:
        return a;
    default:
        return b;
    }
}

template <class T> T mix(std::size_t way, const T& a, const T& b, float t) {
    switch (way) {
    case 0:
        return glm::mix(a, b, t);
    case 1:
        return glm::mix(b, a, t);
    case 2:
        return a;
    case 3:
        return b;
    case 4:
        return a + t * b;
    case 5:
        return a * (1 - t) + b;
    default:
        return (a + b) / 2.f;
    }
}

} // namespace

// Each rotation way's rotations for every pair, then each mix way's scales, then its translations.
std::string blend_ways_reply(const std::string& request) {
    wire_reader in(request);
    struct pair {
        bone_pose a, b;
        float t;
    };
    std::vector<pair> pairs(in.u32());
    for (pair& p : pairs) p.a = in.pose(), p.b = in.pose(), p.t = in.f32();
    in.expect_end();
    fw::byte_writer out;
    out.u32(static_cast<std::uint32_t>(pairs.size()));
    for (std::size_t w = 0; w < rotation_blend_count; ++w)
        for (const pair& p : pairs) out.quat_wxyz(blend_rotation(w, p.a.rotation, p.b.rotation, p.t));
    for (std::size_t w = 0; w < mix_blend_count; ++w)
        for (const pair& p : pairs) out.f32(mix(w, p.a.scale, p.b.scale, p.t));
    for (std::size_t w = 0; w < mix_blend_count; ++w)
        for (const pair& p : pairs) out.vec3(mix(w, p.a.translation, p.b.translation, p.t));
    return out.data();
}

} // namespace grader
