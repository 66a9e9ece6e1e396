#pragma once
// The transform of one bone, as on the slides: p -> scale * rotate(rotation, p) + translation.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstddef>

// The course's GLM kept a quaternion in memory as (w, x, y, z), the order of the shader's vec4, and
// students upload it that way (glUniform4fv with &q[0] or glm::value_ptr(q)). Debian's GLM does so
// only with GLM_FORCE_QUAT_DATA_WXYZ (CMakeLists.txt defines it); without it such correct code
// would send (x, y, z, w) and fail stage 2. Every student file includes this header.
static_assert(offsetof(glm::quat, w) == 0 && offsetof(glm::quat, x) == sizeof(float) &&
                  offsetof(glm::quat, y) == 2 * sizeof(float) && offsetof(glm::quat, z) == 3 * sizeof(float),
              "glm::quat must store (w, x, y, z) in memory: compile with -DGLM_FORCE_QUAT_DATA_WXYZ "
              "(the project's CMakeLists.txt defines it), with a GLM that honours it (0.9.9.8 does)");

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
