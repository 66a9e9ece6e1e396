#pragma once
// What keeps student code away from the machine beyond the limits of child_process: a user of its
// own (when the grader runs as root) and bubblewrap (where it is installed and can start): no
// network, its own process tree, and a file system that shows the system folders and the files
// the child needs, read-only, and its own working folder, writable. Nothing else: not the
// reference, not the grader's cache, not the reports, not other students' submissions.

#include "sandbox/child_process.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct sandbox_settings {
    bool bubblewrap = true;         // use bubblewrap where it can start
    unsigned first_user_id = 61000; // children run as this uid and the next 99 (grader as root)
};

class sandbox {
  public:
    // Finds out once per process what this machine allows: whether bubblewrap starts (the first
    // call says on stderr when it is wanted but cannot), and whether we may switch users.
    explicit sandbox(const sandbox_settings& settings);

    // For a child that runs in `work_dir` and reads `read_only` (files or folders).
    confinement confine(const std::filesystem::path& work_dir,
                        const std::vector<std::filesystem::path>& read_only) const;

    // What protects the machine, in words for the report, one protection per line.
    std::vector<std::string> protections() const;

    bool uses_bubblewrap() const { return bubblewrap_; }

  private:
    bool bubblewrap_ = false;
    bool own_users_ = false;
    std::string bubblewrap_problem_;
    std::filesystem::path bwrap_;
    unsigned first_user_id_ = 0;
};

} // namespace grader
