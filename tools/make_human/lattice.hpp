#pragma once
// The points the body's field is sampled at. One regular lattice would need cells of a few millimetres
// everywhere to resolve the fingers, several times the vertex budget; instead the lattice is curvilinear:
// along x the lines crowd together over the hands, and in the columns over the hands the y and z lines
// are pulled in towards the hand from the empty air around it. Each column's lines stay in order, so
// the cells still tile space and the polygoniser's surface stays closed.

#include "skeleton.hpp"

#include <vector>

namespace human {

struct lattice {
    int nx = 0, ny = 0, nz = 0;
    std::vector<double> x; // nx
    std::vector<double> y; // nx * ny: the y lines of column i start at y[i * ny]
    std::vector<double> z; // nx * nz

    glm::dvec3 point(int i, int j, int k) const {
        return {x[static_cast<std::size_t>(i)], y[static_cast<std::size_t>(i) * ny + j],
                z[static_cast<std::size_t>(i) * nz + k]};
    }
};

// Cells of the plan's body_spacing over the trunk, head, legs and upper arms; over the hands
// hand_spacing_x along x and body_spacing / hand_magnification along y and z.
lattice make_body_lattice(const skeleton_layout& skeleton, const body_plan& plan);

} // namespace human
