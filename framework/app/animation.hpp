#pragma once
// How the app puts the stage functions together: the same order the slides build them up in.

#include "model/model.hpp"

#include <vector>

namespace fw {

// Stage 1 alone: one of the fixed poses, composed down the hierarchy.
std::vector<bone_pose> static_pose(const model& m, int pose_index);

// Stages 4 and 1: poses[current] and poses[next] interpolated bone by bone at `t` (already
// eased), then composed. A bad pose index throws std::out_of_range.
std::vector<bone_pose> blend_poses(const model& m, int current, int next, float t);

// Stages 4, 5 and 1: the poses around `time` (one pose per time unit), eased, interpolated bone by
// bone, then composed.
std::vector<bone_pose> animate(const model& m, float time);

} // namespace fw
