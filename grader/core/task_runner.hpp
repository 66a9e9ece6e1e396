#pragma once
// Runs one task of the child process (runner/protocol.hpp) on one implementation of the stages, a
// student's or the reference's, and turns whatever happened into a reply or a message that says
// what went wrong in words a student understands.

#include "core/shader_cache.hpp"
#include "core/task_source.hpp"
#include "sandbox/child_process.hpp"
#include "sandbox/sandbox.hpp"
#include "submission/build_stages.hpp"

#include <filesystem>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace grader {

class task_runner : public task_source {
  public:
    // `library_dir` holds the libstages.so to run; `vertex_shader` is the skinning shader to use.
    // Each child gets an empty folder of its own in `work_dir`, removed when it ends.
    task_runner(const build_recipe& recipe, std::filesystem::path library_dir,
                std::filesystem::path vertex_shader, std::filesystem::path model_dir,
                std::filesystem::path work_dir, process_limits limits, const sandbox& box);

    // Two checks that ask the same small question (stage 5 and the images both need the easing)
    // get the answer of one child: the first asks, the other waits for it.
    task_reply run(task t, const std::string& request) const override;

    // Keeps successful replies in `dir`, named by the request and `salt` (which must change with
    // anything else that changes a reply): for the reference, whose replies never change.
    void cache_replies(std::filesystem::path dir, std::string salt);

    // Keeps what Mesa compiles for this runner's GL children in `cache_dir` (core/shader_cache.hpp).
    void keep_compiled_shaders(const std::filesystem::path& cache_dir);

  private:
    task_reply run_cached(task t, const std::string& request) const;
    task_reply run_child_task(task t, const std::string& request) const;
    child_outcome run_child_once(task t, const std::string& request) const;
    const build_recipe& recipe_;
    std::filesystem::path library_dir_, vertex_shader_, model_dir_, work_dir_;
    process_limits limits_;
    const sandbox& sandbox_;
    std::filesystem::path cache_dir_;
    std::string cache_salt_;
    std::optional<shader_cache> shaders_;
    mutable std::mutex asked_mutex_;
    mutable std::map<std::string, std::shared_future<task_reply>> asked_;
};

// "SIGSEGV: segmentation fault" and the like, for the signals student code dies of.
std::string describe_signal(int signal);

} // namespace grader
