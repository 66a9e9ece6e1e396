#pragma once
// Grading one submission from start to end.

#include "core/config.hpp"
#include "core/report.hpp"
#include "golden/golden_file.hpp"
#include "submission/build_stages.hpp"
#include "submission/submission.hpp"

#include <filesystem>
#include <memory>

namespace grader {

struct grade_request {
    submission work;
    grader_config config;
    build_recipe recipe;
    std::filesystem::path model_dir; // absolute: the children run in folders of their own
    model_summary model;             // what the reports say of it (check_model)
    std::filesystem::path out_dir;   // images and the child processes' working folders
    std::filesystem::path cache_dir; // compiled submissions
    // Public mode: the reference's answers come from this golden data (read and checked against
    // the config and model by load_golden), and no reference runs (the student kit has none).
    // Null: the reference runs.
    std::shared_ptr<const golden_data> golden;
    std::string golden_file; // its name, for messages
    // When set, every answer the reference gives is recorded here (grade --write-golden).
    golden_data* record = nullptr;
    // A fingerprint of everything besides the submission's two files that decides its grade (the
    // grader, its config, the model, the reference or golden data): a class graded again skips a
    // submission whose reports were made with the same (grading/class_grading.hpp).
    std::string settings;
};

// Throws grader_error when the grader itself cannot run (the reference fails, files are missing).
grade_report grade(const grade_request& request);

// Throws grader_error, before anything is graded, when the children's users cannot reach what they
// open by name (the runner, the compiler's headers, the model, the shaders, the cache): the folder
// in the way and what to change, instead of a "does not compile" for every submission.
void check_children_can_reach(const grade_request& request);

// Removes the scratch folders this process made in `cache_dir` (the builds and work folders of
// gradings that a signal cut short).
void remove_own_scratch(const std::filesystem::path& cache_dir);

// Loads the model in `folder` with every check of the loader, so that a bad model stops the grader
// before any grading; throws grader_error with the loader's message (it names the file and what is
// wrong). `shown` is how the reports name the folder.
model_summary check_model(const std::filesystem::path& folder, const std::string& shown);

} // namespace grader
