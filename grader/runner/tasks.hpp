#pragma once
// The tasks of the child process, one per stage check. Each reads its request, calls the student's
// functions (stages.hpp) and returns the reply payload.

#include "runner/protocol.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace grader {

struct task_context {
    std::filesystem::path model_dir;
    std::filesystem::path vertex_shader; // the student's
    std::filesystem::path source_dir;    // the project: framework shaders, the grader's probe shader
};

// The student's shader does not compile or link: what() has the driver's messages.
struct shader_failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// The runner cannot do its part (a bad request, its own probe shader refused): the grader's fault.
struct runner_failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};
// The machine cannot give what the task needs (no GL context, the model unreadable), although the
// grader checked the model before grading: the machine's fault.
struct machine_failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string run_task(task t, const task_context& context, const std::string& request);

} // namespace grader
