#pragma once
// The transform of one bone, as on the slides: p -> scale * rotate(rotation, p) + translation.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

struct bone_pose {
    glm::quat rotation{1.f, 0.f, 0.f, 0.f}; // glm::quat(w, x, y, z)
    float scale = 1.f;                      // one uniform scale, as in the course's data
    glm::vec3 translation{0.f};
};

// Applies the transform to a point.
glm::vec3 apply(const bone_pose& pose, const glm::vec3& point);

// Applies the rotation and scale only: for directions such as normals
// (the scale is uniform, so a normal keeps its direction and only needs renormalising).
glm::vec3 apply_to_direction(const bone_pose& pose, const glm::vec3& direction);

// Composition: (a * b)(p) == a(b(p)). "Multiply on the left by the parent" means parent * local.
bone_pose operator*(const bone_pose& a, const bone_pose& b);

// The same transform as a 4x4 matrix, for drawing and for tests.
glm::mat4 to_matrix(const bone_pose& pose);
