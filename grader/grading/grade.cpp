#include "grading/grade.hpp"

#include "base/fingerprint.hpp"
#include "base/scratch_name.hpp"
#include "checks/checks.hpp"
#include "checks/mistake_models.hpp"
#include "golden/golden_source.hpp"
#include "grading/hidden_checks.hpp"
#include "messages/translate.hpp"
#include "model/load_model.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <thread>
#include <unistd.h>
#include <vector>

namespace grader {
namespace {

// When the C++ source does not compile, stages 1, 2, 4, 5 and the images cannot run (they fail:
// the source is the student's); stage 3 (the shader alone) still can.
check_result not_compiled(const grading_context& context, const char* id, const std::string& title,
                          const stages_build& build) {
    check_result r = start_check(context, id, title);
    if (!build.compiler_started)
        return could_not_run(r, error_cause::machine, tr("the compiler could not start: {0}", {build.log}));
    r.outcome = verdict::fail;
    r.diagnosis = tr("stages.cpp does not compile");
    r.details = log_lines(build.log, 6, "error");
    if (r.details.empty() && !build.log.empty()) r.details.push_back(build.log.substr(0, 400));
    return r;
}

// GRADER_TIMING=1 prints how long each part takes and when it started, for benchmarking the grader.
const auto process_start = std::chrono::steady_clock::now();
struct timed {
    const char* what;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~timed() {
        using seconds = std::chrono::duration<double>;
        if (std::getenv("GRADER_TIMING"))
            std::fprintf(stderr, "%s: %.3f s (from %.3f s)\n", what,
                         seconds(std::chrono::steady_clock::now() - start).count(),
                         seconds(start - process_start).count());
    }
};

// Everything a reference reply depends on besides the request: a change to any of these makes
// the cached replies of the reference unreachable.
std::string reference_salt(const grade_request& request, const std::filesystem::path& model_dir) {
    fingerprint f;
    f.add_file(request.recipe.runner).add_file(request.recipe.reference_library_dir / "libstages.so");
    for (const char* file : {"reference/skinning.vert", "reference/skinning_dq.vert", "shaders/shading.frag",
                             "shaders/lines.vert", "shaders/lines.frag", "grader/shaders/uniform_probe.vert"})
        f.add_file(request.recipe.source_dir / file);
    f.add_folder(model_dir);
    return f.hex();
}

// The process id in a scratch folder's name ("work-PID-N", "building-PID-N", "pch-PID-N":
// base/scratch_name.hpp), or 0 for another name (a cached build's, "pch-<fingerprint>").
long scratch_owner(const std::string& name) {
    const auto first = name.find('-'), second = name.find('-', first + 1);
    if (first == std::string::npos || second == std::string::npos) return 0;
    const std::string kind = name.substr(0, first), pid = name.substr(first + 1, second - first - 1),
                      n = name.substr(second + 1);
    auto digits = [](const std::string& t) {
        return !t.empty() && t.size() < 12 && t.find_first_not_of("0123456789") == std::string::npos;
    };
    if ((kind != "work" && kind != "building" && kind != "pch") || !digits(pid) || !digits(n)) return 0;
    return std::stol(pid);
}

// The scratch folders in `cache_dir` of the processes `whose` says.
template <typename Whose> void remove_scratch(const std::filesystem::path& cache_dir, Whose whose) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(cache_dir, error))
        if (const long pid = scratch_owner(entry.path().filename().string()); pid > 0 && whose(pid))
            std::filesystem::remove_all(entry.path(), error);
}

// Those of graders that were killed before they could remove them: a process of that number no
// longer runs.
void remove_abandoned_scratch(const std::filesystem::path& cache_dir) {
    remove_scratch(cache_dir,
                   [](long pid) { return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; });
}

// Runs the checks side by side, at most as many at once as there are cores (each mostly waits for
// its child process), starting them in `order`: the longest first, so that the short ones fill
// in beside them instead of one long check starting last.
std::vector<check_result> run_checks(std::vector<std::function<check_result()>> checks,
                                     const std::vector<std::size_t>& order) {
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < checks.size(); ++i)
        if (sorted.size() != checks.size() || sorted[i] != i)
            throw std::logic_error("run_checks: the order must name every check once");
    const unsigned width = std::max(1u, std::thread::hardware_concurrency());
    std::vector<check_result> results(checks.size());
    std::vector<std::exception_ptr> errors(checks.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k; (k = next++) < order.size();) {
            const std::size_t i = order[k];
            try {
                results[i] = checks[i]();
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> threads;
    for (unsigned k = 0; k < std::min<std::size_t>(width, checks.size()); ++k) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
    return results;
}

// What every grading of one submission shares: its build, its sandbox, its copied shaders.
struct grading_setup {
    const grade_request& request;
    const stages_build& build;
    const sandbox& box;
    process_limits limits;
    std::filesystem::path shader;    // the student's, where the children's user may read it
    std::filesystem::path dq_shader; // the same for stage 6's; empty where the submission has none
    std::filesystem::path work;      // the children's scratch folders
};

// The reference's answers, with stage 6's skinning request answered by a second child of the
// reference, the one with skinning_dq.vert: a task of its own, so that the golden data keep the two
// shaders' answers to the same request apart.
class with_dq_reference : public task_source {
  public:
    with_dq_reference(const task_source& reference, const task_source& dq) : reference_(reference), dq_(dq) {}
    task_reply run(task t, const std::string& request) const override {
        return t == reference_dq_skinning ? dq_.run(task::skinning, request) : reference_.run(t, request);
    }

  private:
    const task_source &reference_, &dq_;
};

// The six checks on `m` (in `model_dir`) with `config`, against the reference run as a child, or
// against `golden` where given; `record`, where given, receives the reference's answers.
std::vector<check_result> grade_on(const grading_setup& s, const grader_config& config, const model& m,
                                   const std::filesystem::path& model_dir, const std::string& name,
                                   const std::filesystem::path& out_dir, const golden_source* golden,
                                   golden_data* record) {
    const grade_request& request = s.request;
    const std::filesystem::path work = s.work / name;
    task_runner student(request.recipe, s.build.library_dir, s.shader, model_dir, work / "student", s.limits,
                        s.box);
    // Stage 3 runs the student's shader with the grader's uniforms: no stage functions at all.
    task_runner student_shader(request.recipe, request.recipe.no_stages_library_dir, s.shader, model_dir,
                               work / "student-shader", s.limits, s.box);
    for (task_runner* runner : {&student, &student_shader}) runner->keep_compiled_shaders(request.cache_dir);
    std::optional<task_runner> student_dq_shader;
    if (!s.dq_shader.empty()) {
        student_dq_shader.emplace(request.recipe, request.recipe.no_stages_library_dir, s.dq_shader,
                                  model_dir, work / "student-dq-shader", s.limits, s.box);
        student_dq_shader->keep_compiled_shaders(request.cache_dir);
    }
    std::optional<task_runner> reference_runners[2]; // skinning.vert, skinning_dq.vert
    std::optional<with_dq_reference> reference;
    if (!golden) {
        const std::string salt = reference_salt(request, model_dir);
        for (int k = 0; k < 2; ++k) {
            reference_runners[k].emplace(request.recipe, request.recipe.reference_library_dir,
                                         request.recipe.source_dir / (k == 0 ? "reference/skinning.vert"
                                                                             : "reference/skinning_dq.vert"),
                                         model_dir, work / (k == 0 ? "reference" : "reference-dq"), s.limits,
                                         s.box);
            reference_runners[k]->cache_replies(request.cache_dir / "reference-replies",
                                                salt + (k == 0 ? "" : "-dq"));
            reference_runners[k]->keep_compiled_shaders(request.cache_dir);
        }
        reference.emplace(*reference_runners[0], *reference_runners[1]);
    }
    // The reference's answers, and the mistake models' (checks/mistake_models.hpp): from the golden
    // data in public mode, else from the reference and the instructor's code.
    std::unique_ptr<task_source> with_models;
    if (!golden) with_models = with_mistake_models(*reference, m);
    const task_source& answers = golden ? static_cast<const task_source&>(*golden) : *with_models;
    std::optional<recording_source> recorder;
    if (record) recorder.emplace(answers);
    const grading_context context{config,
                                  m,
                                  student,
                                  recorder ? *recorder : answers,
                                  student_shader,
                                  out_dir,
                                  student_dq_shader ? &*student_dq_shader : nullptr};
    const auto reference_globals = reference_compositions(context);

    const stages_build& build = s.build;
    using check = std::function<check_result()>;
    // The title in the report language, as the check itself would give it.
    auto compiled = [&](check run, const char* id, std::string title) -> check {
        if (build.ok) return run;
        return [&, id, title] { return not_compiled(context, id, title, build); };
    };
    // Stage 6 is a bonus, graded where the config gives it points; the golden data hold its answers
    // whatever the config, so that the kit can grade it.
    const bool stage6 = config.graded("stage6"), stage6_asked = stage6 || record;
    std::vector<check> list{
        compiled([&] { return check_stage1(context, reference_globals); }, "stage1",
                 tr("Stage 1. Static pose")),
        compiled([&] { return check_stage2(context); }, "stage2", tr("Stage 2. Bone uniforms")),
        [&] {
            return check_stage3(context, reference_globals);
        }, // the shader alone: graded whatever the C++ does
        compiled([&] { return check_stage4(context); }, "stage4",
                 tr("Stage 4. Interpolation between the poses")),
        compiled([&] { return check_stage5(context); }, "stage5", tr("Stage 5. Easing")),
        compiled([&] { return check_images(context); }, "images", tr("Images: the whole animation")),
    };
    std::vector<std::size_t> order{2, 5, 1, 0,
                                   3, 4}; // stage 3 and the images render hundreds of thousands of vertices
    if (stage6_asked) {
        list.push_back([&] { return check_stage6(context, reference_globals); }); // the shader alone too
        order.insert(order.begin() + 2, list.size() - 1);
    }
    std::vector<check_result> checks = run_checks(std::move(list), order);
    if (stage6_asked && !stage6) checks.pop_back(); // asked for the golden data only

    // The untouched skeleton draws the rest pose: that is not a wrong picture, it is no work yet.
    const auto images =
        std::find_if(checks.begin(), checks.end(), [](const check_result& c) { return c.id == "images"; });
    const bool nothing_done = std::all_of(
        checks.begin(), images, [](const check_result& c) { return c.outcome == verdict::not_implemented; });
    if (nothing_done && images->outcome == verdict::fail)
        images->outcome = verdict::not_implemented, images->diagnosis = tr("not implemented yet"),
        images->details.clear();
    if (record) *record = recorder->recorded(golden_about(config, request.model, model_dir));
    return checks;
}

} // namespace

model_summary check_model(const std::filesystem::path& folder, const std::string& shown) {
    try {
        const model m = fw::load_model(folder);
        return {shown, static_cast<int>(m.bones.size()), static_cast<int>(m.poses.size()),
                static_cast<int>(m.skin.vertices.size())};
    } catch (const std::exception& e) {
        throw grader_error(e.what());
    }
}

namespace {

void check_children_can_reach(const grade_request& request, const sandbox& box) {
    const build_recipe& recipe = request.recipe;
    std::vector<std::filesystem::path> paths{recipe.runner,
                                             recipe.compiler,
                                             recipe.reference_library_dir,
                                             recipe.no_stages_library_dir,
                                             request.cache_dir,
                                             request.model_dir,
                                             recipe.source_dir / "shaders",
                                             recipe.source_dir / "grader/shaders",
                                             recipe.source_dir / "reference/skinning.vert",
                                             recipe.source_dir / "reference/skinning_dq.vert"};
    paths.insert(paths.end(), recipe.include_dirs.begin(), recipe.include_dirs.end());
    if (request.config.hidden.enabled)
        for (const std::filesystem::path& m : request.config.hidden.models)
            paths.push_back(hidden_model_dir(m, recipe.source_dir));
    std::erase_if(paths, [](const std::filesystem::path& p) { return p.empty() || p.is_relative(); });
    if (const std::string problem = box.unreachable(paths); !problem.empty()) throw grader_error(problem);
}

} // namespace

void remove_own_scratch(const std::filesystem::path& cache_dir) {
    remove_scratch(cache_dir, [](long pid) { return pid == ::getpid(); });
}

void check_children_can_reach(const grade_request& request) {
    check_children_can_reach(request, sandbox(request.config.sandbox));
}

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
    stage_limits.sanitized = request.recipe.sanitized; // the runner is; the compiler never is
    const sandbox box = [&] {
        const timed t{"sandbox"};
        return sandbox(config.sandbox);
    }();
    // Children reach their own files in the cache by name, and list nothing there.
    std::filesystem::create_directories(request.cache_dir);
    std::filesystem::permissions(request.cache_dir, std::filesystem::perms(0711));
    remove_abandoned_scratch(request.cache_dir);
    check_children_can_reach(request, box);

    const stages_build build = [&] {
        const timed t{"stages.cpp built or found built"};
        return build_stages(request.work.stages_cpp, request.recipe, request.cache_dir, config.compile_limits,
                            box);
    }();
    // The children's working folders: scratch space of this run, not part of the reports.
    const std::filesystem::path work = request.cache_dir / scratch_name("work");
    // The student's shader, copied where the children's user may read it (the submission's own
    // folder may be private to the grader's user).
    const std::filesystem::path shader = work / "submission" / shader_file;
    std::filesystem::create_directories(shader.parent_path());
    std::filesystem::copy_file(request.work.vertex_shader, shader,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::path dq_shader;
    if (!request.work.dq_shader.empty())
        std::filesystem::copy_file(request.work.dq_shader, dq_shader = work / "submission" / dq_shader_file,
                                   std::filesystem::copy_options::overwrite_existing);
    const grading_setup setup{request, build, box, stage_limits, shader, dq_shader, work};
    // The reference: a child process like the student's, or its answers recorded in the kit.
    std::optional<golden_source> golden;
    if (request.golden) golden.emplace(request.golden, request.golden_file);
    std::vector<check_result> checks;
    {
        const timed t{"checks"};
        checks = grade_on(setup, config, human, request.model_dir, "public", request.out_dir,
                          golden ? &*golden : nullptr, request.record);
    }

    // The instructor's hidden checks: every check again on inputs and models the kit never sees.
    if (config.hidden.enabled && !request.golden) {
        const timed t{"hidden checks"};
        const grader_config hidden = hidden_grading_config(config);
        std::vector<hidden_run> runs;
        runs.push_back({tr("with other inputs (seed {0})", {std::to_string(config.hidden.seed)}),
                        grade_on(setup, hidden, human, request.model_dir, "hidden-inputs",
                                 request.out_dir / "hidden" / "inputs", nullptr, nullptr)});
        for (std::size_t k = 0; k < config.hidden.models.size(); ++k) {
            const std::filesystem::path dir =
                hidden_model_dir(config.hidden.models[k], request.recipe.source_dir);
            const model other = load_hidden_model(dir, config.hidden.models[k]);
            const model_summary summary{
                config.hidden.models[k].string(), static_cast<int>(other.bones.size()),
                static_cast<int>(other.poses.size()), static_cast<int>(other.skin.vertices.size())};
            runs.push_back(
                {tr("on {0}", {summary.text()}),
                 grade_on(setup, hidden, other, dir, "hidden-model-" + std::to_string(k),
                          request.out_dir / "hidden" / ("model_" + std::to_string(k)), nullptr, nullptr)});
        }
        for (std::size_t i = 0, n = checks.size(); i < n; ++i)
            checks.push_back(combine_hidden(checks[i], runs, i, config));
    }

    std::error_code ignored;
    std::filesystem::remove_all(work, ignored);

    grade_report report;
    report.submission = request.work.folder.string();
    report.model = request.model;
    report.mode = request.golden ? "public" : "reference";
    report.ignored_files = request.work.ignored_files;
    report.protections = box.protections();
    report.checks = std::move(checks);
    report.hidden = hidden_summary_of(config, request.golden != nullptr);
    return report;
}

} // namespace grader
