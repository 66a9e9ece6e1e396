#include "detmath.hpp"

#include <cmath>

namespace human {
namespace {

// Taylor series on [-pi/4, pi/4]: the terms past these are below double precision there.
double sin_kernel(double r) {
    const double r2 = r * r;
    double sum = 0.0;
    double term = r;
    for (int n = 1; n <= 11; ++n) {
        sum += term;
        term *= -r2 / ((2.0 * n) * (2.0 * n + 1.0));
    }
    return sum;
}

double cos_kernel(double r) {
    const double r2 = r * r;
    double sum = 0.0;
    double term = 1.0;
    for (int n = 1; n <= 11; ++n) {
        sum += term;
        term *= -r2 / ((2.0 * n - 1.0) * (2.0 * n));
    }
    return sum;
}

// x = quadrant * pi/2 + r with |r| <= pi/4. The plain subtraction loses accuracy for huge x, which this
// generator never uses; what matters is that the result is the same everywhere.
double reduce(double x, long& quadrant) {
    const double half_pi = pi / 2.0;
    const double k = std::floor(x / half_pi + 0.5);
    quadrant = static_cast<long>(k);
    return x - k * half_pi;
}

glm::dvec3 orthonormal_second(const glm::dvec3& x, const glm::dvec3& y) {
    return glm::normalize(y - glm::dot(y, x) * x);
}

glm::dmat3 frame(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 x = glm::normalize(a);
    const glm::dvec3 y = orthonormal_second(x, b);
    return glm::dmat3(x, y, glm::cross(x, y));
}

// Shepperd's method: the branch on the largest diagonal term keeps the square root well away from zero.
glm::dquat quat_from_matrix(const glm::dmat3& m) {
    const double trace = m[0][0] + m[1][1] + m[2][2];
    glm::dquat q;
    if (trace > 0.0) {
        const double s = std::sqrt(trace + 1.0) * 2.0;
        q = glm::dquat(0.25 * s, (m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s, (m[0][1] - m[1][0]) / s);
    } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
        const double s = std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2.0;
        q = glm::dquat((m[1][2] - m[2][1]) / s, 0.25 * s, (m[1][0] + m[0][1]) / s, (m[2][0] + m[0][2]) / s);
    } else if (m[1][1] > m[2][2]) {
        const double s = std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2.0;
        q = glm::dquat((m[2][0] - m[0][2]) / s, (m[1][0] + m[0][1]) / s, 0.25 * s, (m[2][1] + m[1][2]) / s);
    } else {
        const double s = std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2.0;
        q = glm::dquat((m[0][1] - m[1][0]) / s, (m[2][0] + m[0][2]) / s, (m[2][1] + m[1][2]) / s, 0.25 * s);
    }
    return glm::normalize(q);
}

} // namespace

double det_sin(double x) {
    long quadrant = 0;
    const double r = reduce(x, quadrant);
    switch (((quadrant % 4) + 4) % 4) {
    case 0:
        return sin_kernel(r);
    case 1:
        return cos_kernel(r);
    case 2:
        return -sin_kernel(r);
    default:
        return -cos_kernel(r);
    }
}

double det_cos(double x) {
    long quadrant = 0;
    const double r = reduce(x, quadrant);
    switch (((quadrant % 4) + 4) % 4) {
    case 0:
        return cos_kernel(r);
    case 1:
        return -sin_kernel(r);
    case 2:
        return -cos_kernel(r);
    default:
        return sin_kernel(r);
    }
}

glm::dquat axis_angle(const glm::dvec3& axis, double degrees) {
    const double half = radians(degrees) * 0.5;
    const glm::dvec3 a = glm::normalize(axis) * det_sin(half);
    return glm::dquat(det_cos(half), a.x, a.y, a.z);
}

glm::dquat rotation_between(const glm::dvec3& from, const glm::dvec3& to) {
    const glm::dvec3 a = glm::normalize(from);
    const glm::dvec3 b = glm::normalize(to);
    const double d = glm::dot(a, b);
    if (d < -0.999999) {
        // Opposite directions: any axis orthogonal to `a` will do; pick one deterministically.
        glm::dvec3 axis = glm::cross(a, glm::dvec3(1.0, 0.0, 0.0));
        if (glm::dot(axis, axis) < 1e-6) axis = glm::cross(a, glm::dvec3(0.0, 1.0, 0.0));
        return axis_angle(axis, 180.0);
    }
    const glm::dvec3 c = glm::cross(a, b);
    return glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
}

glm::dquat rotation_between_frames(const glm::dvec3& x0, const glm::dvec3& y0, const glm::dvec3& x1,
                                   const glm::dvec3& y1) {
    const glm::dmat3 rest = frame(x0, y0);
    const glm::dmat3 target = frame(x1, y1);
    return quat_from_matrix(target * glm::transpose(rest));
}

double smoothstep(double edge0, double edge1, double x) {
    double t = (x - edge0) / (edge1 - edge0);
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return t * t * (3.0 - 2.0 * t);
}

} // namespace human
