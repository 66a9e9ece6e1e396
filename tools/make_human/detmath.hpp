#pragma once
// Trigonometry and rotations built from + - * / and sqrt only. Those are correctly rounded by IEEE 754
// on every platform, while libm's sin and cos (and a compiler folding them at build time) may differ in
// the last bit, and the committed asset files must be reproduced byte for byte.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace human {

inline constexpr double pi = 3.14159265358979323846;

inline double radians(double degrees) {
    return degrees * (pi / 180.0);
}

double det_sin(double x);
double det_cos(double x);

// Rotation by `degrees` about `axis` (any length but zero), right-handed.
glm::dquat axis_angle(const glm::dvec3& axis, double degrees);

// The smallest rotation taking direction `from` to direction `to` (both any length but zero).
glm::dquat rotation_between(const glm::dvec3& from, const glm::dvec3& to);

// The rotation taking the orthonormal frame (x0, y0, x0 x y0) to (x1, y1, x1 x y1). The second vectors
// need not be orthogonal to the first: only their components orthogonal to it count.
glm::dquat rotation_between_frames(const glm::dvec3& x0, const glm::dvec3& y0, const glm::dvec3& x1,
                                   const glm::dvec3& y1);

double smoothstep(double edge0, double edge1, double x);

} // namespace human
