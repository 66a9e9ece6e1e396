#pragma once
// grade --watch: the work graded, then graded again each time one of its two files is saved, with
// what changed since the last grading, until Ctrl-C.

#include "grading/grade.hpp"

#include <filesystem>
#include <functional>
#include <ostream>

namespace grader {

struct watch_settings {
    bool terminal = false; // redraw the screen at each grading; else plain lines, only the changes
    bool colour = false;
    bool html = false; // also write report.html at each grading
};

// Grades `request` with its work found again by `find_work` before each grading (an editor may
// have replaced the files), writing the reports into request.out_dir each time. Files are watched
// by their folders (inotify), so that editors that save through a new file and a rename (vim,
// CLion's safe write) are seen as well as those that write in place (VS Code). Returns, after
// SIGINT, SIGTERM or SIGHUP, 128 + that signal, with its children killed and its scratch folders
// removed; a second signal ends it at once.
int watch_and_grade(grade_request request, const std::function<submission()>& find_work,
                    const watch_settings& settings, std::ostream& out);

} // namespace grader
