#include "core/class_grading.hpp"

#include "core/fingerprint.hpp"
#include "report/json_report.hpp"
#include "report/report_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

namespace grader {
namespace fs = std::filesystem;
namespace {

// A submission that cannot be graded at all (missing files) still gets a row, and zero.
grade_report grade_or_zero(grade_request request, const fs::path& folder) {
    try {
        request.work = find_submission(folder);
    } catch (const grader_error& e) {
        grade_report none;
        none.submission = folder.string();
        none.model = request.model;
        check_result missing;
        missing.id = "submission";
        missing.title = "Submission";
        missing.outcome = verdict::error;
        missing.diagnosis = e.what();
        for (const auto& [id, points] : request.config.points) missing.max_points += points;
        if (request.config.hidden.enabled && !request.golden)
            for (const auto& [id, points] : request.config.hidden.points) missing.max_points += points;
        none.checks.push_back(missing);
        return none;
    }
    return grade(request);
}

std::string csv_field(const std::string& text) {
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string points_text(double points) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", points);
    return text;
}

// "passed": every check passed; "error": some check could not run (or nothing was handed in);
// "failed" otherwise.
std::string status_of(const grade_report& report) {
    if (report.all_passed()) return "passed";
    for (const auto& c : report.checks)
        if (c.outcome == verdict::error) return "error";
    return "failed";
}

// The first check that did not pass, in the student's terms: the line a gradebook shows.
std::string first_diagnosis(const grade_report& report) {
    for (const auto& c : report.checks)
        if (c.outcome != verdict::pass) return c.title + ": " + c.diagnosis;
    return "";
}

// What a submission's grade depends on: the settings and its two files. Empty when it has not
// both (it is graded again, at no cost).
std::string grading_key(const grade_request& request, const fs::path& folder) {
    try {
        const submission work = find_submission(folder);
        return fingerprint()
            .add(request.settings)
            .add_file(work.stages_cpp)
            .add_file(work.vertex_shader)
            .hex();
    } catch (const grader_error&) {
        return "";
    }
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The report of an earlier grading, when it is whole (reports are written aside and renamed).
bool reuse_report(const fs::path& file, grade_report& report) {
    try {
        report = from_json(read_text(file));
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// On a terminal, one line redrawn as each submission is done:
// "[########............] 12/30  2 not passed  40 s, about 60 s left".
std::string progress_bar(std::size_t done, std::size_t total, std::size_t failing, double seconds) {
    constexpr std::size_t width = 20;
    const std::size_t filled = total == 0 ? width : done * width / total;
    const double left =
        done == 0 ? 0 : seconds / static_cast<double>(done) * static_cast<double>(total - done);
    char text[160];
    std::snprintf(text, sizeof text, "] %zu/%zu  %zu not passed  %.0f s, about %.0f s left", done, total,
                  failing, seconds, left);
    return "[" + std::string(filled, '#') + std::string(width - filled, '.') + text;
}

// Grades `folders` with `jobs` of them at a time, each into out/<folder>/ as soon as it is done,
// and says so on `progress`, one line each: in the order they finish, with how many are done and
// how many of those did not pass (on a terminal, a progress bar instead). The reports come back
// in the order of `folders`. A grader error (the reference failed, a disk full) stops the batch
// after the gradings under way.
std::vector<grade_report> grade_all(const grade_request& request, const std::vector<fs::path>& folders,
                                    const fs::path& out, unsigned jobs, bool force, bool terminal,
                                    std::ostream& progress) {
    std::vector<grade_report> reports(folders.size());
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
                const std::string name = folders[k].filename().string();
                own.out_dir = out / name;
                fs::create_directories(own.out_dir);
                // Written after the reports: a batch stopped in between grades this one again.
                const fs::path key_file = own.out_dir / ".grading-key";
                const std::string key = grading_key(request, folders[k]);
                const bool reused = !force && !key.empty() && read_text(key_file) == key &&
                                    reuse_report(own.out_dir / "report.json", reports[k]);
                if (!reused) {
                    reports[k] = grade_or_zero(own, folders[k]);
                    write_reports(reports[k], own.out_dir);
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
                char line[160];
                std::snprintf(line, sizeof line, "[%zu/%zu, %zu not passed, %.0f s] ", done, folders.size(),
                              failing, seconds);
                progress << line << name << ": " << points_text(reports[k].points()) << "/"
                         << points_text(reports[k].max_points()) << (reused ? " (graded before)" : "")
                         << std::endl;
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
        progress << reused_count << " of " << folders.size()
                 << " graded before with the same grader, config and files: their reports were kept (--force "
                    "grades them again)\n";
    return reports;
}

} // namespace

std::vector<fs::path> class_folders(const fs::path& class_dir) {
    std::error_code error;
    if (!fs::exists(class_dir, error))
        throw grader_error("--class " + class_dir.string() + ": no such folder");
    if (!fs::is_directory(class_dir, error))
        throw grader_error("--class " + class_dir.string() + ": not a folder");
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(class_dir))
        if (entry.is_directory()) folders.push_back(entry.path());
    std::sort(folders.begin(), folders.end());
    if (folders.empty())
        throw grader_error("--class " + class_dir.string() + ": holds no submission folders");
    return folders;
}

bool grade_class(const grade_request& request, const std::vector<fs::path>& folders, const fs::path& out,
                 unsigned jobs, bool force, bool terminal, std::ostream& progress) {
    std::vector<std::string> ids{"stage1", "stage2", "stage3", "stage4", "stage5", "images"};
    if (request.config.hidden.enabled && !request.golden) // then a column per hidden check too
        for (std::size_t i = 0, n = ids.size(); i < n; ++i) ids.push_back(ids[i] + ".hidden");
    std::string csv = "student,points,max_points", md = "# Class results\n\n| student | points |",
                rule = "|---|---|";
    for (const auto& id : ids) csv += "," + id, md += " " + id + " |", rule += "---|";
    csv += ",status,diagnosis,problem\n";
    // class.json: the same rows for machines, with the numbers of each student's report.json.
    nlohmann::ordered_json students = nlohmann::ordered_json::array();
    md += "\n" + rule + "\n";
    const std::vector<grade_report> reports =
        grade_all(request, folders, out, jobs, force, terminal, progress);
    bool everyone_passed = true;
    for (std::size_t k = 0; k < folders.size(); ++k) {
        const std::string name = folders[k].filename().string();
        const grade_report& report = reports[k];
        everyone_passed &= report.all_passed();
        const std::string total = points_text(report.points()) + "/" + points_text(report.max_points());
        csv += csv_field(name) + "," + points_text(report.points()) + "," + points_text(report.max_points());
        std::string shown = name; // a folder name in a table cell: its | must not end the cell
        for (std::size_t at = 0; (at = shown.find('|', at)) != std::string::npos; at += 2)
            shown.insert(at, "\\");
        md += "| " + shown + " | " + total + " |";
        std::string problem;
        for (const auto& id : ids) {
            std::string cell;
            for (const auto& c : report.checks)
                if (c.id == id) cell = points_text(c.points);
            csv += "," + cell;
            md += " " + (cell.empty() ? "-" : cell) + " |";
        }
        for (const auto& c : report.checks)
            if (c.outcome == verdict::error && problem.empty()) problem = c.title + ": " + c.diagnosis;
        const std::string status = status_of(report), diagnosis = first_diagnosis(report);
        csv += "," + status + "," + csv_field(diagnosis) + "," + csv_field(problem) + "\n";
        md += "\n";
        const auto own = nlohmann::ordered_json::parse(to_json(report));
        nlohmann::ordered_json row{{"student", name},
                                   {"points", own["points"]},
                                   {"max_points", own["max_points"]},
                                   {"status", status},
                                   {"checks", nlohmann::ordered_json::object()},
                                   {"diagnosis", diagnosis},
                                   {"report", name + "/report.json"}};
        for (const auto& c : own["checks"]) row["checks"][c["id"].get<std::string>()] = c["points"];
        students.push_back(row);
    }
    write_file(out / "class.json",
               nlohmann::ordered_json{{"schema", "skinning-grader-class/1"}, {"students", students}}.dump(
                   2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) +
                   "\n"); // a folder name need not be UTF-8
    write_file(out / "class.csv", csv);
    write_file(out / "class.md", md);
    progress << "Class summary: " << (out / "class.csv").string()
             << ", class.json, class.md; one folder of reports per student\n";
    return everyone_passed;
}

} // namespace grader
