#include "checks/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace grader {

float matrix_difference(const bone_pose& a, const bone_pose& b) {
    const glm::mat4 ma = to_matrix(a), mb = to_matrix(b);
    float largest = 0.f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            const float d = std::abs(ma[c][r] - mb[c][r]);
            // NaN or infinity anywhere is as wrong as can be, whatever the other entries say.
            if (!std::isfinite(d)) return std::numeric_limits<float>::infinity();
            largest = std::max(largest, d);
        }
    return largest;
}

float largest_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b) {
    if (a.size() != b.size()) return std::numeric_limits<float>::infinity();
    float largest = 0.f;
    for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, matrix_difference(a[i], b[i]));
    return largest;
}

int first_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b, float tolerance) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
        if (!(matrix_difference(a[i], b[i]) <= tolerance)) return static_cast<int>(i);
    return a.size() == b.size() ? -1 : static_cast<int>(std::min(a.size(), b.size()));
}

std::string number(float v, int digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(v));
    return text;
}

std::string describe(const glm::vec3& v, int digits) {
    return "(" + number(v.x, digits) + ", " + number(v.y, digits) + ", " + number(v.z, digits) + ")";
}

std::string describe(const glm::vec4& v, int digits) {
    return "(" + number(v.x, digits) + ", " + number(v.y, digits) + ", " + number(v.z, digits) + ", " +
           number(v.w, digits) + ")";
}

std::string describe(const glm::quat& q, int digits) {
    return "(" + number(q.w, digits) + ", " + number(q.x, digits) + ", " + number(q.y, digits) + ", " +
           number(q.z, digits) + ")";
}

std::vector<std::string> describe_difference(const bone_pose& expected, const bone_pose& got,
                                             float tolerance) {
    std::vector<std::string> lines;
    const glm::quat e = expected.rotation, g = got.rotation;
    const float same =
        std::max({std::abs(e.w - g.w), std::abs(e.x - g.x), std::abs(e.y - g.y), std::abs(e.z - g.z)});
    const float negated =
        std::max({std::abs(e.w + g.w), std::abs(e.x + g.x), std::abs(e.y + g.y), std::abs(e.z + g.z)});
    if (!(std::min(same, negated) <= tolerance))
        lines.push_back(tr("rotation wxyz: {0}", {expected_got(e, g)}));
    if (!(std::abs(expected.scale - got.scale) <= tolerance))
        lines.push_back(tr("scale: {0}", {expected_got(expected.scale, got.scale)}));
    if (!(glm::length(expected.translation - got.translation) <= tolerance))
        lines.push_back(tr("translation: {0}", {expected_got(expected.translation, got.translation)}));
    if (lines.empty()) lines.push_back(expected_got(expected, got));
    return lines;
}

std::string describe(const bone_pose& p, int digits) {
    return tr("rotation wxyz {0}, scale {1}, translation {2}",
              {describe(p.rotation, digits), number(p.scale, digits), describe(p.translation, digits)});
}

} // namespace grader
