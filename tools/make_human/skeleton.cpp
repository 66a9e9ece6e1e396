#include "skeleton.hpp"

#include "detmath.hpp"

namespace human {

glm::dvec3 to_side(const glm::dvec3& p, int side) {
    return side == left ? p : glm::dvec3(-p.x, p.y, p.z);
}

std::vector<int> skeleton_layout::children(int bone) const {
    std::vector<int> result;
    for (int i = 0; i < static_cast<int>(bones.size()); ++i)
        if (bones[i].parent == bone) result.push_back(i);
    return result;
}

hand_frame hand_frame_along(const glm::dvec3& left_arm, int side) {
    hand_frame h;
    h.along = to_side(left_arm, side);
    h.across = {0.0, 1.0, 0.0};
    // Palms face the thighs: the normal is the arm direction turned 90 degrees down towards the body.
    // Mirrored rather than recomputed, because a cross product flips under a mirror.
    h.palm_normal = to_side(glm::normalize(glm::cross(h.across, left_arm)), side);
    return h;
}

namespace {

struct builder {
    skeleton_layout& s;
    int add(std::string name, int parent, glm::dvec3 joint, glm::dvec3 tail, double r0, double r1) {
        bone_def b;
        b.name = std::move(name);
        b.parent = parent;
        b.joint = joint;
        b.tail = tail;
        b.joint_radius = r0;
        b.tail_radius = r1;
        b.weight_from = joint;
        b.weight_to = tail;
        s.bones.push_back(b);
        return static_cast<int>(s.bones.size()) - 1;
    }

    // `count` bones of equal length from `from` to `to` named name_1, name_2, ... (just `name` when
    // there is one), the radius and the weight segment shared out along them.
    std::vector<int> add_chain(const std::string& name, int parent, int count, const glm::dvec3& from,
                               const glm::dvec3& to, double r0, double r1, const glm::dvec3& weight_from,
                               const glm::dvec3& weight_to) {
        std::vector<int> chain;
        for (int k = 0; k < count; ++k) {
            const std::string part = count == 1 ? name : name + "_" + std::to_string(k + 1);
            const int bone = add(part, parent, along(from, to, k, count), along(from, to, k + 1, count),
                                 along(r0, r1, k, count), along(r0, r1, k + 1, count));
            s.bones[bone].weight_from = along(weight_from, weight_to, k, count);
            s.bones[bone].weight_to = along(weight_from, weight_to, k + 1, count);
            chain.push_back(bone);
            parent = bone;
        }
        return chain;
    }

    // Point k of n + 1 from a to b; the ends exactly, so that a chain of one bone is the bone itself.
    template <class T> static T along(const T& a, const T& b, int k, int n) {
        if (k == 0) return a;
        if (k == n) return b;
        return a + (b - a) * (static_cast<double>(k) / n);
    }
};

// Renumbers the bones breadth first, keeping each depth's bones in their old order: the parents still
// come first, but most bones no longer follow their parent directly.
void number_breadth_first(skeleton_layout& s) {
    const int count = static_cast<int>(s.bones.size());
    std::vector<int> order{s.root};
    for (std::size_t next = 0; next < order.size(); ++next)
        for (int child : s.children(order[next])) order.push_back(child);
    std::vector<int> new_index(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) new_index[order[i]] = i;
    std::vector<bone_def> bones;
    for (int old : order) {
        bones.push_back(s.bones[old]);
        if (bones.back().parent >= 0) bones.back().parent = new_index[bones.back().parent];
    }
    s.bones = std::move(bones);
    // Every bone number the layout holds.
    auto renumber = [&](int& bone) { bone = new_index[bone]; };
    renumber(s.root), renumber(s.chest), renumber(s.head);
    for (int& b : s.spine) renumber(b);
    for (int& b : s.neck) renumber(b);
    for (limb_bones& limb : s.limbs) {
        for (int* b : {&limb.clavicle, &limb.upper_arm, &limb.forearm, &limb.hand, &limb.thigh, &limb.shin,
                       &limb.foot, &limb.toes})
            renumber(*b);
        for (auto& finger : limb.fingers)
            for (int& b : finger) renumber(b);
    }
}

// Finger measurements, index to little: where the knuckle sits on the palm, how far the finger fans
// out from the hand's axis, phalanx lengths and thickness. Slightly spread so that the polygoniser
// keeps them apart; the webbing between them comes from the smooth union with the palm.
struct finger_spec {
    double knuckle_along, knuckle_across, spread_degrees;
    std::array<double, phalanx_count> length;
    double radius;
};
constexpr std::array<finger_spec, 4> finger_specs{{
    {0.090, -0.0265, -9.0, {0.037, 0.023, 0.019}, 0.0084},
    {0.095, -0.0085, -2.0, {0.041, 0.026, 0.020}, 0.0087},
    {0.092, 0.0095, 5.0, {0.039, 0.025, 0.020}, 0.0082},
    {0.083, 0.0265, 12.0, {0.030, 0.019, 0.017}, 0.0071},
}};

// A relaxed hand: each finger joint bent a little towards the palm.
constexpr double rest_curl_degrees = 7.0;

void add_arm(builder& b, skeleton_layout& s, int side) {
    limb_bones& limb = s.limbs[side];
    const glm::dvec3 left_arm{det_cos(radians(30.0)), 0.0, -det_sin(radians(30.0))};
    const glm::dvec3 arm = to_side(left_arm, side);
    s.arm_direction[side] = arm;
    const glm::dvec3 sternum = to_side({0.025, -0.005, 1.415}, side);
    const glm::dvec3 shoulder = to_side({0.175, 0.0, 1.435}, side);
    const glm::dvec3 elbow = shoulder + 0.28 * arm;
    const glm::dvec3 wrist = elbow + 0.245 * arm;

    const hand_frame h = hand_frame_along(left_arm, side);
    s.hands[side] = h;
    const std::string prefix = side == left ? "left_" : "right_";

    limb.clavicle = b.add(prefix + "clavicle", s.chest, sternum, shoulder, 0.05, 0.05);
    limb.upper_arm = b.add(prefix + "upper_arm", limb.clavicle, shoulder, elbow, 0.049, 0.039);
    limb.forearm = b.add(prefix + "forearm", limb.upper_arm, elbow, wrist, 0.038, 0.027);
    const glm::dvec3 middle_knuckle =
        wrist + finger_specs[1].knuckle_along * h.along + finger_specs[1].knuckle_across * h.across;
    limb.hand = b.add(prefix + "hand", limb.forearm, wrist, middle_knuckle, 0.03, 0.032);

    static const char* names[finger_count] = {"thumb", "index", "middle", "ring", "little"};

    // The thumb leaves the palm forwards and down, then turns towards the fingertips.
    {
        glm::dvec3 joint = wrist + 0.024 * h.along - 0.019 * h.across + 0.006 * h.palm_normal;
        glm::dvec3 dir = glm::normalize(0.62 * h.along - 0.62 * h.across + 0.42 * h.palm_normal);
        const std::array<double, phalanx_count> length{0.040, 0.031, 0.026};
        const std::array<double, phalanx_count + 1> radius{0.0118, 0.0098, 0.0091, 0.0084};
        int parent = limb.hand;
        for (int k = 0; k < phalanx_count; ++k) {
            const glm::dvec3 tail = joint + length[k] * dir;
            parent = b.add(prefix + names[0] + "_" + std::to_string(k + 1), parent, joint, tail, radius[k],
                           radius[k + 1]);
            limb.fingers[0][k] = parent;
            joint = tail;
            dir = glm::normalize(dir + 0.22 * h.along + 0.05 * h.palm_normal);
        }
    }
    for (int f = 1; f < finger_count; ++f) {
        const finger_spec& spec = finger_specs[f - 1];
        glm::dvec3 joint = wrist + spec.knuckle_along * h.along + spec.knuckle_across * h.across;
        const double spread = radians(spec.spread_degrees);
        glm::dvec3 dir = det_cos(spread) * h.along + det_sin(spread) * h.across;
        const glm::dvec3 curl_axis = glm::cross(h.palm_normal, dir);
        int parent = limb.hand;
        for (int k = 0; k < phalanx_count; ++k) {
            dir = axis_angle(-curl_axis, rest_curl_degrees) * dir;
            const glm::dvec3 tail = joint + spec.length[k] * dir;
            const double r0 = spec.radius * (1.0 - 0.07 * k);
            const double r1 = spec.radius * (1.0 - 0.07 * (k + 1));
            parent = b.add(prefix + names[f] + "_" + std::to_string(k + 1), parent, joint, tail, r0, r1);
            limb.fingers[f][k] = parent;
            joint = tail;
        }
    }
}

void add_leg(builder& b, skeleton_layout& s, int side) {
    limb_bones& limb = s.limbs[side];
    const std::string prefix = side == left ? "left_" : "right_";
    const glm::dvec3 hip = to_side({0.09, 0.0, 0.92}, side);
    const glm::dvec3 knee = to_side({0.10, -0.008, 0.50}, side);
    const glm::dvec3 ankle = to_side({0.11, 0.018, 0.085}, side);
    const glm::dvec3 ball = to_side({0.116, -0.112, 0.024}, side);
    const glm::dvec3 toe_tip = to_side({0.12, -0.178, 0.018}, side);
    limb.thigh = b.add(prefix + "thigh", s.root, hip, knee, 0.08, 0.052);
    limb.shin = b.add(prefix + "shin", limb.thigh, knee, ankle, 0.05, 0.034);
    limb.foot = b.add(prefix + "foot", limb.shin, ankle, ball, 0.04, 0.03);
    // The heel hangs behind and below the ankle and must follow the foot, not the shin.
    s.bones[limb.foot].weight_from = to_side({0.11, 0.045, 0.04}, side);
    limb.toes = b.add(prefix + "toes", limb.foot, ball, toe_tip, 0.024, 0.018);
}

} // namespace

skeleton_layout build_skeleton(const body_plan& plan) {
    skeleton_layout s;
    builder b{s};
    s.root = b.add("pelvis", -1, {0.0, 0.0, 0.95}, {0.0, 0.0, 1.06}, 0.13, 0.13);
    // The midline joints lie on the z axis, which the poses' twists rely on. The trunk bones are
    // thick, so their weight segments stop short of the thin neck, which would otherwise be taken over
    // by the chest below and the head above.
    s.spine = b.add_chain("spine", s.root, plan.spine_bones, {0.0, 0.0, 1.06}, {0.0, 0.0, 1.23}, 0.13, 0.13,
                          {0.0, 0.0, 1.06}, {0.0, 0.0, 1.2});
    s.chest = b.add("chest", s.spine.back(), {0.0, 0.0, 1.23}, {0.0, 0.0, 1.46}, 0.13, 0.13);
    s.neck = b.add_chain("neck", s.chest, plan.neck_bones, {0.0, 0.0, 1.46}, {0.0, 0.0, 1.565}, 0.064, 0.056,
                         {0.0, 0.0, 1.46}, {0.0, 0.0, 1.565});
    s.head = b.add("head", s.neck.back(), {0.0, 0.0, 1.565}, {0.0, -0.005, 1.70}, 0.085, 0.085);
    s.bones[s.root].weight_from = {0.0, 0.01, 0.9};
    s.bones[s.root].weight_to = {0.0, 0.0, 1.0};
    s.bones[s.chest].weight_from = {0.0, 0.0, 1.24};
    s.bones[s.chest].weight_to = {0.0, 0.0, 1.34};
    s.bones[s.head].weight_from = {0.0, -0.01, 1.62};
    add_arm(b, s, left);
    add_arm(b, s, right);
    add_leg(b, s, left);
    add_leg(b, s, right);
    if (plan.numbering == bone_numbering::breadth_first) number_breadth_first(s);
    return s;
}

} // namespace human
