#pragma once
// One student's submission made gradable: their own folder as it is, or else a folder the grader
// makes with their files copied and their archives unpacked (class_layout.hpp says which are theirs).

#include "intake/archive.hpp"
#include "intake/class_layout.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct gathered {
    std::filesystem::path folder;   // where to look for the two files (find_submission)
    std::vector<std::string> notes; // what was left out: "alice.zip: link.cpp: a symbolic link"
    std::string problem;            // an archive that cannot be unpacked: nothing is graded
};

// An entry with problems (its part of a class's download not unpacked) gets them as its problem,
// and nothing is gathered. A single plain folder that holds no archive is graded where it is. Anything else
// is gathered into `work` (removed first when it is there: a folder the grader made before): folders copied
// (regular files only), a platform's flat files under their own names (two of one name each in a
// folder of its own, so that the grader reports both), archives unpacked into a folder named after
// them, and then archives found among those files unpacked the same way, one level deep.
gathered gather_submission(const class_entry& entry, const std::filesystem::path& work,
                           const unpack_limits& limits = {});

} // namespace grader
