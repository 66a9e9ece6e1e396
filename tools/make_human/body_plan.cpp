#include "body_plan.hpp"

namespace human {

body_plan standard_plan() {
    return {};
}

body_plan short_plan() {
    body_plan p;
    // Bends at the ankles (the feet keep their size), the hips, the neck; and at the shoulders.
    p.z.bends = {{0.13, 0.05, 0.74}, {0.92, 0.05, 0.88}, {1.47, 0.04, 0.95}};
    p.x = {1.05, {{0.2, 0.05, 0.8}}, true};
    p.y.first_slope = 1.05;
    p.spine_bones = 3;
    p.neck_bones = 3;
    p.numbering = bone_numbering::breadth_first;
    p.pose_count = 8;
    p.body_spacing = 0.019;
    p.hand_spacing_x = 0.0065;
    p.hand_magnification = 2.8;
    return p;
}

} // namespace human
