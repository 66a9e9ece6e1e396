#include "lattice.hpp"

#include "detmath.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace human {
namespace {

// Lines along y and z are shared by all columns, so their range is the body's bounding box plus air;
// the extra air is where the hand columns take the lines they pull in.
constexpr double y_min = -0.27, y_max = 0.23;
constexpr double z_min = -0.012, z_max = 1.78;

// Columns blend from body lines to hand lines over the forearm, where only the arm is in the column.
constexpr double blend_start_x = 0.46, blend_end_x = 0.60;
// Room around the hand for the palm's width and a few fine cells of air.
constexpr double hand_margin = 0.025;

std::vector<double> uniform_lines(double from, double to, double spacing) {
    const int n = static_cast<int>(std::ceil((to - from) / spacing)) + 1;
    std::vector<double> lines(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) lines[static_cast<std::size_t>(i)] = from + (to - from) * i / (n - 1);
    return lines;
}

// A piecewise linear, increasing map of [lo, hi] onto itself whose slope is 1 / magnification on the
// band [band_lo, band_hi] and the same steeper slope on both sides of it.
struct band_map {
    double lo, hi, band_lo, band_hi, u_lo, u_hi;

    band_map(double lo_, double hi_, double band_lo_, double band_hi_, double magnification)
        : lo(lo_), hi(hi_), band_lo(band_lo_), band_hi(band_hi_) {
        const double u_band = magnification * (band_hi - band_lo);
        const double u_air = (hi - lo) - u_band;
        if (u_air <= 0.0) throw std::logic_error("lattice: the hand band does not fit");
        const double air_slope = ((band_lo - lo) + (hi - band_hi)) / u_air;
        u_lo = lo + (band_lo - lo) / air_slope;
        u_hi = u_lo + u_band;
    }

    double operator()(double u) const {
        if (u <= u_lo) return lo + (u - lo) * (band_lo - lo) / (u_lo - lo);
        if (u >= u_hi) return hi - (hi - u) * (hi - band_hi) / (hi - u_hi);
        return band_lo + (u - u_lo) * (band_hi - band_lo) / (u_hi - u_lo);
    }
};

double hand_weight(double x) {
    return smoothstep(blend_start_x, blend_end_x, std::abs(x));
}

struct box {
    glm::dvec3 lo{1e9}, hi{-1e9};
    void add(const glm::dvec3& p, double r) {
        lo = glm::min(lo, p - glm::dvec3(r));
        hi = glm::max(hi, p + glm::dvec3(r));
    }
};

// The left hand and the forearm: the band of fine lines must hold the hand in the hand columns and the
// forearm in the columns that blend towards them.
box hand_box(const skeleton_layout& skel) {
    const limb_bones& limb = skel.limbs[left];
    box b;
    std::vector<int> bones{limb.forearm, limb.hand};
    for (const auto& finger : limb.fingers) bones.insert(bones.end(), finger.begin(), finger.end());
    for (int i : bones) {
        b.add(skel.bones[i].joint, hand_margin);
        b.add(skel.bones[i].tail, hand_margin);
    }
    return b;
}

std::vector<double> x_lines(double x_extent, const body_plan& plan) {
    std::vector<double> half{0.0};
    while (half.back() < x_extent) {
        const double s = hand_weight(half.back());
        half.push_back(half.back() + (1.0 - s) * plan.body_spacing + s * plan.hand_spacing_x);
    }
    std::vector<double> lines;
    for (std::size_t i = half.size() - 1; i > 0; --i) lines.push_back(-half[i]);
    lines.insert(lines.end(), half.begin(), half.end());
    return lines;
}

} // namespace

lattice make_body_lattice(const skeleton_layout& skeleton, const body_plan& plan) {
    const box hand = hand_box(skeleton);
    lattice g;
    g.x = x_lines(hand.hi.x, plan);
    const std::vector<double> body_y = uniform_lines(y_min, y_max, plan.body_spacing);
    const std::vector<double> body_z = uniform_lines(z_min, z_max, plan.body_spacing);
    g.nx = static_cast<int>(g.x.size());
    g.ny = static_cast<int>(body_y.size());
    g.nz = static_cast<int>(body_z.size());
    const band_map hand_y(y_min, y_max, hand.lo.y, hand.hi.y, plan.hand_magnification);
    const band_map hand_z(z_min, z_max, hand.lo.z, hand.hi.z, plan.hand_magnification);
    g.y.reserve(static_cast<std::size_t>(g.nx) * g.ny);
    g.z.reserve(static_cast<std::size_t>(g.nx) * g.nz);
    for (double x : g.x) {
        const double s = hand_weight(x);
        for (double y : body_y) g.y.push_back((1.0 - s) * y + s * hand_y(y));
        for (double z : body_z) g.z.push_back((1.0 - s) * z + s * hand_z(z));
    }
    return g;
}

} // namespace human
