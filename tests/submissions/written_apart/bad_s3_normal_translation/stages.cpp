// Practice 10: skeletal animation -- done with 4x4 matrices, because I find them easier to reason about.
#include "stages.hpp"

#include <cmath>
#include <string>
#include <glm/gtc/matrix_transform.hpp>

static bone_pose from_matrix(const glm::mat4& m) {
    bone_pose p;
    float s = glm::length(glm::vec3(m[0]));
    p.scale = s;
    glm::mat3 r(glm::vec3(m[0]) / s, glm::vec3(m[1]) / s, glm::vec3(m[2]) / s);
    p.rotation = glm::normalize(glm::quat_cast(r));
    p.translation = glm::vec3(m[3]);
    return p;
}

static glm::mat4 make_matrix(const bone_pose& p) {
    glm::mat4 m(1.f);
    m = glm::translate(m, p.translation);
    m = m * glm::mat4_cast(p.rotation);
    m = glm::scale(m, glm::vec3(p.scale));
    return m;
}

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<glm::mat4> world(bones.size(), glm::mat4(1.f));
    std::vector<bone_pose> out(bones.size());
    for (std::size_t i = 0; i < bones.size(); i++) {
        glm::mat4 local = make_matrix(pose[i]);
        int parent = bones[i].parent_id;
        world[i] = parent < 0 ? local : world[parent] * local;
        out[i] = from_matrix(world[i]);
    }
    return out;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations loc;
    for (int i = 0; i < max_bones; i++) {
        std::string idx = "[" + std::to_string(i) + "]";
        loc.rotation[i] = glGetUniformLocation(program, ("bone_rotation" + idx).c_str());
        loc.translation[i] = glGetUniformLocation(program, ("bone_translation" + idx).c_str());
        loc.scale[i] = glGetUniformLocation(program, ("bone_scale" + idx).c_str());
    }
    return loc;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    int n = (int)bone_poses.size();
    if (n > max_bones) n = max_bones;
    for (int i = 0; i < n; i++) {
        glUniform4fv(locations.rotation[i], 1, &bone_poses[i].rotation[0]);
        glUniform3fv(locations.translation[i], 1, &bone_poses[i].translation[0]);
        glUniform1fv(locations.scale[i], 1, &bone_poses[i].scale);
    }
}

pose_blend choose_poses(float time, int pose_count) {
    float whole = std::floor(time);
    int cur = (int)std::fmod(whole, (float)pose_count);
    pose_blend b;
    b.current = cur;
    b.next = cur + 1;
    if (b.next >= pose_count) b.next = 0;
    b.t = time - whole;
    return b;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose r;
    r.rotation = glm::slerp(a.rotation, b.rotation, t);
    r.scale = a.scale + (b.scale - a.scale) * t;
    r.translation = a.translation * (1.f - t) + b.translation * t;
    return r;
}

float ease(float t) {
    // smootherstep
    return t * t * t * (t * (t * 6.f - 15.f) + 10.f);
}
