#pragma once
// Comparing transforms the way the stages are graded: as the bone matrices they stand for, so that
// a quaternion and its negative (the same rotation) compare equal.

#include "math/bone_pose.hpp"

#include <string>
#include <vector>

namespace grader {

// The largest difference of one entry of the two 4x4 matrices.
float matrix_difference(const bone_pose& a, const bone_pose& b);

// The largest matrix_difference over two lists; infinity when their lengths differ.
float largest_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b);

// Index of the first element over `tolerance`, or -1.
int first_difference(const std::vector<bone_pose>& a, const std::vector<bone_pose>& b, float tolerance);

// "rotation wxyz (1, 0, 0, 0), scale 1, translation (0, 0, 0)"
std::string describe(const bone_pose& p);
std::string describe(const glm::vec3& v);

// One line per part that differs by more than `tolerance` ("translation: expected (..), got (..)"),
// so that each line fits a terminal and says what is wrong; a rotation equal up to sign is equal.
std::vector<std::string> describe_difference(const bone_pose& expected, const bone_pose& got,
                                             float tolerance);
std::string number(float v);

} // namespace grader
