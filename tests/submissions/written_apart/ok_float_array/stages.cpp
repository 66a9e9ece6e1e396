// Practice 10: skeletal animation. Uniforms go up in one call per array.
#include "stages.hpp"

#include <cmath>
#include <string>
#include <glm/gtc/type_ptr.hpp>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    const int n = static_cast<int>(bones.size());
    std::vector<bone_pose> res(n);
    for (int i = 0; i < n; i++) {
        bone_pose local = pose[i];
        int parent = bones[i].parent_id;
        res[i] = (parent == -1) ? local : res[parent] * local;
    }
    return res;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations locs;
    for (int i = 0; i < max_bones; i++) {
        const std::string suffix = "[" + std::to_string(i) + "]";
        locs.rotation[i] = glGetUniformLocation(program, std::string("bone_rotation").append(suffix).c_str());
        locs.translation[i] = glGetUniformLocation(program, std::string("bone_translation").append(suffix).c_str());
        locs.scale[i] = glGetUniformLocation(program, std::string("bone_scale").append(suffix).c_str());
    }
    return locs;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    float rot[4 * max_bones];
    float tr[3 * max_bones];
    float sc[max_bones];
    int n = static_cast<int>(bone_poses.size());
    if (n > max_bones) n = max_bones;
    for (int i = 0; i < n; i++) {
        const float* q = glm::value_ptr(bone_poses[i].rotation); // (w, x, y, z)
        for (int k = 0; k < 4; k++) rot[4 * i + k] = q[k];
        for (int k = 0; k < 3; k++) tr[3 * i + k] = bone_poses[i].translation[k];
        sc[i] = bone_poses[i].scale;
    }
    // array elements have consecutive locations: one call sets n elements from element 0
    if (n > 0) {
        glUniform4fv(locations.rotation[0], n, rot);
        glUniform3fv(locations.translation[0], n, tr);
        glUniform1fv(locations.scale[0], n, sc);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    pose_blend pb;
    int k = static_cast<int>(std::floor(time));
    pb.current = k % pose_count;
    pb.next = (k + 1) % pose_count;
    pb.t = time - static_cast<float>(k);
    return pb;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose out = a;
    out.rotation = glm::slerp(a.rotation, b.rotation, t);
    out.translation = glm::mix(a.translation, b.translation, t);
    out.scale = glm::mix(a.scale, b.scale, t);
    return out;
}

float ease(float t) {
    return t * t * (3.0f - 2.0f * t);
}
