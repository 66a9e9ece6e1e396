// The bone_pose maths against values worked out by hand.

#include "math/bone_pose.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace {

constexpr float eps = 1e-5f;

void expect_near(const glm::vec3& expected, const glm::vec3& got) {
    EXPECT_NEAR(expected.x, got.x, eps);
    EXPECT_NEAR(expected.y, got.y, eps);
    EXPECT_NEAR(expected.z, got.z, eps);
}

// 90 degrees about z: x -> y, y -> -x.
bone_pose quarter_turn_z(float scale, glm::vec3 translation) {
    return {glm::angleAxis(glm::radians(90.f), glm::vec3(0, 0, 1)), scale, translation};
}

TEST(BonePose, AppliesScaleRotationThenTranslation) {
    const bone_pose p = quarter_turn_z(2.f, {1, 0, 0});
    // (1, 0, 0) -> rotate (0, 1, 0) -> scale (0, 2, 0) -> + t (1, 2, 0)
    expect_near({1, 2, 0}, apply(p, {1, 0, 0}));
    expect_near({0, 2, 0}, apply_to_direction(p, {1, 0, 0}));
}

TEST(BonePose, IdentityLeavesPointsAlone) {
    expect_near({3, -4, 5}, apply(bone_pose{}, {3, -4, 5}));
}

TEST(BonePose, CompositionAppliesTheRightOperandFirst) {
    const bone_pose a = quarter_turn_z(2.f, {1, 0, 0});
    const bone_pose b{glm::quat(1, 0, 0, 0), 3.f, {0, 1, 0}};
    // b: (1,0,0) -> (3,1,0); a: rotate -> (-1,3,0), scale -> (-2,6,0), + (1,0,0) -> (-1,6,0)
    expect_near({-1, 6, 0}, apply(a * b, {1, 0, 0}));
    const bone_pose ab = a * b;
    EXPECT_NEAR(6.f, ab.scale, eps);
    // translation: a.s * rotate(a.r, b.t) + a.t = 2 * (-1, 0, 0) + (1, 0, 0)
    expect_near({-1, 0, 0}, ab.translation);
    // Not commutative: b * a maps (1,0,0) to 3 * (1,2,0) + (0,1,0).
    expect_near({3, 7, 0}, apply(b * a, {1, 0, 0}));
}

TEST(BonePose, MatrixAgreesWithApply) {
    const bone_pose p{glm::normalize(glm::quat(0.9f, 0.1f, -0.3f, 0.2f)), 1.7f, {0.3f, -2.f, 5.f}};
    for (const glm::vec3 q : {glm::vec3(1, 2, 3), glm::vec3(-0.5f, 0, 4)})
        expect_near(apply(p, q), glm::vec3(to_matrix(p) * glm::vec4(q, 1)));
}

} // namespace
