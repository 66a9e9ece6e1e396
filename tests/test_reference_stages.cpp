// The reference's stage functions (1, 4, 5), each on its own, against values worked out by hand.

#include "stages.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr float eps = 1e-5f;
const glm::vec3 z_axis{0, 0, 1};

bone_pose turn_z(float degrees) {
    return {glm::angleAxis(glm::radians(degrees), z_axis), 1.f, glm::vec3(0.f)};
}

float angle_between(const glm::quat& a, const glm::quat& b) {
    return glm::degrees(2.f * std::acos(std::min(1.f, std::abs(glm::dot(a, b)))));
}

// Stage 1 -----------------------------------------------------------------------------------------

TEST(Stage1ComposePose, RootCopiesAndChildrenMultiplyTheirParentOnTheLeft) {
    // A chain root -> 1 -> 2 and a second child of the root; bone 2's parent is 1.
    const std::vector<bone> bones{{-1, {}, {}}, {0, {}, {}}, {1, {}, {}}, {0, {}, {}}};
    const pose local{{glm::quat(1, 0, 0, 0), 1.f, {1, 0, 0}},
                     turn_z(90),
                     {glm::quat(1, 0, 0, 0), 2.f, {0, 1, 0}},
                     {glm::quat(1, 0, 0, 0), 1.f, {0, 0, 5}}};
    const auto global = compose_pose(bones, local);
    ASSERT_EQ(global.size(), 4u);
    // Bone 2 maps (1, 0, 0): scale+move (2, 1, 0), turn (-1, 2, 0), move (0, 2, 0).
    const glm::vec3 p = apply(global[2], {1, 0, 0});
    EXPECT_NEAR(p.x, 0.f, eps);
    EXPECT_NEAR(p.y, 2.f, eps);
    EXPECT_NEAR(global[2].scale, 2.f, eps);
    // Bone 3 only sees the root's translation.
    const glm::vec3 q = apply(global[3], {0, 0, 0});
    EXPECT_NEAR(q.x, 1.f, eps);
    EXPECT_NEAR(q.z, 5.f, eps);
    // The root is copied.
    EXPECT_NEAR(global[0].translation.x, 1.f, eps);
}

TEST(Stage1ComposePose, IdentityPoseIsTheRestPose) {
    const std::vector<bone> bones{{-1, {}, {}}, {0, {}, {}}, {1, {}, {}}};
    for (const bone_pose& p : compose_pose(bones, pose(3))) {
        EXPECT_NEAR(p.rotation.w, 1.f, eps);
        EXPECT_NEAR(p.scale, 1.f, eps);
        EXPECT_NEAR(glm::length(p.translation), 0.f, eps);
    }
}

// Stage 4 -----------------------------------------------------------------------------------------

struct blend_case {
    float time;
    int current, next;
    float t;
};

class Stage4ChoosePoses : public testing::TestWithParam<blend_case> {};

TEST_P(Stage4ChoosePoses, PicksPosesAndParameter) {
    const blend_case c = GetParam();
    const pose_blend b = choose_poses(c.time, 6);
    EXPECT_EQ(b.current, c.current) << "time " << c.time;
    EXPECT_EQ(b.next, c.next) << "time " << c.time;
    EXPECT_NEAR(b.t, c.t, 1e-4f) << "time " << c.time;
}

INSTANTIATE_TEST_SUITE_P(Times, Stage4ChoosePoses,
                         testing::Values(blend_case{0.f, 0, 1, 0.f}, blend_case{0.25f, 0, 1, 0.25f},
                                         blend_case{1.f, 1, 2, 0.f}, blend_case{4.75f, 4, 5, 0.75f},
                                         blend_case{5.5f, 5, 0, 0.5f},  // the last pose flows into the first
                                         blend_case{6.f, 0, 1, 0.f},    // wrapped around
                                         blend_case{13.5f, 1, 2, 0.5f}, // twice around
                                         blend_case{1000.25f, 4, 5, 0.25f}, // large: 1000 = 166 * 6 + 4
                                         blend_case{-0.5f, 5, 0, 0.5f}));   // before the start

TEST(Stage4Interpolate, EndsAreThePoses) {
    const bone_pose a{turn_z(10).rotation, 1.f, {1, 2, 3}}, b{turn_z(80).rotation, 2.f, {3, 2, 1}};
    EXPECT_NEAR(angle_between(interpolate(a, b, 0.f).rotation, a.rotation), 0.f, 0.05f);
    EXPECT_NEAR(angle_between(interpolate(a, b, 1.f).rotation, b.rotation), 0.f, 0.05f);
    EXPECT_NEAR(interpolate(a, b, 1.f).scale, 2.f, eps);
}

TEST(Stage4Interpolate, SlerpsRotationsAndMixesTheRest) {
    const bone_pose a{turn_z(0).rotation, 1.f, {0, 0, 0}}, b{turn_z(120).rotation, 3.f, {4, 0, 0}};
    // At t = 0.25 slerp turns a quarter of the way: 30 degrees. Lerp+normalise would give about 23.
    const bone_pose p = interpolate(a, b, 0.25f);
    EXPECT_NEAR(angle_between(p.rotation, a.rotation), 30.f, 0.05f);
    EXPECT_NEAR(glm::length(p.rotation), 1.f, eps);
    EXPECT_NEAR(p.scale, 1.5f, eps);
    EXPECT_NEAR(p.translation.x, 1.f, eps);
}

TEST(Stage4Interpolate, TakesTheShortestPath) {
    // 170 degrees and 190 degrees, the second stored as -q (the same rotation, negative dot):
    // the short way is 20 degrees through 180, not 340 degrees back through 0.
    const glm::quat a = turn_z(170).rotation;
    const glm::quat b = -turn_z(190).rotation;
    ASSERT_LT(glm::dot(a, b), 0.f);
    const glm::quat mid = interpolate({a, 1.f, {}}, {b, 1.f, {}}, 0.5f).rotation;
    EXPECT_NEAR(angle_between(mid, turn_z(180).rotation), 0.f, 0.05f);
}

// Stage 5 -----------------------------------------------------------------------------------------

TEST(Stage5Ease, IsSmoothstep) {
    EXPECT_NEAR(ease(0.f), 0.f, eps);
    EXPECT_NEAR(ease(1.f), 1.f, eps);
    EXPECT_NEAR(ease(0.5f), 0.5f, eps);
    EXPECT_NEAR(ease(0.25f), 3 * 0.0625f - 2 * 0.015625f, eps);
    // Flat at both ends: slope 6t(1-t) is 0 there.
    EXPECT_NEAR((ease(0.001f) - ease(0.f)) / 0.001f, 0.f, 0.01f);
    EXPECT_NEAR((ease(1.f) - ease(0.999f)) / 0.001f, 0.f, 0.01f);
}

} // namespace
