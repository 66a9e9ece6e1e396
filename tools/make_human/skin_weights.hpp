#pragma once
// Two bone influences per vertex, from the distances to the bones' segments.

#include "skeleton.hpp"

#include "model/model.hpp"

#include <vector>

namespace human {

// Fills bone_id and bone_weight of every vertex from its rest position.
void assign_skin_weights(const skeleton_layout& skeleton, const std::vector<glm::dvec3>& positions,
                         std::vector<vertex>& vertices);

} // namespace human
