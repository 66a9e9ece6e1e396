// grade: grades a submission of the skeletal-animation practice against the reference.
// See grader/README.md for the flags, the config, the reports and the exit codes.

#include "checks/image_plugin.hpp"
#include "core/grade.hpp"
#include "report/console.hpp"
#include "report/json_report.hpp"
#include "report/junit_report.hpp"
#include "report/markdown_report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// Exit codes, documented in grader/README.md.
constexpr int all_passed = 0, some_failed = 1, bad_usage = 2, cannot_run = 3;

const char* usage = R"(usage: grade [FOLDER] [options]
       grade --class DIR [options]

Grades the two files a student edits: FOLDER/stages.cpp and FOLDER/skinning.vert.
Without FOLDER: the working tree (student/stages.cpp and shaders/skinning.vert).
With --class: every folder in DIR is one student's submission; each gets its reports in
OUT/<folder>/, and OUT/class.csv and OUT/class.md sum up the class.

  --class DIR     grade every submission folder in DIR
  --config FILE   settings over the defaults (grader/config/default.json lists them)
  --out DIR       where the reports and images go (default: grade-report)
  --no-colour     plain console output even on a terminal
  --help          this text

Exit code: 0 all checks passed, 1 some check did not pass, 2 wrong usage, 3 the grader could not run.
)";

struct arguments {
    fs::path folder, class_dir, config, out = "grade-report";
    bool colour = isatty(STDOUT_FILENO) != 0;
    bool help = false;
};

arguments parse(int argc, char** argv) {
    arguments a;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h")
            a.help = true;
        else if (arg == "--config")
            a.config = value();
        else if (arg == "--class")
            a.class_dir = value();
        else if (arg == "--out")
            a.out = value();
        else if (arg == "--no-colour" || arg == "--no-color")
            a.colour = false;
        else if (!arg.empty() && arg[0] == '-')
            throw std::invalid_argument("unknown option '" + arg + "'");
        else if (a.folder.empty())
            a.folder = arg;
        else
            throw std::invalid_argument("more than one folder given: '" + a.folder.string() + "' and '" +
                                        arg + "'");
    }
    if (!a.folder.empty() && !a.class_dir.empty())
        throw std::invalid_argument("give a FOLDER or --class DIR, not both");
    return a;
}

void write_file(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw grader::grader_error(file.string() + ": cannot write the report");
}

void write_reports(const grader::grade_report& report, const fs::path& out) {
    write_file(out / "report.json", grader::to_json(report));
    write_file(out / "report.xml", grader::to_junit_xml(report));
    write_file(out / "report.md", grader::to_markdown(report));
}

// A submission that cannot be graded at all (missing files) still gets a row, and zero.
grader::grade_report grade_or_zero(grader::grade_request request, const fs::path& folder) {
    try {
        request.work = grader::find_submission(folder);
    } catch (const grader::grader_error& e) {
        grader::grade_report none;
        none.submission = folder.string();
        grader::check_result missing;
        missing.id = "submission";
        missing.title = "Submission";
        missing.outcome = grader::verdict::error;
        missing.diagnosis = e.what();
        for (const auto& [id, points] : request.config.points) missing.max_points += points;
        none.checks.push_back(missing);
        return none;
    }
    return grader::grade(request);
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

int grade_class(grader::grade_request request, const fs::path& class_dir, const fs::path& out) {
    std::error_code error;
    if (!fs::is_directory(class_dir, error))
        throw grader::grader_error(class_dir.string() + ": not a folder");
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(class_dir))
        if (entry.is_directory()) folders.push_back(entry.path());
    std::sort(folders.begin(), folders.end());
    if (folders.empty()) throw grader::grader_error(class_dir.string() + ": holds no submission folders");

    const std::vector<std::string> ids{"stage1", "stage2", "stage3", "stage4", "stage5", "images"};
    std::string csv = "student,points,max_points", md = "# Class results\n\n| student | points |",
                rule = "|---|---|";
    for (const auto& id : ids) csv += "," + id, md += " " + id + " |", rule += "---|";
    csv += ",problem\n";
    md += "\n" + rule + "\n";
    bool everyone_passed = true;
    for (const fs::path& folder : folders) {
        const std::string name = folder.filename().string();
        request.out_dir = out / name;
        fs::create_directories(request.out_dir);
        const grader::grade_report report = grade_or_zero(request, folder);
        write_reports(report, request.out_dir);
        everyone_passed &= report.all_passed();
        const std::string total = points_text(report.points()) + "/" + points_text(report.max_points());
        std::cout << name << ": " << total << '\n';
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
            if (c.outcome == grader::verdict::error && problem.empty())
                problem = c.title + ": " + c.diagnosis;
        csv += "," + csv_field(problem) + "\n";
        md += "\n";
    }
    write_file(out / "class.csv", csv);
    write_file(out / "class.md", md);
    std::cout << "Class summary: " << (out / "class.csv").string()
              << ", class.md; one folder of reports per student\n";
    return everyone_passed ? all_passed : some_failed;
}

} // namespace

int main(int argc, char** argv) {
    arguments args;
    try {
        args = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "grade: " << e.what() << "\n\n" << usage;
        return bad_usage;
    }
    if (args.help) {
        std::cout << usage;
        return all_passed;
    }
    grader::preload_image_plugin(); // on a thread of its own, while the submission builds
    try {
        grader::grade_request request;
        request.recipe = grader::load_recipe(GRADER_RECIPE);
        const fs::path source = request.recipe.source_dir;
        if (!args.config.empty()) request.config = grader::load_config(args.config);
        request.model_dir = source / "assets/human";
        request.out_dir = args.out;
        request.cache_dir = GRADER_CACHE_DIR;
        fs::create_directories(request.out_dir);
        if (!args.class_dir.empty()) return grade_class(request, args.class_dir, args.out);

        request.work = args.folder.empty() ? grader::working_tree_submission(source)
                                           : grader::find_submission(args.folder);
        const grader::grade_report report = grader::grade(request);
        grader::write_console(std::cout, report, args.colour);
        write_reports(report, args.out);
        std::cout << "Reports: " << (args.out / "report.json").string()
                  << ", report.xml (JUnit), report.md; images in " << (args.out / "images").string() << "\n";
        return report.all_passed() ? all_passed : some_failed;
    } catch (const std::exception& e) {
        std::cerr << "grade: " << e.what() << '\n';
        return cannot_run;
    }
}
