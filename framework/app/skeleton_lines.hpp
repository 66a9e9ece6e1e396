#pragma once
// The skeleton drawn over the mesh: a segment from each posed parent joint to its posed child joint.

#include "model/model.hpp"

#include <vector>

namespace fw {

struct line_vertex {
    glm::vec3 position; // model space
    glm::vec3 color;
};

// Two vertices per bone that has a parent, in model space. A joint moves with its own bone's
// transform: bone_poses[i] applied to bones[i].offset.
std::vector<line_vertex> skeleton_lines(const std::vector<bone>& bones,
                                        const std::vector<bone_pose>& bone_poses);

} // namespace fw
