#pragma once
// The key poses of a short dance that loops (the last pose leads back into pose 0): six for
// assets/human, eight for assets/short_human.

#include "skeleton.hpp"

#include "model/model.hpp"

#include <vector>

namespace human {

// `count` poses, even and at least 2 (else std::invalid_argument).
std::vector<pose> make_poses(const skeleton_layout& skeleton, int count);

} // namespace human
