// Skeletal animation lab. All stages done.
#include "stages.hpp"

#include <cmath>
#include <string>
#include <glm/gtc/matrix_transform.hpp>

float ease(float x) {
    return x * x * x * (x * (x * 6.f - 15.f) + 10.f);
}

static glm::mat4 to_mat(const bone_pose& bp) {
    glm::mat4 res(1.f);
    res = glm::translate(res, bp.translation);
    res = res * glm::mat4_cast(bp.rotation);
    res = glm::scale(res, glm::vec3(bp.scale));
    return res;
}

bone_pose interpolate(const bone_pose& p0, const bone_pose& p1, float k) {
    bone_pose out;
    out.rotation = glm::slerp(p0.rotation, p1.rotation, k);
    out.scale = p0.scale + (p1.scale - p0.scale) * k;
    out.translation = p0.translation * (1.f - k) + p1.translation * k;
    return out;
}

static bone_pose to_pose(const glm::mat4& mat) {
    bone_pose res;
    float len = glm::length(glm::vec3(mat[0]));
    res.scale = len;
    glm::mat3 rot(glm::vec3(mat[0]) / len, glm::vec3(mat[1]) / len, glm::vec3(mat[2]) / len);
    res.rotation = glm::normalize(glm::quat_cast(rot));
    res.translation = glm::vec3(mat[3]);
    return res;
}

pose_blend choose_poses(float t_now, int count) {
    float fl = std::floor(t_now);
    int idx = (int)std::fmod(fl, (float)count);
    pose_blend pb;
    pb.current = idx;
    pb.next = idx + 1;
    if (pb.next >= count) pb.next = 0;
    pb.t = t_now - fl;
    return pb;
}

void upload_bone_uniforms(const bone_uniform_locations& where, const std::vector<bone_pose>& bp) {
    int cnt = (int)bp.size();
    if (cnt > max_bones) cnt = max_bones;
    for (int j = 0; j < cnt; j++) {
        glUniform4fv(where.rotation[j], 1, &bp[j].rotation[0]);
        glUniform3fv(where.translation[j], 1, &bp[j].translation[0]);
        glUniform1fv(where.scale[j], 1, &bp[j].scale);
    }
}

std::vector<bone_pose> compose_pose(const std::vector<bone>& skeleton, const pose& local_pose) {
    std::vector<glm::mat4> global(skeleton.size(), glm::mat4(1.f));
    std::vector<bone_pose> result(skeleton.size());
    for (std::size_t b = 0; b < skeleton.size(); b++) {
        glm::mat4 m = to_mat(local_pose[b]);
        int p = skeleton[b].parent_id;
        global[b] = p < 0 ? m : global[p] * m;
        result[b] = to_pose(global[b]);
    }
    return result;
}

bone_uniform_locations find_bone_uniforms(GLuint prog) {
    bone_uniform_locations l;
    for (int k = 0; k < max_bones; k++) {
        std::string suffix = "[" + std::to_string(k) + "]";
        l.rotation[k] = glGetUniformLocation(prog, ("bone_rotation" + suffix).c_str());
        l.translation[k] = glGetUniformLocation(prog, ("bone_translation" + suffix).c_str());
        l.scale[k] = glGetUniformLocation(prog, ("bone_scale" + suffix).c_str());
    }
    return l;
}
