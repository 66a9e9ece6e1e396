#pragma once
// The reference in public mode: its answers from the golden data (golden_file.hpp) instead of a
// child process, and the recorder that collects them when the kit is made.

#include "core/config.hpp"
#include "core/report.hpp"
#include "core/task_source.hpp"
#include "golden/golden_file.hpp"

#include <filesystem>
#include <memory>
#include <mutex>

namespace grader {

// What the golden data says of itself: the format, the model and the config keys that decide the
// questions the grader asks (times, image_times, random_poses, seed, the image size).
std::string golden_about(const grader_config& config, const model_summary& model,
                         const std::filesystem::path& model_dir);

// Throws grader_error when `data` was made for another model or other questions than `config`
// asks, naming the first key that differs: grading would need answers the golden data lacks.
void check_golden_fits(const golden_data& data, const std::string& file, const grader_config& config,
                       const model_summary& model, const std::filesystem::path& model_dir);

class golden_source : public task_source {
  public:
    golden_source(std::shared_ptr<const golden_data> data, std::string file);
    // A question the golden data does not hold throws grader_error: never a guessed answer.
    task_reply run(task t, const std::string& request) const override;

  private:
    std::shared_ptr<const golden_data> data_;
    std::string file_;
};

// Asks `inner` (the reference) and keeps each successful reply.
class recording_source : public task_source {
  public:
    explicit recording_source(const task_source& inner) : inner_(inner) {}
    task_reply run(task t, const std::string& request) const override;
    golden_data recorded(std::string about) const;

  private:
    const task_source& inner_;
    mutable std::mutex mutex_;
    mutable golden_data data_;
};

} // namespace grader
