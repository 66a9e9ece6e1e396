#pragma once
// What every stage check gets: the config, the model, and the three ways to run code —
// the student's stages, the reference's, and the reference's stages with the student's shader
// (stage 3 alone, so that a C++ mistake never costs the shader's points).

#include "core/config.hpp"
#include "core/report.hpp"
#include "core/task_runner.hpp"
#include "model/model.hpp"
#include "submission/submission.hpp"

#include <filesystem>
#include <vector>

namespace grader {

struct grading_context {
    const grader_config& config;
    const model& human;
    const task_runner& student;
    const task_runner& reference;
    const task_runner& student_shader; // reference stages, student's skinning.vert
    std::filesystem::path out_dir;     // where the images go
};

// The inputs stages 1 and 3 share: the model's six poses, then seeded random ones.
std::vector<pose> test_poses(const grading_context& context);

// The start of a result for a stage, with its points from the config.
check_result start_check(const grading_context& context, const char* id, const char* title);

// Marks `result` as not run to the end, with the child's problem (or `problem`) as the diagnosis.
check_result& errored(check_result& result, const task_reply& reply);
check_result& errored(check_result& result, const task_reply& reply, const std::string& problem);

// The first `max` non-empty lines of a compiler's or driver's log, only those containing
// `containing` when it is given.
std::vector<std::string> log_lines(const std::string& log, std::size_t max,
                                   const std::string& containing = "");

// Awards all points, or none.
check_result& passed(check_result& result);
check_result& failed(check_result& result, verdict outcome, std::string diagnosis,
                     std::vector<std::string> details);

} // namespace grader
