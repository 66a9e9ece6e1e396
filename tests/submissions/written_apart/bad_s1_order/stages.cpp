// Practice 10: skeletal animation.
#include "stages.hpp"

#include <cmath>
#include <string>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> result(bones.size());
    for (std::size_t i = 0; i < bones.size(); ++i) {
        if (bones[i].parent_id == -1)
            result[i] = pose[i];
        else
            result[i] = pose[i] * result[bones[i].parent_id];
    }
    return result;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations locations;
    for (int i = 0; i < max_bones; ++i) {
        locations.rotation[i] = glGetUniformLocation(program, ("bone_rotation[" + std::to_string(i) + "]").c_str());
        locations.translation[i] = glGetUniformLocation(program, ("bone_translation[" + std::to_string(i) + "]").c_str());
        locations.scale[i] = glGetUniformLocation(program, ("bone_scale[" + std::to_string(i) + "]").c_str());
    }
    return locations;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    for (std::size_t i = 0; i < bone_poses.size() && i < (std::size_t)max_bones; ++i) {
        const bone_pose& p = bone_poses[i];
        glUniform4f(locations.rotation[i], p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
        glUniform3f(locations.translation[i], p.translation.x, p.translation.y, p.translation.z);
        glUniform1f(locations.scale[i], p.scale);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    pose_blend blend;
    float f = std::floor(time);
    blend.current = static_cast<int>(f) % pose_count;
    blend.next = (blend.current + 1) % pose_count;
    blend.t = time - f;
    return blend;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose r;
    r.rotation = glm::slerp(a.rotation, b.rotation, t);
    r.scale = glm::mix(a.scale, b.scale, t);
    r.translation = glm::mix(a.translation, b.translation, t);
    return r;
}

float ease(float t) {
    return 3.f * t * t - 2.f * t * t * t;
}
