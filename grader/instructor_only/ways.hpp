#pragma once
// The mistake models' answers (checks/mistake_models.hpp), one function per stage: the outputs of
// every way a stage's search tries, the right way first, for the inputs in `request`.
// Instructor only: this code computes the stages' answers, and the student kit leaves it out.

#include "model/model.hpp"

#include <string>

namespace grader {

// Stage 1: the compose request's poses composed every way (stage1_static_pose.cpp reads it).
std::string composition_ways_reply(const model& human, const std::string& request);
// Stage 3: each way of moving the asked vertices by their two bones (stage3_skinning.cpp).
std::string skinning_ways_reply(const model& human, const std::string& request);
// Stage 6: each way of dual-quaternion skinning the asked vertices (stage6_dual_quaternions.cpp).
std::string dq_skinning_ways_reply(const model& human, const std::string& request);
// Stage 4: the interpolate request's pairs blended every way (stage4_interpolation.cpp).
std::string blend_ways_reply(const std::string& request);
// Stage 5: the known easings at the ease request's parameters (checks/timing.cpp).
std::string easing_ways_reply(const std::string& request);

} // namespace grader
