#pragma once
// The six key poses of a short dance that loops (pose 5 leads back into pose 0).

#include "skeleton.hpp"

#include "model/model.hpp"

#include <vector>

namespace human {

std::vector<pose> make_poses(const skeleton_layout& skeleton);

} // namespace human
