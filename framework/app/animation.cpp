#include "app/animation.hpp"

#include "stages.hpp"

#include <stdexcept>
#include <string>

namespace fw {

std::vector<bone_pose> static_pose(const model& m, int pose_index) {
    return compose_pose(m.bones, m.poses.at(static_cast<std::size_t>(pose_index)));
}

std::vector<bone_pose> blend_poses(const model& m, int current, int next, float t) {
    // A student's choose_poses may return anything: say so in the student's terms, not at()'s.
    const int count = static_cast<int>(m.poses.size());
    for (const int index : {current, next})
        if (index < 0 || index >= count)
            throw std::out_of_range("choose_poses gave pose " + std::to_string(index) +
                                    ", but the poses are 0 to " + std::to_string(count - 1) + " (current " +
                                    std::to_string(current) + ", next " + std::to_string(next) +
                                    "): wrap around with % pose_count");
    const pose& from = m.poses[static_cast<std::size_t>(current)];
    const pose& to = m.poses[static_cast<std::size_t>(next)];
    pose local(m.bones.size());
    for (std::size_t i = 0; i < local.size(); ++i) local[i] = interpolate(from[i], to[i], t);
    return compose_pose(m.bones, local);
}

std::vector<bone_pose> animate(const model& m, float time) {
    const pose_blend blend = choose_poses(time, static_cast<int>(m.poses.size()));
    return blend_poses(m, blend.current, blend.next, ease(blend.t));
}

} // namespace fw
