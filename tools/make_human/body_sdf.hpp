#pragma once
// The body as a signed distance field: negative inside. Limbs are tapered capsules along the bones,
// the trunk, head, hands and feet ellipsoids and rounded boxes, glued with smooth unions. The field is
// only approximately a distance (ellipsoids, smooth unions), which is all a polygoniser needs.

#include "skeleton.hpp"

#include <array>
#include <vector>

namespace human {

struct round_cone {
    glm::dvec3 a{0.0}, b{0.0};
    double ra = 0.0, rb = 0.0;
};

// A round cone squashed front to back (along y) about its first end.
struct flattened_cone {
    round_cone shape;
    double depth_ratio = 1.0;
};

struct ellipsoid {
    glm::dvec3 centre{0.0}, radii{1.0};
};

struct rounded_box {
    glm::dvec3 centre{0.0};
    glm::dmat3 axes{1.0}; // columns: the box's local x, y, z in model space
    glm::dvec3 half_size{0.0};
    double rounding = 0.0;
};

struct bounding_sphere {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

class body_sdf {
  public:
    explicit body_sdf(const skeleton_layout& skeleton);

    double distance(const glm::dvec3& p) const;
    // The normalised gradient of the field: the surface normal where the field is zero.
    glm::dvec3 normal(const glm::dvec3& p) const;

    // For checking that the culling in distance() never changes a value.
    double distance_without_culling(const glm::dvec3& p) const;

  private:
    struct hand_shape {
        rounded_box palm;
        round_cone heel, thenar;
        std::array<round_cone, phalanx_count> thumb;
        std::array<std::array<round_cone, phalanx_count>, finger_count - 1> fingers;
    };
    struct arm_shape {
        round_cone deltoid, upper, forearm, forearm_bulk;
        hand_shape hand;
        bounding_sphere bound;
    };
    struct leg_shape {
        round_cone thigh, quadriceps, shin, calf, knee;
        ellipsoid foot, heel, toes, ankle;
        bounding_sphere bound;
    };

    double trunk(const glm::dvec3& p) const;
    double arm(const arm_shape& a, const glm::dvec3& p) const;
    double leg(const leg_shape& l, const glm::dvec3& p) const;
    double evaluate(const glm::dvec3& p, bool cull) const;

    flattened_cone ribcage_;
    std::vector<ellipsoid> torso_;
    std::array<round_cone, 2> trapezius_;
    round_cone neck_;
    std::array<round_cone, 2> jaw_;
    ellipsoid cranium_, face_, nose_;
    std::array<ellipsoid, 2> ears_;
    std::array<arm_shape, 2> arms_;
    std::array<leg_shape, 2> legs_;
};

} // namespace human
