#pragma once
// A plan's proportions (body_plan.hpp) as a map of space, applied to the finished standard body: its
// surface, its normals and its skeleton. Each axis is stretched on its own and every slope is positive,
// so the map keeps the surface closed, unbroken and wound as it was, and the skin weights, computed
// on the standard body, still belong to the same flesh.

#include "body_plan.hpp"
#include "skeleton.hpp"

namespace human {

class body_warp {
  public:
    explicit body_warp(const body_plan& plan) : x_(plan.x), y_(plan.y), z_(plan.z) {}

    // The standard plan's map is the identity; skipping it keeps assets/human bit for bit as it was.
    bool identity() const;

    glm::dvec3 point(const glm::dvec3& p) const;
    // The normal n at p, carried along: the map's derivative, inverted and transposed, renormalised.
    glm::dvec3 normal(const glm::dvec3& p, const glm::dvec3& n) const;
    // Joints, tails and weight segments; the arms' directions and the hands' frames follow them.
    void apply(skeleton_layout& skeleton) const;

  private:
    axis_stretch x_, y_, z_;
};

} // namespace human
