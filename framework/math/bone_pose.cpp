#include "math/bone_pose.hpp"

glm::vec3 apply(const bone_pose& pose, const glm::vec3& point) {
    return pose.scale * (pose.rotation * point) + pose.translation;
}

glm::vec3 apply_to_direction(const bone_pose& pose, const glm::vec3& direction) {
    return pose.scale * (pose.rotation * direction);
}

bone_pose operator*(const bone_pose& a, const bone_pose& b) {
    bone_pose result;
    result.rotation = a.rotation * b.rotation;
    result.scale = a.scale * b.scale;
    result.translation = a.scale * (a.rotation * b.translation) + a.translation;
    return result;
}

glm::mat4 to_matrix(const bone_pose& pose) {
    glm::mat4 m = glm::mat4_cast(pose.rotation) * pose.scale;
    m[3] = glm::vec4(pose.translation, 1.f);
    return m;
}
