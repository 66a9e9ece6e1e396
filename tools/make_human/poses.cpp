#include "poses.hpp"

#include "detmath.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// A pose stores, per bone, a transform relative to the parent and to the rest pose: the parent's global
// transform times it gives the bone's global transform, which applies to rest-pose vertices. Because
// every rest orientation is the identity, a bone's local rotation is written in model-space axes, and
// turning bone i by R about its rest joint j is the transform p -> s R (p - j) + j, whose translation is
// j - s R j; the joint then stays where the parent has taken it.
//
// The dance is a twist that turns, one key pose a second, a full circle in the whole loop. The hips and
// the shoulders swing against each other. With six poses the hips turn 135 degrees in one step while
// the shoulders hold, then the shoulders turn 120 while the hips swing back 15, so pose 5 (root turned
// 255 degrees) leads into pose 0 (37.5 = 397.5 degrees) and their stored root quaternions have a
// negative dot product; with eight the steps are 120 and -30, and the same holds from pose 7 to 0.
// Knees bent and bouncing, up on the balls of the feet, forearms pumping in front; in pose 2 jazz hands
// (scaled 1.2) and a glance over one shoulder, in pose 3 over the other (a 100 degree turn of the head), in
// pose 4 a big head (scaled 1.15).
//
// Why the big turns are all about the vertical: the translation j - s R j is not linear in R, so the
// slides' interpolation (slerp the rotation, mix the translation) lets a joint drift off its parent
// midway between two poses, by |j'| (1 - cos(angle / 2)) where j' is the joint's distance from the
// axis of the bone's turn through the model's origin. A 120 degree arm swing at shoulder height would
// pull the arm 0.7 away from the body. A turn about the vertical through a midline joint (root, spine,
// chest, neck, head) leaves no drift at all; everything else moves in steps small enough to keep the
// drift under 3 cm.

namespace human {
namespace {

using glm::dquat;
using glm::dvec3;

// A bone transform in double precision, composed as bone_pose is.
struct xform {
    dquat r{1.0, 0.0, 0.0, 0.0};
    double s = 1.0;
    dvec3 t{0.0};
};

xform compose(const xform& a, const xform& b) {
    return {a.r * b.r, a.s * b.s, a.s * (a.r * b.t) + a.t};
}
dvec3 apply(const xform& x, const dvec3& p) {
    return x.s * (x.r * p) + x.t;
}

const dvec3 up{0.0, 0.0, 1.0};
const dvec3 forward{0.0, -1.0, 0.0};

class pose_builder {
  public:
    explicit pose_builder(const skeleton_layout& skel)
        : skel_(skel), rotation_(skel.bones.size(), dquat(1.0, 0.0, 0.0, 0.0)),
          scale_(skel.bones.size(), 1.0) {}

    const skeleton_layout& skel() const { return skel_; }

    void set(int bone, const dquat& r) { rotation_[bone] = glm::normalize(r); }
    void scale(int bone, double s) { scale_[bone] = s; }
    void shift_root(const dvec3& t) { root_shift_ = t; }
    void negate_stored_quaternion(int bone) { negated_.push_back(bone); }

    xform local(int bone) const {
        const dvec3 j = skel_.bones[bone].joint;
        xform x{rotation_[bone], scale_[bone], dvec3(0.0)};
        x.t = j - x.s * (x.r * j);
        if (skel_.bones[bone].parent < 0) x.t += root_shift_;
        return x;
    }

    xform global(int bone) const {
        const int parent = skel_.bones[bone].parent;
        return parent < 0 ? local(bone) : compose(global(parent), local(bone));
    }

    // Sets the bones a (upper) and b (lower) of a two-bone limb so that b's tail reaches `target`, the
    // middle joint bending out towards `pole`; both in model space. `rest_pole` is where the middle
    // joint points in the rest pose. The rotations are built from frames that share the bending axis,
    // so the middle joint turns about one hinge as a knee or an elbow does.
    void reach(int a, int b, const dvec3& rest_pole, const dvec3& target, const dvec3& pole) {
        const bone_def& ba = skel_.bones[a];
        const bone_def& bb = skel_.bones[b];
        const xform parent = global(ba.parent);
        const dvec3 d0 = glm::normalize(bb.joint - ba.joint);
        const dvec3 e0 = glm::normalize(bb.tail - bb.joint);
        const dvec3 h0 = glm::normalize(glm::cross(rest_pole, d0));
        const double l1 = parent.s * glm::length(bb.joint - ba.joint);
        const double l2 = parent.s * glm::length(bb.tail - bb.joint);
        const dvec3 start = apply(parent, ba.joint);
        const dvec3 to_target = target - start;
        const dvec3 u = glm::normalize(to_target);
        const double reach_length =
            std::clamp(glm::length(to_target), std::abs(l1 - l2) + 1e-4, (l1 + l2) * 0.9995);
        const double along = (l1 * l1 - l2 * l2 + reach_length * reach_length) / (2.0 * reach_length);
        const double out = std::sqrt(std::max(l1 * l1 - along * along, 0.0));
        const dvec3 p = glm::normalize(pole - glm::dot(pole, u) * u);
        const dvec3 middle = start + along * u + out * p;
        const dvec3 u1 = (middle - start) / l1;
        const dvec3 w1 = (start + reach_length * u - middle) / l2;
        const dvec3 h1 = glm::normalize(glm::cross(p, u1));
        const dquat qa = rotation_between_frames(d0, h0, u1, h1);
        const dquat qb = rotation_between_frames(e0, h0, w1, h1);
        set(a, glm::inverse(parent.r) * qa);
        set(b, glm::inverse(qa) * qb);
    }

    pose build() const {
        pose p(skel_.bones.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            const xform x = local(static_cast<int>(i));
            dquat r = x.r;
            // One sign for every bone but the root, whose quaternion follows the turn continuously.
            if (skel_.bones[i].parent >= 0 && r.w < 0.0) r = -r;
            if (std::find(negated_.begin(), negated_.end(), static_cast<int>(i)) != negated_.end()) r = -r;
            p[i].rotation = glm::quat(static_cast<float>(r.w), static_cast<float>(r.x),
                                      static_cast<float>(r.y), static_cast<float>(r.z));
            p[i].scale = static_cast<float>(x.s);
            p[i].translation = glm::vec3(x.t);
        }
        return p;
    }

  private:
    const skeleton_layout& skel_;
    std::vector<dquat> rotation_;
    std::vector<double> scale_;
    dvec3 root_shift_{0.0};
    std::vector<int> negated_;
};

// A direction given as (outwards, forwards, up) for the given side, in model space.
dvec3 side_direction(int side, double outwards, double forwards, double upwards) {
    return to_side(glm::normalize(dvec3(outwards, -forwards, upwards)), side);
}

// Trunk bends: positive pitch bends forwards, positive lean goes to the character's left, positive
// twist turns the front to the left. The twist comes first: the midline joints lie on the z axis, so
// a twist leaves them in place, the pose's translation does not depend on it, and interpolating
// translations linearly stays exact however far the trunk twists between two poses.
dquat trunk_rotation(double pitch, double lean, double twist) {
    return axis_angle({1.0, 0.0, 0.0}, pitch) * axis_angle({0.0, 1.0, 0.0}, lean) * axis_angle(up, twist);
}

// Upper arm pointing along (outwards, forwards, up) in its parent's frame, by the smallest turn from
// the rest direction: lowering the arm then keeps the elbow's hinge horizontal, and bending the elbow
// brings the forearm straight forwards.
void aim_arm(pose_builder& b, int side, const dvec3& direction) {
    const skeleton_layout& s = b.skel();
    const dvec3 target = side_direction(side, direction.x, direction.y, direction.z);
    b.set(s.limbs[side].upper_arm, rotation_between(s.arm_direction[side], target));
}

// Elbow flexion: positive brings the forearm forwards from the rest A pose.
void elbow(pose_builder& b, int side, double degrees) {
    const skeleton_layout& s = b.skel();
    const dvec3 hinge = glm::normalize(glm::cross(dvec3(0.0, 1.0, 0.0), s.arm_direction[side]));
    b.set(s.limbs[side].forearm, axis_angle(hinge, degrees));
}

// Wrist flexion: positive turns the fingers towards the palm.
void wrist(pose_builder& b, int side, double flexion) {
    const skeleton_layout& s = b.skel();
    const hand_frame& h = s.hands[side];
    b.set(s.limbs[side].hand, axis_angle(glm::cross(h.along, h.palm_normal), flexion));
}

dvec3 rest_direction(const bone_def& b) {
    return glm::normalize(b.tail - b.joint);
}

// Curls a finger (1..4) towards the palm at its three joints, and fans it out by `spread`.
void finger(pose_builder& b, int side, int f, double base, double middle, double tip, double spread = 0.0) {
    const skeleton_layout& s = b.skel();
    const hand_frame& h = s.hands[side];
    const std::array<double, 3> curl{base, middle, tip};
    for (int k = 0; k < phalanx_count; ++k) {
        const int bone = s.limbs[side].fingers[f][k];
        const dvec3 dir = rest_direction(s.bones[bone]);
        dquat r = axis_angle(glm::cross(dir, h.palm_normal), curl[k]);
        if (k == 0) r = r * axis_angle(glm::cross(dir, h.across), spread);
        b.set(bone, r);
    }
}

// The thumb folds across the palm towards the little finger.
void thumb(pose_builder& b, int side, double base, double middle, double tip) {
    const skeleton_layout& s = b.skel();
    const hand_frame& h = s.hands[side];
    const std::array<double, 3> curl{base, middle, tip};
    for (int k = 0; k < phalanx_count; ++k) {
        const int bone = s.limbs[side].fingers[0][k];
        const dvec3 dir = rest_direction(s.bones[bone]);
        b.set(bone, axis_angle(glm::cross(dir, glm::normalize(h.palm_normal + h.across)), curl[k]));
    }
}

// Plants a foot on the floor, turned with the dancer by `yaw` about the vertical through the origin:
// `outwards` moves it from its rest place, away from the other foot, and `heel` raises the heel about
// the ball of the foot, in degrees. The knee bends towards the toes.
void plant(pose_builder& b, int side, double yaw, double outwards, double heel) {
    const skeleton_layout& s = b.skel();
    const limb_bones& limb = s.limbs[side];
    const bone_def& foot = s.bones[limb.foot];
    const dquat turn = axis_angle(up, yaw);
    const dquat tilt = axis_angle({1.0, 0.0, 0.0}, heel);
    const dvec3 ball = foot.tail + to_side({outwards, 0.0, 0.0}, side);
    const dvec3 target = turn * (ball + tilt * (foot.joint - foot.tail));
    const dvec3 knee_pole = turn * to_side(glm::normalize(dvec3(0.12, -1.0, 0.0)), side);
    b.reach(limb.thigh, limb.shin, forward, target, knee_pole);
    const xform shin = b.global(limb.shin);
    b.set(limb.foot, glm::inverse(shin.r) * (turn * tilt));
    // The toes stay flat on the floor.
    b.set(limb.toes, glm::inverse(tilt));
}

// A spine or a neck of one bone or more bends as a whole: each of its bones takes its share.
void bend_chain(pose_builder& b, const std::vector<int>& chain, double pitch, double twist) {
    const double n = static_cast<double>(chain.size());
    for (int bone : chain) b.set(bone, trunk_rotation(pitch / n, 0.0, twist / n));
}

// Pose `step` of `count`, of the twist described at the top.
pose twist_step(const skeleton_layout& s, int step, int count) {
    pose_builder b(s);
    const double swing = step % 2 == 0 ? 1.0 : -1.0;
    const double facing = 360.0 / count * step;
    const double hips = 37.5 * swing;
    const double yaw = facing + hips;
    const dquat turn = axis_angle(up, yaw);

    // The root only turns about the vertical through its joint and moves: a tilt would make its
    // translation depend on the turn, and 120 degree turns would then swing it off its path.
    const double bounce = step % 2 == 0 ? -0.085 : -0.045;
    b.set(s.root, turn);
    b.shift_root(turn * dvec3(0.025 * swing, 0.0, bounce));

    bend_chain(b, s.spine, 7.0, -0.9 * hips);
    b.set(s.chest, trunk_rotation(4.0, 0.0, -0.9 * hips));
    // The head keeps facing where the dancer is going, except for a glance over each shoulder.
    double glance = 0.0;
    if (step == 2) glance = 40.0;
    if (step == 3) glance = -30.0;
    bend_chain(b, s.neck, -4.0, 0.3 * 0.8 * hips);
    b.set(s.head, trunk_rotation(-4.0, 0.0, 0.5 * 0.8 * hips + glance));
    if (step == 4) b.scale(s.head, 1.15);
    // The same rotation stored as -q: a slerp without the shortest-path check swings the trunk round
    // the long way on the way into and out of this pose.
    if (step == 3) b.negate_stored_quaternion(s.spine.front());

    for (int side = 0; side < 2; ++side) {
        // The arms swing against the hips: forwards on the side whose hip goes back.
        const double lead = side == left ? swing : -swing;
        aim_arm(b, side, {0.3, 0.1 + 0.3 * lead, -0.95});
        const bool jazz = step == 2;
        elbow(b, side, jazz ? 125.0 : 95.0 + 18.0 * lead);
        wrist(b, side, jazz ? -10.0 : 5.0);
        for (int f = 1; f < finger_count; ++f) {
            if (jazz)
                finger(b, side, f, 5.0, 5.0, 3.0, 7.0 * (f - 2.5));
            else
                finger(b, side, f, 18.0, 22.0, 12.0);
        }
        thumb(b, side, jazz ? 0.0 : 10.0, 10.0, 5.0);
        if (jazz) b.scale(s.limbs[side].hand, 1.2);
        plant(b, side, yaw, 0.05, 12.0);
    }
    return b.build();
}

} // namespace

std::vector<pose> make_poses(const skeleton_layout& s, int count) {
    // The hips swing to one side and back: an odd count would end the loop on the same side it starts.
    if (count < 2 || count % 2 != 0)
        throw std::invalid_argument("make_poses: the count must be even, at least 2");
    std::vector<pose> poses;
    for (int k = 0; k < count; ++k) poses.push_back(twist_step(s, k, count));
    return poses;
}

} // namespace human
