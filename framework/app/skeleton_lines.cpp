#include "app/skeleton_lines.hpp"

namespace fw {

std::vector<line_vertex> skeleton_lines(const std::vector<bone>& bones,
                                        const std::vector<bone_pose>& bone_poses) {
    std::vector<line_vertex> lines;
    const glm::vec3 parent_color{1.f, 0.85f, 0.2f}, child_color{1.f, 0.3f, 0.1f};
    for (std::size_t i = 0; i < bones.size() && i < bone_poses.size(); ++i) {
        const int parent = bones[i].parent_id;
        if (parent < 0) continue;
        lines.push_back({apply(bone_poses[parent], bones[parent].offset), parent_color});
        lines.push_back({apply(bone_poses[i], bones[i].offset), child_color});
    }
    return lines;
}

} // namespace fw
