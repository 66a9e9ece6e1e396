#pragma once
// The bone layout of the generated human and the few body measurements that the surface, the skin
// weights and the poses all have to agree on.
//
// Conventions: Z up, feet on z = 0, about 1.76 tall; the character faces -Y, so its left side is +X.
// Rest pose: an A pose, arms 30 degrees below horizontal, palms towards the thighs, thumbs forward.
// Every bone's rest orientation is the identity, so a bone's local frame at rest is the model frame.

#include "body_plan.hpp"

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace human {

inline constexpr int left = 0;          // +X
inline constexpr int right = 1;         // -X
inline constexpr int finger_count = 5;  // thumb, index, middle, ring, little
inline constexpr int phalanx_count = 3; // the thumb's first "phalanx" is its metacarpal

struct bone_def {
    std::string name;
    int parent = -1;
    glm::dvec3 joint{0.0}; // the point the bone turns about
    glm::dvec3 tail{0.0};  // where its main child starts, or its tip
    // How thick the flesh is around the joint and the tail: the limbs' surface is built from these,
    // and the skin weights measure distances in these units.
    double joint_radius = 0.05;
    double tail_radius = 0.05;
    // The segment the skin weights measure distances to: joint to tail unless the flesh the bone moves
    // lies elsewhere (the heel behind the ankle).
    glm::dvec3 weight_from{0.0};
    glm::dvec3 weight_to{0.0};
};

struct limb_bones {
    int clavicle = -1, upper_arm = -1, forearm = -1, hand = -1;
    std::array<std::array<int, phalanx_count>, finger_count> fingers{};
    int thigh = -1, shin = -1, foot = -1, toes = -1;
};

// Directions on one hand in the rest pose.
struct hand_frame {
    glm::dvec3 along;       // wrist to fingertips
    glm::dvec3 across;      // thumb side to little finger side
    glm::dvec3 palm_normal; // out of the palm
};

struct skeleton_layout {
    std::vector<bone_def> bones; // topologically sorted, root first
    int root = -1, chest = -1, head = -1;
    std::vector<int> spine, neck; // bottom to top: the plan's spine_bones and neck_bones
    std::array<limb_bones, 2> limbs{};
    std::array<hand_frame, 2> hands{};
    std::array<glm::dvec3, 2> arm_direction{}; // shoulder to wrist, rest pose

    std::vector<int> children(int bone) const;
};

// x -> -x: the right side is built as the mirror image of the left.
glm::dvec3 to_side(const glm::dvec3& left_side_point, int side);

// The hand's rest frame for an arm pointing along `left_arm` on the left side, mirrored for the right.
hand_frame hand_frame_along(const glm::dvec3& left_arm, int side);

// At the standard proportions (the plan's stretch is applied later, body_warp.hpp), with the plan's
// spine, neck and numbering.
skeleton_layout build_skeleton(const body_plan& plan = standard_plan());

} // namespace human
