// Practice 10: skeletal animation (leaning on glm helpers)
#include "stages.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <glm/gtc/type_ptr.hpp>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    // recursive with memo: does not rely on the order of the bones
    std::vector<bone_pose> out(bones.size());
    std::vector<bool> done(bones.size(), false);
    std::function<const bone_pose&(int)> world = [&](int i) -> const bone_pose& {
        if (!done[i]) {
            int p = bones[i].parent_id;
            out[i] = p == -1 ? pose[i] : world(p) * pose[i];
            done[i] = true;
        }
        return out[i];
    };
    for (int i = 0; i < (int)bones.size(); ++i) world(i);
    return out;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations L;
    for (int i = 0; i < max_bones; ++i) {
        std::string n = std::to_string(i);
        L.rotation.at(i) = glGetUniformLocation(program, ("bone_rotation[" + n + "]").c_str());
        L.translation.at(i) = glGetUniformLocation(program, ("bone_translation[" + n + "]").c_str());
        L.scale.at(i) = glGetUniformLocation(program, ("bone_scale[" + n + "]").c_str());
    }
    return L;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    std::size_t i = 0;
    std::for_each(bone_poses.begin(), bone_poses.end(), [&](const bone_pose& p) {
        if (i < (std::size_t)max_bones) {
            glUniform4fv(locations.rotation[i], 1, glm::value_ptr(p.rotation));
            glUniform3fv(locations.translation[i], 1, glm::value_ptr(p.translation));
            glUniform1f(locations.scale[i], p.scale);
        }
        ++i;
    });
}

pose_blend choose_poses(float time, int pose_count) {
    pose_blend b;
    b.current = static_cast<int>(glm::mod(glm::floor(time), static_cast<float>(pose_count)));
    b.next = (b.current + 1) % pose_count;
    b.t = glm::fract(time);
    return b;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose r;
    r.rotation = glm::slerp(a.rotation, b.rotation, t);
    r.scale = glm::mix(a.scale, b.scale, t);
    r.translation = glm::mix(a.translation, b.translation, t);
    return r;
}

float ease(float t) {
    return glm::smoothstep(0.f, 1.f, t);
}
