#pragma once
// What tells the generated models apart: proportions, how many bones the spine and the neck have, how
// the bones are numbered, how many poses the dance has and how fine the mesh is. The body itself (its
// surface, its skin weights) is always built for the standard human; the plan's proportions then
// stretch the finished model (body_warp.hpp), so every part still fits every other.

#include <vector>

namespace human {

// A monotone map of one axis whose slope starts at `first_slope` and changes to each bend's
// `slope_after`, smoothly over [at - width, at + width]: a body part between two bends is stretched
// by its slope. Bends are in increasing order and do not overlap.
struct axis_stretch {
    struct bend {
        double at, width, slope_after;
    };
    double first_slope = 1.0;
    std::vector<bend> bends;
    // x: the map of |x|, given the sign of x back, so that the body stays symmetric.
    bool mirrored = false;
};

enum class bone_numbering {
    as_built,      // each limb's bones one after another, root to tip (depth first)
    breadth_first, // every bone of one depth (distance from the root) before the next depth
};

struct body_plan {
    axis_stretch x, y, z{};
    int spine_bones = 1; // the spine and the neck, each cut into this many bones of equal length
    int neck_bones = 1;
    bone_numbering numbering = bone_numbering::as_built;
    int pose_count = 6; // the dance turns a full circle in this many poses; at least 2, even
    // The spacing of the lattice the surface is sampled on (lattice.cpp), and so the mesh's size.
    double body_spacing = 0.0125;
    double hand_spacing_x = 0.0045;
    double hand_magnification = 2.8;
};

// assets/human: 1.76 tall, 51 bones, 6 poses.
body_plan standard_plan();
// assets/short_human: about 1.5 tall with shorter legs and arms and a larger head, more bones in the
// spine and the neck, numbered breadth first, 8 poses, a coarser mesh.
body_plan short_plan();

} // namespace human
