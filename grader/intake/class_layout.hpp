#pragma once
// Who handed in what, in a class folder as a course platform exports it: a folder or an archive per
// student, Moodle's "Download all submissions" (a folder or flat files per student, named after the
// student and their participant number) or Canvas's "Download Submissions" (flat files named after
// the student, their user id and the file's id). Names only: nothing is read or unpacked here.

#include "intake/archive.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grader {

// What a platform's name for a submitted file or folder says.
struct platform_name {
    std::string platform; // "moodle" or "canvas"
    std::string name;     // "Jane Doe" (Moodle), "doejane" (Canvas's sortable name), or empty (anonymous)
    std::string id;       // Moodle's participant number, Canvas's user id (or anon_...)
    std::string file;     // the file's own name, the platform's prefix taken off; empty for a folder
    bool late = false;    // Canvas marked the submission late
};

// "Jane Doe_12345_assignsubmission_file" (Moodle 4; Moodle 3 ends it with `_`), or
// "Jane Doe_12345_assignsubmission_file_stages.cpp" when downloaded without folders.
std::optional<platform_name> moodle_name(const std::string& name, bool folder);

// "doejane_12345_67890_stages.cpp", "doejane_LATE_12345_67890_stages.cpp" (older Canvas: `_late_`),
// "anon_x1y2_67890_stages.cpp" under anonymous grading. A file Canvas renamed on a second upload
// ("stages-1.cpp") keeps its name here; submission_file_name undoes that.
std::optional<platform_name> canvas_name(const std::string& name);

// The name a Canvas file had on the student's machine: "stages-1.cpp" -> "stages.cpp".
std::string canvas_original_name(const std::string& file);

struct class_source {
    std::filesystem::path path; // a folder, an archive or a file in the class folder
    std::string as;             // for a platform's flat file: its own name in the submission
};

struct class_entry {
    std::string key;      // the folder of the student's reports: unique in the class
    std::string name;     // as the platform wrote it, or the folder's or archive's name
    std::string id;       // the platform's number for the student; empty for a plain folder
    std::string platform; // "folder", "archive", "moodle" or "canvas"
    bool late = false;
    std::vector<class_source> sources; // sorted
    std::vector<std::string> problems; // their entries of the class's download that were not unpacked
};

struct class_listing {
    std::vector<class_entry> entries; // sorted by key
    std::vector<std::string> ignored; // names in the class folder that belong to no student
};

// Every student's entry in `class_dir`, sorted by key; `out` (the reports' folder) is left out
// when it lies inside. `refused`, the entries of a class's download that were not unpacked into
// `class_dir` (unpack_download), go to their students' `problems`, a student of theirs alone
// getting an entry without sources; one that is nobody's is listed as ignored. Throws grader_error
// when `class_dir` is no folder or holds no submission.
class_listing list_class(const std::filesystem::path& class_dir, const std::filesystem::path& out = {},
                         const std::vector<entry_problem>& refused = {});

} // namespace grader
