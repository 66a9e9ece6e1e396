// Practice 10 -- skeletal animation
#include "stages.hpp"

#include <cmath>
#include <string>

namespace {
std::string element(const char* array, int i) {
    return std::string(array) + '[' + std::to_string(i) + ']';
}
} // namespace

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> global;
    for (std::size_t i = 0; i < bones.size(); ++i) {
        if (bones[i].parent_id < 0) {
            global.push_back(pose[i]);
        } else {
            bone_pose parent = global[bones[i].parent_id];
            global.push_back(parent * pose[i]);
        }
    }
    return global;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations u;
    for (int i = 0; i < max_bones; ++i) {
        u.rotation[i] = glGetUniformLocation(program, element("bone_rotation", i).c_str());
        u.scale[i] = glGetUniformLocation(program, element("bone_scale", i).c_str());
        u.translation[i] = glGetUniformLocation(program, element("bone_translations", i).c_str());
    }
    return u;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    for (std::size_t i = 0; i < bone_poses.size(); ++i) {
        if (i >= locations.rotation.size()) break;
        const auto& bp = bone_poses[i];
        glUniform1f(locations.scale[i], bp.scale);
        glUniform3fv(locations.translation[i], 1, &bp.translation.x);
        glUniform4f(locations.rotation[i], bp.rotation.w, bp.rotation.x, bp.rotation.y, bp.rotation.z);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    double whole;
    double frac = std::modf(static_cast<double>(time), &whole);
    pose_blend b;
    b.current = static_cast<int>(std::fmod(whole, pose_count));
    b.next = static_cast<int>(std::fmod(whole + 1.0, pose_count));
    b.t = static_cast<float>(frac);
    return b;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose r;
    r.rotation = glm::normalize(glm::slerp(a.rotation, b.rotation, t));
    r.scale = glm::mix(a.scale, b.scale, t);
    r.translation = glm::mix(a.translation, b.translation, t);
    return r;
}

float ease(float t) {
    // quadratic in-out
    return t < 0.5f ? 2.f * t * t : 1.f - 2.f * (1.f - t) * (1.f - t);
}
