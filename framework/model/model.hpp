#pragma once
// The skinned model as plain data: what the asset files hold, after loading and validation.

#include "math/bone_pose.hpp"

#include <array>
#include <cstdint>
#include <vector>

// The shader declares its bone arrays with this size; a model may use fewer bones.
inline constexpr int max_bones = 64;

struct bone {
    int parent_id = -1;                     // -1 for the root; otherwise smaller than this bone's own index
    glm::vec3 offset{0.f};                  // the joint's position in model space, in the rest pose
    glm::quat rotation{1.f, 0.f, 0.f, 0.f}; // the bone's rest orientation in model space
};

struct vertex {
    glm::vec3 position{0.f}; // model space, rest pose
    glm::vec3 normal{0.f, 0.f, 1.f};
    std::array<std::uint8_t, 2> bone_id{0, 0};       // -> in_bone_id (ivec2)
    std::array<std::uint8_t, 2> bone_weight{255, 0}; // -> in_bone_weight (vec2, normalised: /255)
};

struct mesh {
    std::vector<vertex> vertices;
    std::vector<std::uint32_t> indices; // triangles, three per face
};

// One pose: a transform per bone, relative to the parent and to the rest pose.
using pose = std::vector<bone_pose>;

struct model {
    mesh skin;
    std::vector<bone> bones; // topologically sorted: a parent comes before its children
    std::vector<pose> poses; // at least one; the course's data has six
};
