#include "core/grade.hpp"

#include "checks/checks.hpp"
#include "model/load_model.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace grader {
namespace {

// When the C++ source does not compile, stages 1, 2, 4, 5 and the images cannot run; stage 3
// (the shader alone) still can.
check_result not_compiled(const grading_context& context, const char* id, const char* title, const stages_build& build) {
    check_result r = start_check(context, id, title);
    r.outcome = verdict::error;
    r.diagnosis = "stages.cpp does not compile";
    std::string line;
    for (char c : build.log + "\n")
        if (c == '\n') {
            if (line.find("error") != std::string::npos && r.details.size() < 6) r.details.push_back(line);
            line.clear();
        } else
            line += c;
    if (r.details.empty() && !build.log.empty()) r.details.push_back(build.log.substr(0, 400));
    return r;
}

// GRADER_TIMING=1 prints how long each part takes, for benchmarking the grader.
struct timed {
    const char* what;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~timed() {
        if (std::getenv("GRADER_TIMING"))
            std::fprintf(stderr, "%s: %.3f s\n", what,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
};

} // namespace

grade_report grade(const grade_request& request) {
    const timed total{"grading in all"};
    const model human = [&] {
        try {
            return fw::load_model(request.model_dir);
        } catch (const std::exception& e) {
            throw grader_error(e.what());
        }
    }();
    const grader_config& config = request.config;
    process_limits stage_limits = config.stage_limits;
    if (request.recipe.sanitized) stage_limits.memory_bytes = 0; // sanitizers reserve terabytes of address space
    process_limits compile_limits = config.compile_limits;
    if (request.recipe.sanitized) compile_limits.memory_bytes = 0;

    const stages_build build = build_stages(request.work.stages_cpp, request.recipe, request.cache_dir, compile_limits);
    const std::filesystem::path work = request.out_dir / "work";
    const std::filesystem::path reference_shader = request.recipe.source_dir / "reference/skinning.vert";
    const task_runner reference(request.recipe, request.recipe.reference_library_dir, reference_shader,
                                request.model_dir, work / "reference", stage_limits);
    const task_runner student(request.recipe, build.library_dir, request.work.vertex_shader, request.model_dir,
                              work / "student", stage_limits);
    const task_runner student_shader(request.recipe, request.recipe.reference_library_dir, request.work.vertex_shader,
                                     request.model_dir, work / "student-shader", stage_limits);
    const grading_context context{config, human, student, reference, student_shader, request.out_dir};

    grade_report report;
    report.submission = request.work.folder.string();
    report.ignored_files = request.work.ignored_files;
    std::vector<std::vector<bone_pose>> reference_globals;
    if (build.ok) {
        report.checks.push_back(check_stage1(context, reference_globals));
        report.checks.push_back(check_stage2(context));
    } else {
        // Stage 3 still needs the reference's compositions: they come from the same run.
        check_stage1(grading_context{config, human, reference, reference, reference, request.out_dir}, reference_globals);
        report.checks.push_back(not_compiled(context, "stage1", "Stage 1. Static pose", build));
        report.checks.push_back(not_compiled(context, "stage2", "Stage 2. Bone uniforms", build));
    }
    report.checks.push_back(check_stage3(context, reference_globals));
    if (build.ok) {
        report.checks.push_back(check_stage4(context));
        report.checks.push_back(check_stage5(context));
        check_result images = check_images(context);
        // The untouched skeleton draws the rest pose: that is not a wrong picture, it is no work yet.
        const bool nothing_done = std::all_of(report.checks.begin(), report.checks.end(),
                                              [](const check_result& c) { return c.outcome == verdict::not_implemented; });
        if (nothing_done && images.outcome == verdict::fail)
            images.outcome = verdict::not_implemented, images.diagnosis = "not implemented yet", images.details.clear();
        report.checks.push_back(images);
    } else {
        report.checks.push_back(not_compiled(context, "stage4", "Stage 4. Interpolation between the poses", build));
        report.checks.push_back(not_compiled(context, "stage5", "Stage 5. Easing", build));
        report.checks.push_back(not_compiled(context, "images", "Images: the whole animation", build));
    }
    return report;
}

} // namespace grader
