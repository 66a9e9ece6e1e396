#pragma once
// One check per stage of the slides, and the end-to-end images. Each runs the student's code in
// child processes, compares with the reference, and names the mistake when it knows it.

#include "checks/context.hpp"

namespace grader {

// Stage 1 also returns the reference's compositions of test_poses(), which stage 3 uses.
check_result check_stage1(const grading_context& context, std::vector<std::vector<bone_pose>>& reference_globals);
check_result check_stage2(const grading_context& context);
check_result check_stage3(const grading_context& context, const std::vector<std::vector<bone_pose>>& reference_globals);
check_result check_stage4(const grading_context& context);
check_result check_stage5(const grading_context& context);
check_result check_images(const grading_context& context);

} // namespace grader
