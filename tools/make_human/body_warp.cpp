#include "body_warp.hpp"

#include "detmath.hpp"

namespace human {
namespace {

// The integral of smoothstep(a, b, u) from a: the slope of a bend grows as smoothstep does.
double ramp_integral(double a, double b, double u) {
    if (u <= a) return 0.0;
    if (u >= b) return 0.5 * (b - a) + (u - b);
    const double t = (u - a) / (b - a);
    return (b - a) * (t * t * t - 0.5 * t * t * t * t);
}

// The map of u >= 0 and its slope there: each bend adds its change of slope, grown by smoothstep, to
// the slope and the integral of that to the value.
struct stretched {
    double value, slope;
};
stretched stretch_from_zero(const axis_stretch& a, double u) {
    stretched result{a.first_slope * u, a.first_slope};
    double slope = a.first_slope;
    for (const axis_stretch::bend& b : a.bends) {
        const double from = b.at - b.width, to = b.at + b.width, change = b.slope_after - slope;
        result.value += change * ramp_integral(from, to, u);
        result.slope += change * smoothstep(from, to, u);
        slope = b.slope_after;
    }
    return result;
}

double stretch(const axis_stretch& a, double u) {
    if (a.mirrored && u < 0.0) return -stretch_from_zero(a, -u).value;
    return stretch_from_zero(a, u).value;
}

double slope(const axis_stretch& a, double u) {
    return stretch_from_zero(a, a.mirrored && u < 0.0 ? -u : u).slope;
}

bool is_identity(const axis_stretch& a) {
    return a.first_slope == 1.0 && a.bends.empty();
}

} // namespace

bool body_warp::identity() const {
    return is_identity(x_) && is_identity(y_) && is_identity(z_);
}

glm::dvec3 body_warp::point(const glm::dvec3& p) const {
    return {stretch(x_, p.x), stretch(y_, p.y), stretch(z_, p.z)};
}

glm::dvec3 body_warp::normal(const glm::dvec3& p, const glm::dvec3& n) const {
    return glm::normalize(glm::dvec3(n.x / slope(x_, p.x), n.y / slope(y_, p.y), n.z / slope(z_, p.z)));
}

void body_warp::apply(skeleton_layout& s) const {
    // Recomputed, the standard arms' directions would differ from the built ones in the last bits.
    if (identity()) return;
    for (bone_def& b : s.bones) {
        b.joint = point(b.joint);
        b.tail = point(b.tail);
        b.weight_from = point(b.weight_from);
        b.weight_to = point(b.weight_to);
    }
    for (int side = 0; side < 2; ++side) {
        const limb_bones& limb = s.limbs[side];
        s.arm_direction[side] = glm::normalize(s.bones[limb.hand].joint - s.bones[limb.upper_arm].joint);
    }
    for (int side = 0; side < 2; ++side) s.hands[side] = hand_frame_along(s.arm_direction[left], side);
}

} // namespace human
