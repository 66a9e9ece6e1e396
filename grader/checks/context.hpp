#pragma once
// What every stage check gets: the config, the model, and the three ways to run code —
// the student's stages, the reference's (or its recorded answers, in the student kit), and the
// student's shader alone (stage 3, so that a C++ mistake never costs the shader's points).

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
    const task_source& reference;      // a child running the reference, or its recorded answers
    const task_runner& student_shader; // the student's skinning.vert alone (no stage functions)
    std::filesystem::path out_dir;     // where the images go
    // Stage 6: the student's skinning_dq.vert alone; null where the submission has none.
    const task_runner* student_dq_shader = nullptr;
};

// The inputs stages 1 and 3 share: the model's six poses, then seeded random ones.
std::vector<pose> test_poses(const grading_context& context);

// The name of test_poses' k-th pose in the reports: "poses[2]", or "random pose 3".
std::string test_pose_name(const grading_context& context, std::size_t k);

// The `count` largest of `all` over `tolerance`, largest first (a NaN counts as the largest): the
// bones or vertices the HTML report lists.
std::vector<worst_case> worst_cases(std::vector<worst_case> all, double tolerance, std::size_t count = 5);

// `count` random bone transforms drawn from `seed`: the same on every run and machine.
std::vector<bone_pose> random_transforms(std::uint32_t seed, int count);

// The start of a result for a stage, with its points from the config; `title` in the report
// language.
check_result start_check(const grading_context& context, const char* id, const std::string& title);

// A task that gave no usable answer, with the child's problem (or `problem`) as the diagnosis:
// failed when that is the student's code's doing (reply.blame: a crash, an exception, a limit),
// an error of the grader or the machine otherwise (could_not_run). A reply that came back whole
// but cannot be read was written by the grader's own runner.
check_result& errored(check_result& result, const task_reply& reply);
check_result& errored(check_result& result, const task_reply& reply, const std::string& problem);

// Marks `result` as an error: the grader could not run it, for `cause` (never the student's).
check_result& could_not_run(check_result& result, error_cause cause, const std::string& problem);

// The first `max` non-empty lines of a compiler's or driver's log, only those containing
// `containing` when it is given.
std::vector<std::string> log_lines(const std::string& log, std::size_t max,
                                   const std::string& containing = "");

// Awards all points, or none.
check_result& passed(check_result& result);
check_result& failed(check_result& result, verdict outcome, std::string diagnosis,
                     std::vector<std::string> details);

} // namespace grader
