#include "body_sdf.hpp"

#include <algorithm>
#include <cmath>

namespace human {
namespace {

// How softly parts merge: wide for the trunk's masses, narrow where separate parts (fingers) must not
// melt together.
constexpr double blend_trunk = 0.06;
constexpr double blend_neck = 0.04;
constexpr double blend_head = 0.04;
constexpr double blend_arm_to_trunk = 0.035;
constexpr double blend_leg_to_trunk = 0.05;
constexpr double blend_fingers_to_palm = 0.008;
constexpr double blend_finger_to_finger = 0.003;
constexpr double blend_thumb_to_palm = 0.012;
constexpr double blend_hand_to_arm = 0.02;
constexpr double blend_sole = 0.004;

// A smooth minimum lies at most k/4 below the plain minimum: what a culling bound has to allow for.
double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

double smax(double a, double b, double k) {
    return -smin(-a, -b, k);
}

double dot2(const glm::dvec3& v) {
    return glm::dot(v, v);
}

double sign(double x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// Inigo Quilez's exact distance to a capsule whose radius changes linearly from a to b.
double sd(const round_cone& c, const glm::dvec3& p) {
    const glm::dvec3 ba = c.b - c.a;
    const double l2 = dot2(ba);
    const double rr = c.ra - c.rb;
    const double a2 = l2 - rr * rr;
    const double il2 = 1.0 / l2;
    const glm::dvec3 pa = p - c.a;
    const double y = glm::dot(pa, ba);
    const double z = y - l2;
    const double x2 = dot2(pa * l2 - ba * y);
    const double y2 = y * y * l2;
    const double z2 = z * z * l2;
    const double k = sign(rr) * rr * rr * x2;
    if (sign(z) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - c.rb;
    if (sign(y) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - c.ra;
    return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - c.ra;
}

// Quilez's approximation: exact on the surface and along the axes, close elsewhere.
double sd(const ellipsoid& e, const glm::dvec3& p) {
    const glm::dvec3 q = (p - e.centre) / e.radii;
    const double k0 = glm::length(q);
    const double k1 = glm::length(q / e.radii);
    if (k1 == 0.0) return -std::min(e.radii.x, std::min(e.radii.y, e.radii.z));
    return k0 * (k0 - 1.0) / k1;
}

// Squashing space along y keeps the field's sign right; scaling it back by the squash factor keeps
// it from overestimating the distance.
double sd(const flattened_cone& f, const glm::dvec3& p) {
    const double y0 = f.shape.a.y;
    return sd(f.shape, {p.x, y0 + (p.y - y0) / f.depth_ratio, p.z}) * f.depth_ratio;
}

double sd(const rounded_box& b, const glm::dvec3& p) {
    const glm::dvec3 local = glm::transpose(b.axes) * (p - b.centre);
    const glm::dvec3 q = glm::abs(local) - (b.half_size - glm::dvec3(b.rounding));
    return glm::length(glm::max(q, glm::dvec3(0.0))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0) -
           b.rounding;
}

round_cone cone(const glm::dvec3& a, double ra, const glm::dvec3& b, double rb) {
    return {a, b, ra, rb};
}

round_cone bone_cone(const bone_def& b) {
    return {b.joint, b.tail, b.joint_radius, b.tail_radius};
}

void grow(bounding_sphere& s, const glm::dvec3& p, double r) {
    s.radius = std::max(s.radius, glm::length(p - s.centre) + r);
}

} // namespace

body_sdf::body_sdf(const skeleton_layout& skel) {
    // The trunk, facing -Y. The ribcage is widest under the arms and narrows to the waist: a tapered capsule,
    // flattened front to back. Its rounded top gives the slope from the neck to the shoulders.
    ribcage_ = {cone({0.0, 0.006, 1.17}, 0.126, {0.0, 0.006, 1.335}, 0.148), 0.7};
    torso_ = {
        {{0.0, 0.01, 0.93}, {0.155, 0.105, 0.11}},       // pelvis
        {{0.0, -0.006, 1.075}, {0.122, 0.088, 0.12}},    // abdomen
        {{0.055, -0.062, 1.325}, {0.068, 0.045, 0.058}}, // chest
        {{-0.055, -0.062, 1.325}, {0.068, 0.045, 0.058}},
        {{0.068, 0.045, 0.875}, {0.078, 0.066, 0.085}}, // buttocks
        {{-0.068, 0.045, 0.875}, {0.078, 0.066, 0.085}},
    };
    // The trapezius slopes from the neck down to the shoulders.
    for (int side = 0; side < 2; ++side)
        trapezius_[side] = cone({0.0, 0.022, 1.468}, 0.052, to_side({0.15, 0.014, 1.432}, side), 0.036);
    neck_ = cone({0.0, 0.014, 1.40}, 0.06, {0.0, 0.008, 1.585}, 0.05);
    cranium_ = {{0.0, 0.012, 1.668}, {0.078, 0.097, 0.098}};
    face_ = {{0.0, -0.03, 1.618}, {0.062, 0.07, 0.078}};
    for (int side = 0; side < 2; ++side)
        jaw_[side] =
            cone(to_side({0.052, 0.0, 1.605}, side), 0.022, to_side({0.014, -0.068, 1.562}, side), 0.019);
    nose_ = {{0.0, -0.098, 1.632}, {0.011, 0.016, 0.022}};
    ears_[0] = {{0.077, 0.014, 1.64}, {0.011, 0.02, 0.03}};
    ears_[1] = {{-0.077, 0.014, 1.64}, {0.011, 0.02, 0.03}};

    for (int side = 0; side < 2; ++side) {
        const limb_bones& limb = skel.limbs[side];
        const hand_frame& h = skel.hands[side];
        const glm::dvec3 arm_dir = skel.arm_direction[side];
        const bone_def& upper = skel.bones[limb.upper_arm];
        const bone_def& fore = skel.bones[limb.forearm];
        const bone_def& hand = skel.bones[limb.hand];
        arm_shape& a = arms_[side];
        a.deltoid = cone(upper.joint + to_side({-0.008, 0.0, -0.002}, side), 0.047,
                         upper.joint + 0.09 * arm_dir, 0.043);
        a.upper = bone_cone(upper);
        a.forearm = bone_cone(fore);
        a.forearm_bulk = cone(fore.joint + 0.03 * arm_dir, 0.043, fore.joint + 0.13 * arm_dir, 0.032);

        hand_shape& hs = a.hand;
        hs.palm.centre = hand.joint + 0.056 * h.along;
        hs.palm.axes = glm::dmat3(h.along, h.across, h.palm_normal);
        hs.palm.half_size = {0.039, 0.039, 0.0135};
        hs.palm.rounding = 0.0115;
        // The heel of the hand, rounding off the palm's wrist end into the forearm.
        hs.heel = cone(hand.joint + 0.004 * h.along + 0.002 * h.palm_normal, 0.022,
                       hand.joint + 0.045 * h.along + 0.002 * h.palm_normal, 0.02);
        const bone_def& thumb_base = skel.bones[limb.fingers[0][0]];
        hs.thenar = cone(hand.joint + 0.02 * h.along - 0.012 * h.across + 0.003 * h.palm_normal, 0.015,
                         thumb_base.tail, 0.0105);
        for (int k = 0; k < phalanx_count; ++k) hs.thumb[k] = bone_cone(skel.bones[limb.fingers[0][k]]);
        for (int f = 1; f < finger_count; ++f)
            for (int k = 0; k < phalanx_count; ++k)
                hs.fingers[f - 1][k] = bone_cone(skel.bones[limb.fingers[f][k]]);

        a.bound.centre = 0.5 * (upper.joint + hand.tail);
        grow(a.bound, a.deltoid.a, a.deltoid.ra);
        grow(a.bound, hand.joint, 0.1);
        grow(a.bound, hand.tail, 0.1);

        const bone_def& thigh = skel.bones[limb.thigh];
        const bone_def& shin = skel.bones[limb.shin];
        leg_shape& l = legs_[side];
        l.thigh = bone_cone(thigh);
        l.quadriceps = cone(thigh.joint + glm::dvec3(0.0, -0.012, -0.12), 0.07,
                            shin.joint + glm::dvec3(0.0, -0.012, 0.12), 0.054);
        l.knee = cone(shin.joint + glm::dvec3(0.0, -0.006, 0.02), 0.05,
                      shin.joint + glm::dvec3(0.0, -0.004, -0.03), 0.047);
        l.shin = bone_cone(shin);
        l.calf = cone(shin.joint + glm::dvec3(0.0, 0.02, -0.07), 0.05,
                      shin.tail + glm::dvec3(0.0, 0.012, 0.16), 0.037);
        l.ankle = {shin.tail + glm::dvec3(0.0, 0.0, -0.005), {0.037, 0.032, 0.03}};
        l.foot = {to_side({0.112, -0.035, 0.03}, side), {0.046, 0.115, 0.048}};
        l.heel = {to_side({0.11, 0.045, 0.04}, side), {0.036, 0.04, 0.04}};
        l.toes = {to_side({0.118, -0.145, 0.02}, side), {0.046, 0.042, 0.021}};
        l.bound.centre = 0.5 * (thigh.joint + to_side({0.11, -0.05, 0.0}, side));
        grow(l.bound, thigh.joint, thigh.joint_radius);
        grow(l.bound, to_side({0.12, -0.2, 0.0}, side), 0.05);
        grow(l.bound, to_side({0.11, 0.09, 0.0}, side), 0.05);
    }
}

double body_sdf::trunk(const glm::dvec3& p) const {
    double d = sd(ribcage_, p);
    for (const ellipsoid& e : torso_) d = smin(d, sd(e, p), blend_trunk);
    d = smin(d, std::min(sd(trapezius_[0], p), sd(trapezius_[1], p)), blend_trunk);
    d = smin(d, sd(neck_, p), blend_neck);
    double head = smin(sd(cranium_, p), sd(face_, p), blend_head);
    head = smin(head, std::min(sd(jaw_[0], p), sd(jaw_[1], p)), 0.03);
    head = smin(head, sd(nose_, p), 0.012);
    head = smin(head, std::min(sd(ears_[0], p), sd(ears_[1], p)), 0.008);
    return smin(d, head, 0.03);
}

double body_sdf::arm(const arm_shape& a, const glm::dvec3& p) const {
    double d = smin(sd(a.deltoid, p), sd(a.upper, p), 0.03);
    d = smin(d, sd(a.forearm, p), 0.015);
    d = smin(d, sd(a.forearm_bulk, p), 0.02);

    const hand_shape& h = a.hand;
    double hand = smin(sd(h.palm, p), sd(h.heel, p), 0.02);
    hand = smin(hand, sd(h.thenar, p), 0.012);
    // Neighbouring fingers meet only with a tiny blend: enough to round the crease between them (whose
    // normals would otherwise flip between the two), too little to fill the gap.
    double fingers = 1e9;
    for (const auto& finger : h.fingers) {
        double one = sd(finger[0], p);
        for (int k = 1; k < phalanx_count; ++k) one = std::min(one, sd(finger[k], p));
        fingers = smin(fingers, one, blend_finger_to_finger);
    }
    hand = smin(hand, fingers, blend_fingers_to_palm);
    double thumb = sd(h.thumb[0], p);
    for (int k = 1; k < phalanx_count; ++k) thumb = std::min(thumb, sd(h.thumb[k], p));
    hand = smin(hand, thumb, blend_thumb_to_palm);
    return smin(d, hand, blend_hand_to_arm);
}

double body_sdf::leg(const leg_shape& l, const glm::dvec3& p) const {
    double d = smin(sd(l.thigh, p), sd(l.quadriceps, p), 0.04);
    d = smin(d, sd(l.knee, p), 0.03);
    d = smin(d, sd(l.shin, p), 0.02);
    d = smin(d, sd(l.calf, p), 0.03);
    double foot = smin(sd(l.foot, p), sd(l.heel, p), 0.03);
    foot = smin(foot, sd(l.toes, p), 0.02);
    foot = smin(foot, sd(l.ankle, p), 0.03);
    d = smin(d, foot, 0.03);
    // Flat soles standing on z = 0.
    return smax(d, -p.z, blend_sole);
}

double body_sdf::evaluate(const glm::dvec3& p, bool cull) const {
    double d = trunk(p);
    // A part whose lower bound is more than the blend width above the field so far cannot change it.
    // The bound allows for the smooth unions and for the approximate ellipsoids of the feet.
    constexpr double slack = 0.05;
    for (const arm_shape& a : arms_) {
        if (cull && glm::length(p - a.bound.centre) - a.bound.radius - slack > d + blend_arm_to_trunk)
            continue;
        d = smin(d, arm(a, p), blend_arm_to_trunk);
    }
    double legs = 1e9;
    bool any_leg = false;
    for (const leg_shape& l : legs_) {
        if (cull && glm::length(p - l.bound.centre) - l.bound.radius - slack > d + blend_leg_to_trunk)
            continue;
        legs = std::min(legs, leg(l, p));
        any_leg = true;
    }
    if (any_leg) d = smin(d, legs, blend_leg_to_trunk);
    return d;
}

double body_sdf::distance(const glm::dvec3& p) const {
    return evaluate(p, true);
}

double body_sdf::distance_without_culling(const glm::dvec3& p) const {
    return evaluate(p, false);
}

glm::dvec3 body_sdf::normal(const glm::dvec3& p) const {
    constexpr double h = 2e-4;
    const glm::dvec3 g{distance(p + glm::dvec3(h, 0, 0)) - distance(p - glm::dvec3(h, 0, 0)),
                       distance(p + glm::dvec3(0, h, 0)) - distance(p - glm::dvec3(0, h, 0)),
                       distance(p + glm::dvec3(0, 0, h)) - distance(p - glm::dvec3(0, 0, h))};
    return glm::normalize(g);
}

} // namespace human
