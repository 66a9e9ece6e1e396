#pragma once
// Marching cubes on a curvilinear lattice: a closed, consistently wound triangle mesh of the zero set of
// a field that is positive (outside) on the lattice's boundary and changes by at most 2 per unit length,
// as a signed distance or anything close to one does. Vertices sit on lattice edges and are shared by
// all the triangles around them.

#include "lattice.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace human {

struct surface_mesh {
    std::vector<glm::dvec3> positions;
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise seen from the positive side
};

surface_mesh polygonise(const lattice& grid, const std::function<double(const glm::dvec3&)>& field);

} // namespace human
