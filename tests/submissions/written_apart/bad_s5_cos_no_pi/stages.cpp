// Practice 10: skeletal animation. Two poses per second looked nicer to me.
#include "stages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> result = pose;
    result.resize(bones.size());
    int i = 0;
    for (const bone& b : bones) {
        if (b.parent_id != -1) result[i] = result[b.parent_id] * pose[i];
        ++i;
    }
    return result;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations locations;
    auto lookup = [&](std::array<GLint, max_bones>& arr, const std::string& name) {
        for (int i = 0; i < max_bones; ++i)
            arr[i] = glGetUniformLocation(program, (name + "[" + std::to_string(i) + "]").c_str());
    };
    lookup(locations.rotation, "bone_rotation");
    lookup(locations.translation, "bone_translation");
    lookup(locations.scale, "bone_scale");
    return locations;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    const std::size_t n = std::min<std::size_t>(bone_poses.size(), max_bones);
    for (std::size_t i = 0; i < n; ++i) {
        auto q = bone_poses[i].rotation;
        auto t = bone_poses[i].translation;
        glUniform4f(locations.rotation[i], q[0], q[1], q[2], q[3]); // q[0] is w with WXYZ storage
        glUniform3f(locations.translation[i], t.x, t.y, t.z);
        glUniform1f(locations.scale[i], bone_poses[i].scale);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    const float speed = 2.f; // poses per time unit
    float x = time * speed;
    float fl = std::floor(x);
    long long idx = static_cast<long long>(fl);
    pose_blend b;
    b.current = static_cast<int>(idx % pose_count);
    b.next = (b.current + 1 == pose_count) ? 0 : b.current + 1;
    b.t = x - fl;
    return b;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    return bone_pose{glm::slerp(a.rotation, b.rotation, t), glm::mix(a.scale, b.scale, t),
                     glm::mix(a.translation, b.translation, t)};
}

float ease(float t) {
    // sine easing
    return (1.f - std::cos(t)) / 2.f;
}
