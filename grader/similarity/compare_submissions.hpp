#pragma once
// The similarity check of a class: every pair of submissions' stages.cpp compared with sim_c++
// and every pair's skinning.vert with sim_c (Debian's similarity-tester: token-based, so renamed
// variables, other layout and comments do not hide a copy, and each function is found wherever it
// was moved). The skeleton's code is taken out first: the lines of each file that the tester
// finds in the skeleton's are blanked, so the given signatures and lines never count.
// The tester reads students' files: it runs as any child of the grader does, confined, with limits.

#include "sandbox/sandbox.hpp"
#include "similarity/similarity.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// One student's files, by the class row's key; a path left empty is not there (not compared).
struct compared_submission {
    std::string key;
    std::filesystem::path stages_cpp, vertex_shader;
};

// Empty when sim_c++ and sim_c are on PATH; else what to install, in one sentence.
std::string similarity_tool_problem();

// Compares each file kind in a folder of its own made under `scratch_parent` (removed after).
// Throws grader_error when the tester cannot run or fails.
class_similarity compare_submissions(const std::vector<compared_submission>& submissions,
                                     const similarity_settings& settings,
                                     const std::filesystem::path& scratch_parent, const sandbox& box);

} // namespace grader
