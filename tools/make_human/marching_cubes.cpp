#include "marching_cubes.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

// Instead of the usual 256-entry triangle table, each cube's polygons are traced from its faces: every
// face contributes the segments of its marching-squares contour, and the segments chain into closed
// loops around the cube. A face shared by two cubes is resolved from its four corner values alone, so
// both cubes agree on it and the surface has no cracks, which the classic table does not guarantee on
// ambiguous faces.

namespace human {
namespace {

// Corner c of a cube is at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
constexpr std::array<std::array<int, 4>, 6> faces{{
    // Corners counter-clockwise seen from outside the cube.
    {0, 4, 6, 2}, // x = 0
    {1, 3, 7, 5}, // x = 1
    {0, 1, 5, 4}, // y = 0
    {2, 6, 7, 3}, // y = 1
    {0, 2, 3, 1}, // z = 0
    {4, 5, 7, 6}, // z = 1
}};

// Cells per block edge in the sampling pass, and how fast the field may change: a bound on its
// gradient's length, with room to spare (a true distance has 1; the body's ellipsoids and smooth
// unions stay close to that).
constexpr int block = 2;
constexpr double max_slope = 2.0;
constexpr double placeholder = 1.0; // any positive value: only its sign is ever read
constexpr char unknown = 0, evaluated = 1;

// A cube edge is named by its lower corner and its axis: 3 * corner + axis, 24 names of which 12 occur.
constexpr int edge_names = 24;

constexpr int edge_name(int a, int b) {
    const int lower = a < b ? a : b;
    const int diff = a ^ b;
    const int axis = diff == 1 ? 0 : (diff == 2 ? 1 : 2);
    return 3 * lower + axis;
}

class polygoniser {
  public:
    polygoniser(const lattice& grid, const std::function<double(const glm::dvec3&)>& field)
        : g_(grid), field_(field) {}

    surface_mesh run() {
        sample();
        edge_vertex_.assign(3 * values_.size(), -1);
        for (int i = 0; i + 1 < g_.nx; ++i)
            for (int j = 0; j + 1 < g_.ny; ++j)
                for (int k = 0; k + 1 < g_.nz; ++k) cube(i, j, k);
        return std::move(mesh_);
    }

  private:
    std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(i) * g_.ny + j) * g_.nz + k;
    }

    // Most of the lattice is air far from the body. The field is sampled exactly at the corners of
    // blocks of cells; where those values show that the whole block lies farther outside than the
    // field could fall across it, its points get a placeholder instead, unless a neighbouring block
    // needs them. Such a block holds no part of the surface, and no cell that does reads a
    // placeholder, so the mesh is the same as from sampling every point.
    void sample() {
        const std::size_t n = static_cast<std::size_t>(g_.nx) * g_.ny * g_.nz;
        values_.assign(n, 0.0);
        std::vector<char> state(n, unknown);
        auto exact = [&](int i, int j, int k) {
            const std::size_t at = index(i, j, k);
            if (state[at] != evaluated) values_[at] = field_(g_.point(i, j, k)), state[at] = evaluated;
            return values_[at];
        };
        for (int i0 = 0; i0 + 1 < g_.nx; i0 += block)
            for (int j0 = 0; j0 + 1 < g_.ny; j0 += block)
                for (int k0 = 0; k0 + 1 < g_.nz; k0 += block) {
                    const int i1 = std::min(i0 + block, g_.nx - 1), j1 = std::min(j0 + block, g_.ny - 1),
                              k1 = std::min(k0 + block, g_.nz - 1);
                    double lowest = exact(i0, j0, k0);
                    glm::dvec3 centre(0.0);
                    for (int c = 0; c < 8; ++c) {
                        const int i = c & 1 ? i1 : i0, j = c & 2 ? j1 : j0, k = c & 4 ? k1 : k0;
                        lowest = std::min(lowest, exact(i, j, k));
                        centre += g_.point(i, j, k) / 8.0;
                    }
                    double radius = 0.0;
                    for (int i = i0; i <= i1; ++i)
                        for (int j = j0; j <= j1; ++j)
                            for (int k = k0; k <= k1; ++k)
                                radius = std::max(radius, glm::length(g_.point(i, j, k) - centre));
                    if (lowest > max_slope * 2.0 * radius) continue;
                    for (int i = i0; i <= i1; ++i)
                        for (int j = j0; j <= j1; ++j)
                            for (int k = k0; k <= k1; ++k) exact(i, j, k);
                }
        for (int i = 0; i < g_.nx; ++i)
            for (int j = 0; j < g_.ny; ++j)
                for (int k = 0; k < g_.nz; ++k) {
                    const std::size_t at = index(i, j, k);
                    if (state[at] != evaluated) values_[at] = placeholder;
                    const bool boundary =
                        i == 0 || j == 0 || k == 0 || i + 1 == g_.nx || j + 1 == g_.ny || k + 1 == g_.nz;
                    if (boundary && values_[at] < 0.0)
                        throw std::logic_error("polygonise: the surface leaves the lattice");
                }
    }

    // The point where the field crosses zero on the lattice edge from (i, j, k) along `axis`: regula falsi
    // with the Illinois correction, a few steps past the linear guess. Kept a little away from the
    // ends so that no two vertices coincide and no triangle degenerates.
    std::uint32_t vertex(int i, int j, int k, int axis) {
        const std::size_t base = index(i, j, k);
        int& slot = edge_vertex_[3 * base + axis];
        if (slot >= 0) return static_cast<std::uint32_t>(slot);
        const int i1 = i + (axis == 0), j1 = j + (axis == 1), k1 = k + (axis == 2);
        const glm::dvec3 p0 = g_.point(i, j, k), p1 = g_.point(i1, j1, k1);
        double t0 = 0.0, t1 = 1.0;
        double f0 = values_[base], f1 = values_[index(i1, j1, k1)];
        int last_side = 0;
        double t = f0 / (f0 - f1);
        for (int step = 0; step < 4; ++step) {
            const double f = field_(p0 + t * (p1 - p0));
            if ((f < 0.0) == (f0 < 0.0)) {
                t0 = t, f0 = f;
                if (last_side == -1) f1 *= 0.5;
                last_side = -1;
            } else {
                t1 = t, f1 = f;
                if (last_side == 1) f0 *= 0.5;
                last_side = 1;
            }
            t = t0 + (t1 - t0) * f0 / (f0 - f1);
        }
        t = t < 0.01 ? 0.01 : (t > 0.99 ? 0.99 : t);
        slot = static_cast<int>(mesh_.positions.size());
        mesh_.positions.push_back(p0 + t * (p1 - p0));
        return static_cast<std::uint32_t>(slot);
    }

    void cube(int i, int j, int k) {
        std::array<double, 8> v{};
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) {
            v[c] = values_[index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
            inside_count += v[c] < 0.0;
        }
        if (inside_count == 0 || inside_count == 8) return;
        auto inside = [&](int c) { return v[c] < 0.0; };

        // next[e]: the edge the loop goes on to after edge e. Walking each face's contour with the inside
        // on the left (seen from outside the cube) makes every crossing the end of one segment and the
        // start of the next, so the segments chain into loops.
        std::array<int, edge_names> next{};
        next.fill(-1);
        for (const auto& face : faces) {
            std::array<int, 4> crossing{};
            std::array<bool, 4> leaves_inside{};
            int n = 0;
            for (int q = 0; q < 4; ++q) {
                const int a = face[q], b = face[(q + 1) % 4];
                if (inside(a) == inside(b)) continue;
                crossing[n] = edge_name(a, b);
                leaves_inside[n] = inside(a);
                ++n;
            }
            if (n == 2) {
                const int from = leaves_inside[0] ? 0 : 1;
                next[crossing[from]] = crossing[1 - from];
            } else if (n == 4) {
                // Two inside corners on one diagonal: the asymptotic decider says whether the bilinear
                // interpolant joins them across the face. The products are symmetric in the corners, so
                // both cubes sharing the face reach the same answer.
                const int in0 = inside(face[0]) ? 0 : 1;
                const double inside_product = v[face[in0]] * v[face[in0 + 2]];
                const double outside_product = v[face[1 - in0]] * v[face[3 - in0]];
                const bool joined = inside_product > outside_product;
                for (int t = 0; t < 4; ++t) {
                    if (!leaves_inside[t]) continue;
                    next[crossing[t]] = crossing[(t + (joined ? 1 : 3)) % 4];
                }
            }
        }

        std::array<bool, edge_names> used{};
        std::array<std::uint32_t, 12> loop{};
        for (int start = 0; start < edge_names; ++start) {
            if (next[start] < 0 || used[start]) continue;
            int n = 0;
            for (int e = start; !used[e]; e = next[e]) {
                used[e] = true;
                const int corner = e / 3, axis = e % 3;
                loop[n++] = vertex(i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1), axis);
            }
            emit(loop, n);
        }
    }

    // The loops run clockwise seen from outside the body, so the triangles take them in reverse.
    void emit(const std::array<std::uint32_t, 12>& loop, int n) {
        auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            mesh_.indices.push_back(a), mesh_.indices.push_back(b), mesh_.indices.push_back(c);
        };
        if (n == 4) {
            // The shorter diagonal gives the better pair of triangles.
            const auto& p = mesh_.positions;
            const glm::dvec3 d02 = p[loop[0]] - p[loop[2]], d13 = p[loop[1]] - p[loop[3]];
            if (glm::dot(d02, d02) <= glm::dot(d13, d13)) {
                tri(loop[0], loop[3], loop[2]);
                tri(loop[0], loop[2], loop[1]);
            } else {
                tri(loop[1], loop[0], loop[3]);
                tri(loop[1], loop[3], loop[2]);
            }
            return;
        }
        for (int t = 1; t + 1 < n; ++t) tri(loop[0], loop[t + 1], loop[t]);
    }

    const lattice& g_;
    const std::function<double(const glm::dvec3&)>& field_;
    std::vector<double> values_;
    std::vector<int> edge_vertex_;
    surface_mesh mesh_;
};

} // namespace

surface_mesh polygonise(const lattice& grid, const std::function<double(const glm::dvec3&)>& field) {
    return polygoniser(grid, field).run();
}

} // namespace human
