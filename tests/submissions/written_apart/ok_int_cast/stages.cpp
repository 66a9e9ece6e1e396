#include "stages.hpp"

#include <cmath>
#include <cstdio>
#include <string>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> result(bones.size());
    for (unsigned i = 0; i < bones.size(); i++) {
        result[i] = pose[i];
        if (bones[i].parent_id >= 0) {
            result[i] = result[bones[i].parent_id] * result[i];
        }
    }
    return result;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations locations;
    char name[64];
    for (int i = 0; i < max_bones; i++) {
        std::snprintf(name, sizeof name, "bone_rotation[%d]", i);
        locations.rotation[i] = glGetUniformLocation(program, name);
        std::snprintf(name, sizeof name, "bone_translation[%d]", i);
        locations.translation[i] = glGetUniformLocation(program, name);
        std::snprintf(name, sizeof name, "bone_scale[%d]", i);
        locations.scale[i] = glGetUniformLocation(program, name);
    }
    return locations;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    for (int i = 0; i < (int)bone_poses.size(); i++) {
        if (i == max_bones) break;
        glm::vec4 q(bone_poses[i].rotation.w, bone_poses[i].rotation.x, bone_poses[i].rotation.y,
                    bone_poses[i].rotation.z);
        glUniform4f(locations.rotation[i], q.x, q.y, q.z, q.w);
        glUniform3f(locations.translation[i], bone_poses[i].translation.x, bone_poses[i].translation.y,
                    bone_poses[i].translation.z);
        glUniform1f(locations.scale[i], bone_poses[i].scale);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    // time is never negative, so the int cast is floor
    int whole = (int)time;
    pose_blend result;
    result.t = time - (float)whole;
    result.current = whole % pose_count;
    result.next = result.current + 1;
    if (result.next == pose_count) result.next = 0;
    return result;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose result;
    result.rotation = glm::slerp(a.rotation, b.rotation, t);
    result.scale = a.scale * (1 - t) + b.scale * t;
    result.translation = glm::mix(a.translation, b.translation, glm::vec3(t));
    return result;
}

float ease(float t) {
    // my own: t^2 / (t^2 + (1-t)^2), symmetric, flat at both ends
    float a = t * t;
    float b = (1 - t) * (1 - t);
    return a / (a + b);
}
