#pragma once
// Grading one submission from start to end.

#include "core/config.hpp"
#include "core/report.hpp"
#include "submission/build_stages.hpp"
#include "submission/submission.hpp"

#include <filesystem>

namespace grader {

struct grade_request {
    submission work;
    grader_config config;
    build_recipe recipe;
    std::filesystem::path model_dir;
    std::filesystem::path out_dir;   // images and the child processes' working folders
    std::filesystem::path cache_dir; // compiled submissions
};

// Throws grader_error when the grader itself cannot run (the reference fails, files are missing).
grade_report grade(const grade_request& request);

} // namespace grader
