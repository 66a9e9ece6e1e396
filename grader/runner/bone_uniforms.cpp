#include "runner/bone_uniforms.hpp"

#include <string>

namespace grader {

bone_uniform_locations grader_bone_uniforms(GLuint program) {
    bone_uniform_locations l;
    for (int i = 0; i < max_bones; ++i) {
        const std::string index = "[" + std::to_string(i) + "]";
        l.rotation[i] = glGetUniformLocation(program, ("bone_rotation" + index).c_str());
        l.translation[i] = glGetUniformLocation(program, ("bone_translation" + index).c_str());
        l.scale[i] = glGetUniformLocation(program, ("bone_scale" + index).c_str());
    }
    return l;
}

static void set_bone(const bone_uniform_locations& l, int i, const bone_pose& p) {
    glUniform4f(l.rotation[i], p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
    glUniform3f(l.translation[i], p.translation.x, p.translation.y, p.translation.z);
    glUniform1f(l.scale[i], p.scale);
}

void fill_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& poses) {
    for (int i = 0; i < static_cast<int>(poses.size()) && i < max_bones; ++i)
        set_bone(locations, i, poses[i]);
}

void fill_bone_uniforms(const bone_uniform_locations& locations, const bone_pose& pose, int count) {
    for (int i = 0; i < count && i < max_bones; ++i) set_bone(locations, i, pose);
}

bone_pose sentinel_pose() {
    return {glm::quat(-7.f, -7.f, -7.f, -7.f), -7.f, glm::vec3(-7.f)};
}

bone_pose read_bone_uniform(GLuint program, const bone_uniform_locations& l, int i) {
    float r[4] = {0, 0, 0, 0}, t[3] = {0, 0, 0}, s = 0.f;
    if (l.rotation[i] >= 0) glGetUniformfv(program, l.rotation[i], r);
    if (l.translation[i] >= 0) glGetUniformfv(program, l.translation[i], t);
    if (l.scale[i] >= 0) glGetUniformfv(program, l.scale[i], &s);
    return {glm::quat(r[0], r[1], r[2], r[3]), s, glm::vec3(t[0], t[1], t[2])};
}

} // namespace grader
