#pragma once
// Names of the grader's scratch folders in its cache ("work-<pid>-<n>", "building-<pid>-<n>"):
// unique among the gradings one process runs at once (grade --class --jobs), and carrying the
// process id, by which a later grader knows a folder whose grader was killed
// (remove_abandoned_scratch in grading/grade.cpp).

#include <atomic>
#include <string>
#include <unistd.h>

namespace grader {

inline std::string scratch_name(const char* kind) {
    static std::atomic<unsigned> next{0};
    return std::string(kind) + "-" + std::to_string(::getpid()) + "-" + std::to_string(next++);
}

} // namespace grader
