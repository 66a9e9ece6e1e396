#pragma once
// Unpacking a student's .zip or .tar(.gz) where the grader can read it, and nowhere else. An archive
// is hostile input: its entries are checked before anything is written, links and special files
// are never made, and it may not unpack to more than its limits (a zip bomb stops at the limit).
// Entries' names are written in UTF-8 whatever the process's locale (entry_name.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct unpack_limits {
    std::uint64_t total_bytes = 64ull << 20; // all files together, as unpacked
    std::size_t files = 2000;
    std::size_t depth = 16; // folders inside one another
};

// An entry of a whole class's download that could not be unpacked, and whose it is.
struct entry_problem {
    std::string top;        // the first part of its path, a student's folder or file; empty: nobody's
    bool top_folder = true; // `top` is a folder (the entry lies inside it)
    std::string problem;    // "Jane Doe_5_assignsubmission_file/stages.cpp: damaged or encrypted (...)"
};

struct unpack_result {
    bool ok = false;
    std::string problem;                // why nothing can be graded from it (ok is false)
    std::vector<std::string> skipped;   // entries left out, and why: "link.cpp: a symbolic link"
    std::size_t files = 0;              // files written
    std::vector<entry_problem> refused; // unpack_download: the entries it did not unpack
};

// Whether `file` is named like an archive the grader unpacks: .zip, .tar, .tar.gz, .tgz.
bool is_archive_name(const std::filesystem::path& file);

// `file` without its archive suffix: "alice.tar.gz" -> "alice".
std::string archive_stem(const std::filesystem::path& file);

// Unpacks `archive` into `into`, a folder the caller has just made (empty). Refuses the whole
// archive, naming the entry, when an entry would lie outside `into` (an absolute path, a `..`), two
// entries have one name, the archive is damaged or encrypted, or it passes `limits`; what was
// written before the refusal stays in `into` for the caller to remove. Symbolic and hard links,
// devices and pipes are skipped and listed. Files are written 0644, folders 0755.
unpack_result unpack_archive(const std::filesystem::path& archive, const std::filesystem::path& into,
                             const unpack_limits& limits = {});

// A course platform's download of a whole class, where the first part of each entry's path is a
// student's folder or file: unpacked as unpack_archive does, but what would refuse a student's
// archive refuses only that entry's top (listed in `refused`, a damaged file removed, the top's
// later entries not unpacked), and the rest is unpacked. Each top may hold `each`, the whole
// `whole`. Not ok only when it is no archive, passes `whole` or cannot be written; when it is
// damaged past some entry, the rest is a problem of nobody's in `refused`.
unpack_result unpack_download(const std::filesystem::path& archive, const std::filesystem::path& into,
                              const unpack_limits& whole, const unpack_limits& each);

} // namespace grader
