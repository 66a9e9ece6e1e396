#include "grading/class_grading.hpp"

#include "base/fingerprint.hpp"
#include "intake/gather.hpp"
#include "messages/translate.hpp"
#include "report/class_tables.hpp"
#include "report/display_text.hpp"
#include "report/html_report.hpp"
#include "report/json_report.hpp"
#include "report/report_files.hpp"
#include "sandbox/sandbox.hpp"
#include "similarity/compare_submissions.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <thread>

namespace grader {
namespace fs = std::filesystem;
namespace {

// `message` with the machine's path of the submission's folder written as the student's `name`: the
// reports are read by the student, who knows their files, not this machine's folders.
std::string shown_as(std::string message, const fs::path& folder, const std::string& name) {
    const std::string path = folder.string();
    for (std::size_t at = 0; !path.empty() && (at = message.find(path, at)) != std::string::npos;
         at += name.size())
        message.replace(at, path.size(), name);
    return message;
}

// A submission that cannot be graded at all (missing files) still gets a row, and zero.
grade_report grade_or_zero(grade_request request, const gathered& work, const std::string& name) {
    try {
        if (!work.problem.empty()) throw grader_error(work.problem);
        request.work = find_submission(work.folder);
        for (const std::string& note : work.notes) request.work.ignored_files.push_back(note);
    } catch (const grader_error& e) {
        grade_report none;
        none.submission = work.folder.string();
        none.model = request.model;
        check_result missing;
        missing.id = "submission";
        missing.title = tr("Submission");
        missing.outcome = verdict::error;
        missing.cause = error_cause::submission;
        missing.diagnosis = shown_as(e.what(), work.folder, name);
        for (const auto& [id, points] : request.config.points) missing.max_points += points;
        if (request.config.hidden.enabled && !request.golden)
            for (const auto& [id, points] : request.config.hidden.points) missing.max_points += points;
        none.checks.push_back(missing);
        return none;
    }
    return grade(request);
}

// What a submission's grade depends on: the settings and its two files. Empty when it has not
// both (it is graded again, at no cost).
std::string grading_key(const grade_request& request, const gathered& gathered) {
    try {
        if (!gathered.problem.empty()) return "";
        const submission work = find_submission(gathered.folder);
        return fingerprint()
            .add(request.settings)
            .add_file(work.stages_cpp)
            .add_file(work.vertex_shader)
            .hex();
    } catch (const grader_error&) {
        return "";
    }
}

// The report of an earlier grading, when it is whole (reports are written aside and renamed).
bool reuse_report(const fs::path& file, grade_report& report) {
    try {
        report = from_json(read_whole_file(file));
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// Seconds as the progress shows them: "40".
std::string whole_seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", s);
    return text;
}

// On a terminal, one line redrawn as each submission is done:
// "[########............] 12/30  2 not passed  40 s, about 60 s left".
std::string progress_bar(std::size_t done, std::size_t total, std::size_t failing, double seconds) {
    constexpr std::size_t width = 20;
    const std::size_t filled = total == 0 ? width : done * width / total;
    const double left =
        done == 0 ? 0 : seconds / static_cast<double>(done) * static_cast<double>(total - done);
    return "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] " +
           tr("{0}/{1}  {2} not passed  {3} s, about {4} s left",
              {std::to_string(done), std::to_string(total), std::to_string(failing), whole_seconds(seconds),
               whole_seconds(left)});
}

// Grades `folders` with `jobs` of them at a time, each into out/<folder>/ as soon as it is done,
// and says so on `progress`, one line each: in the order they finish, with how many are done and
// how many of those did not pass (on a terminal, a progress bar instead). The reports come back
// in the order of `folders`. A grader error (the reference failed, a disk full) stops the batch
// after the gradings under way.
// `gathered_folders` gets where each submission's files were looked for.
std::vector<grade_report> grade_all(const grade_request& request, const std::vector<class_entry>& folders,
                                    bool html, const fs::path& out, unsigned jobs, bool force, bool terminal,
                                    std::ostream& progress, std::vector<fs::path>& gathered_folders) {
    std::vector<grade_report> reports(folders.size());
    gathered_folders.assign(folders.size(), fs::path());
    std::atomic<std::size_t> next{0};
    std::mutex done_mutex;
    std::size_t done = 0, failing = 0, reused_count = 0;
    std::exception_ptr error;
    const auto start = std::chrono::steady_clock::now();
    auto worker = [&] {
        for (std::size_t k; (k = next++) < folders.size();) {
            {
                const std::lock_guard lock(done_mutex);
                if (error) return;
            }
            try {
                grade_request own = request;
                const std::string name = folders[k].key;
                own.out_dir = out / name;
                fs::create_directories(own.out_dir);
                const gathered work = gather_submission(folders[k], own.out_dir / "submission");
                if (work.problem.empty()) gathered_folders[k] = work.folder;
                // Written after the reports: a batch stopped in between grades this one again.
                const fs::path key_file = own.out_dir / ".grading-key";
                const std::string key = grading_key(request, work);
                const bool reused = !force && !key.empty() && read_whole_file(key_file) == key &&
                                    reuse_report(own.out_dir / "report.json", reports[k]);
                if (!reused) {
                    reports[k] = grade_or_zero(own, work, name);
                    write_reports(reports[k], own.out_dir);
                    if (html) write_student_html(reports[k], own.out_dir, "../index.html");
                    if (!key.empty()) write_file(key_file, key);
                }
                const std::lock_guard lock(done_mutex);
                reused_count += reused ? 1 : 0;
                ++done;
                failing += reports[k].all_passed() ? 0 : 1;
                const double seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (terminal) {
                    progress << "\r\x1b[K" << progress_bar(done, folders.size(), failing, seconds)
                             << std::flush;
                    if (done == folders.size()) progress << '\n';
                    continue;
                }
                progress << tr("[{0}/{1}, {2} not passed, {3} s]",
                               {std::to_string(done), std::to_string(folders.size()), std::to_string(failing),
                                whole_seconds(seconds)})
                         << " " << name << ": "
                         << display::format_score(reports[k].points(), reports[k].max_points())
                         << (reused ? " " + tr("(graded before)") : "") << std::endl;
            } catch (...) {
                const std::lock_guard lock(done_mutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(folders.size())));
         ++t)
        threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    if (reused_count > 0)
        progress << tr("{0} of {1} graded before with the same grader, config and files: their reports were "
                       "kept (--force grades them again)",
                       {std::to_string(reused_count), std::to_string(folders.size())})
                 << "\n";
    return reports;
}

// Each submission's two files where they were found; none for one that has not both.
std::vector<compared_submission> files_to_compare(const std::vector<class_entry>& entries,
                                                  const std::vector<fs::path>& folders) {
    std::vector<compared_submission> files;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        compared_submission s{entries[k].key, {}, {}};
        try {
            if (!folders[k].empty()) {
                const submission work = find_submission(folders[k]);
                s.stages_cpp = work.stages_cpp;
                s.vertex_shader = work.vertex_shader;
            }
        } catch (const grader_error&) {
        }
        files.push_back(s);
    }
    return files;
}

} // namespace

bool grade_class(const grade_request& request, const class_listing& listing,
                 const gradebook_settings& gradebook, bool html, const fs::path& out, unsigned jobs,
                 bool force, bool terminal, std::ostream& progress, const similarity_settings* similarity) {
    check_children_can_reach(request); // once for the class, before anyone's folder is made
    if (similarity)
        if (const std::string problem = similarity_tool_problem(); !problem.empty())
            throw grader_error(problem);
    for (const std::string& name : listing.ignored) progress << tr("Not graded: {0}", {name}) << "\n";
    std::vector<std::string> ids{"stage1", "stage2", "stage3", "stage4", "stage5", "images"};
    if (request.config.graded("stage6")) ids.push_back("stage6"); // the bonus: a column where it is graded
    if (request.config.hidden.enabled && !request.golden)         // then a column per hidden check too
        for (std::size_t i = 0, n = ids.size(); i < n; ++i) ids.push_back(ids[i] + ".hidden");
    std::vector<fs::path> folders;
    std::vector<grade_report> reports =
        grade_all(request, listing.entries, html, out, jobs, force, terminal, progress, folders);
    std::optional<class_similarity> similar;
    if (similarity) {
        similar = compare_submissions(files_to_compare(listing.entries, folders), *similarity,
                                      request.cache_dir, sandbox(request.config.sandbox));
        progress << tr("Similarity: {0} of {1} submissions compared; pairs at {3} % or more: {2} ({4})",
                       {std::to_string(similar->submissions), std::to_string(listing.entries.size()),
                        std::to_string(similar->pairs.size()), std::to_string(similarity->threshold),
                        html ? "class.json, index.html" : "class.json"})
                 << "\n";
    }
    std::vector<class_row> rows;
    bool everyone_passed = true;
    for (std::size_t k = 0; k < reports.size(); ++k) {
        const class_entry& e = listing.entries[k];
        everyone_passed &= reports[k].all_passed();
        rows.push_back({e.key, e.name, e.id, e.platform, e.late, std::move(reports[k])});
    }
    const class_similarity* found = similar ? &*similar : nullptr;
    write_file(out / "class.json", class_json(rows, found));
    write_file(out / "class.csv", class_csv(rows, ids));
    write_file(out / "class.md", class_markdown(rows, ids));
    if (html) write_class_html(rows, ids, out, found);
    std::string platforms;
    if (const std::string moodle = moodle_worksheet(rows, gradebook); !moodle.empty()) {
        write_file(out / "moodle-grades.csv", moodle);
        platforms += ", " + tr("moodle-grades.csv (Moodle's grading worksheet)");
    }
    if (const std::string canvas = canvas_gradebook(rows, gradebook); !canvas.empty()) {
        write_file(out / "canvas-grades.csv", canvas);
        platforms += ", " + tr("canvas-grades.csv (Canvas's gradebook import)");
    }
    progress << tr("Class summary: {0}, class.json, class.md{1}{2}; one folder of reports per student",
                   {(out / "class.csv").string(), html ? ", index.html" : "", platforms})
             << "\n";
    return everyone_passed;
}

} // namespace grader
