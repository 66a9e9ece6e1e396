#pragma once
// Comparing transforms the way the stages are graded: as the bone matrices they stand for, so that
// a quaternion and its negative (the same rotation) compare equal.

#include "math/bone_pose.hpp"
#include "messages/translate.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace grader {

// The largest difference of one entry of the two 4x4 matrices.
float matrix_difference(const bone_pose& a, const bone_pose& b);

// The largest matrix_difference over two lists; infinity when their lengths differ.
float largest_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b);

// Index of the first element over `tolerance`, or -1.
int first_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b, float tolerance);

// "rotation wxyz (1, 0, 0, 0), scale 1, translation (0, 0, 0)", each number to `digits`
// significant digits.
std::string describe(const bone_pose& p, int digits = 4);
std::string describe(const glm::vec3& v, int digits = 4);
std::string describe(const glm::vec4& v, int digits = 4);
std::string describe(const glm::quat& q, int digits = 4); // (w, x, y, z)
std::string number(float v, int digits = 4);

// "expected A, got B", with as many digits as it takes for A and B to read differently: a detail
// never shows two equal numbers for values that differ.
template <class T, class Text> std::string expected_got(const T& expected, const T& got, Text text) {
    std::string a, b;
    for (int digits = 4; digits <= 9 && a == b; ++digits) a = text(expected, digits), b = text(got, digits);
    return tr("expected {0}, got {1}", {a, b});
}
template <class T> std::string expected_got(const T& expected, const T& got) {
    return expected_got(expected, got, [](const T& v, int digits) {
        if constexpr (std::is_arithmetic_v<T>)
            return number(static_cast<float>(v), digits);
        else
            return describe(v, digits);
    });
}

// One line per part that differs by more than `tolerance` ("translation: expected (..), got (..)"),
// so that each line fits a terminal and says what is wrong; a rotation equal up to sign is equal.
std::vector<std::string> describe_difference(const bone_pose& expected, const bone_pose& got,
                                             float tolerance);

} // namespace grader
