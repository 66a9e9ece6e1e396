#pragma once
// One check per stage of the slides, and the end-to-end images. Each runs the student's code in
// child processes, compares with the reference, and names the mistake when it knows it.

#include "checks/context.hpp"

namespace grader {

// The reference's compositions of test_poses(): what stage 1 expects and what stage 3 skins with.
std::vector<std::vector<bone_pose>> reference_compositions(const grading_context& context);

check_result check_stage1(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals);
check_result check_stage2(const grading_context& context);
// What stage 2 uploads: 64 distinct transforms (other ones for the hidden checks).
std::vector<bone_pose> stage2_transforms(const grader_config& config);
check_result check_stage3(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals);
check_result check_stage4(const grading_context& context);
check_result check_stage5(const grading_context& context);
check_result check_images(const grading_context& context);

// Stage 6 (bonus): the student's skinning_dq.vert (context.student_dq_shader) against the
// reference's, which answers the skinning request as task reference_dq_skinning.
inline constexpr task reference_dq_skinning = static_cast<task>(201);
check_result check_stage6(const grading_context& context,
                          const std::vector<std::vector<bone_pose>>& reference_globals);

} // namespace grader
