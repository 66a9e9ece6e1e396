#pragma once
// What keeps student code away from the machine beyond the limits of child_process: a user of its
// own (when the grader runs as root) and bubblewrap (where it is installed and can start): no
// network, its own process tree, and a file system that shows the system folders and the files
// the child needs, read-only, and its own working folder, writable. Nothing else: not the
// reference, not the grader's cache, not the reports, not other students' submissions.
//
// As root, bubblewrap starts as root and binds those files with root's rights, so that the project
// may lie in a folder no other user can enter (root's home, any `mktemp -d` folder); the child
// becomes its own user inside, just before the program (util-linux's setpriv). Where it cannot
// (no bubblewrap), the child opens those files with its own user's rights: unreachable() says
// before grading when it could not.

#include "sandbox/child_process.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// The first `program` on PATH that we may run (/usr/bin:/bin without PATH); empty when none is.
std::filesystem::path find_on_path(const char* program);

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

    // Which of `paths` (files and folders the children open by name) the children's users cannot
    // reach, in one sentence that names the folder in the way and what to change; empty when they
    // can reach them all, or need not (bubblewrap binds them as root; the children run as the
    // grader's own user). Judged by the folders' owners and modes (not their ACLs); paths not
    // there yet are not judged.
    std::string unreachable(const std::vector<std::filesystem::path>& paths) const;

  private:
    bool bubblewrap_ = false;
    bool own_users_ = false;
    bool turned_off_ = false; // by the config
    std::string bubblewrap_problem_;
    std::filesystem::path bwrap_;
    std::filesystem::path setpriv_; // set: bubblewrap starts as root and setpriv becomes the child's user
    unsigned first_user_id_ = 0;
};

} // namespace grader
