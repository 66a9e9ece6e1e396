#pragma once
// Compiles a submission's stages.cpp into libstages.so, with the compiler and flags of the project's
// own build (build/<preset>/grader_recipe.txt, written by CMake), and keeps the result in a cache
// keyed by the source and the flags: grading the same source again does not compile again.

#include "sandbox/child_process.hpp"
#include "sandbox/sandbox.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct build_recipe {
    std::string compiler;
    std::vector<std::string> flags;
    std::vector<std::string> include_dirs;
    bool sanitized = false;                      // sanitizer builds cannot take a memory limit
    std::filesystem::path runner;                // student_runner
    std::filesystem::path reference_library_dir; // the reference's libstages.so; empty in the student kit
    std::filesystem::path no_stages_library_dir; // a libstages.so whose functions all throw (stage 3)
    std::filesystem::path golden;                // the reference's recorded answers (public mode)
    std::filesystem::path source_dir;            // the project
};

// Reads the recipe; throws grader_error naming the file and the line when it is not readable.
build_recipe load_recipe(const std::filesystem::path& file);

struct stages_build {
    bool ok = false;
    bool compiler_started = true;      // false: the machine's fault, not the source's
    std::string log;                   // the compiler's messages (capped), with the student's file name
    std::filesystem::path library_dir; // holds libstages.so when ok
    bool cached = false;
    double seconds = 0.0;
};

// Whether the first thing the preprocessor sees in `source` (comments and blank lines aside) is
// `#include "stages.hpp"`, as in the skeleton: then the compile reads stages.hpp precompiled (made
// once per recipe in the cache), which halves it. A file that defines a macro first (such as
// GLM_FORCE_SWIZZLE) is compiled as it is, so that GLM is read after the macro.
bool starts_with_stages_include(const std::string& source);

// The compiler runs confined like student code (a source can include any file it can see), and a
// source that includes anything but the framework's headers and the system's is refused.
stages_build build_stages(const std::filesystem::path& stages_cpp, const build_recipe& recipe,
                          const std::filesystem::path& cache_dir, const process_limits& limits,
                          const sandbox& box);

} // namespace grader
