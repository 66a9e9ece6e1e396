#pragma once
// A submission: the two files a student edits, found in a folder. Anything else in the folder is
// listed and ignored, never built.

#include "base/grader_error.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

inline constexpr const char* stages_file = "stages.cpp";
inline constexpr const char* shader_file = "skinning.vert";
inline constexpr const char* dq_shader_file = "skinning_dq.vert"; // stage 6, a bonus: may be missing

struct submission {
    std::filesystem::path folder;           // as given (the reports show it)
    std::filesystem::path stages_cpp;       // the C++ stages, absolute
    std::filesystem::path vertex_shader;    // stage 3, absolute (the children run elsewhere)
    std::filesystem::path dq_shader;        // stage 6, absolute; empty where the folder has none
    std::vector<std::string> ignored_files; // relative to folder, sorted
};

// A folder with stages.cpp and skinning.vert, and maybe skinning_dq.vert. Throws grader_error
// naming what is missing.
// `reports` (the grader's --out folder) is left out of the ignored files when it lies inside.
submission find_submission(const std::filesystem::path& folder, const std::filesystem::path& reports = {});

// The student's working tree of the project: student/stages.cpp, shaders/skinning.vert and
// shaders/skinning_dq.vert.
submission working_tree_submission(const std::filesystem::path& source_dir);

} // namespace grader
