// grade: grades a submission of the skeletal-animation practice against the reference.
// See grader/README.md for the flags, the config, the reports and the exit codes.

#include "base/fingerprint.hpp"
#include "base/local_time.hpp"
#include "base/memory_reuse.hpp"
#include "golden/golden_source.hpp"
#include "grading/class_grading.hpp"
#include "grading/grade.hpp"
#include "grading/hidden_checks.hpp"
#include "grading/watch.hpp"
#include "images/image_plugin.hpp"
#include "intake/class_input.hpp"
#include "messages/language.hpp"
#include "messages/translate.hpp"
#include "report/classroom_results.hpp"
#include "report/console.hpp"
#include "report/display_text.hpp"
#include "report/gradescope_results.hpp"
#include "report/html_report.hpp"
#include "report/prairielearn_results.hpp"
#include "report/report_files.hpp"
#include "similarity/compare_submissions.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string_view>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// Exit codes, documented in grader/README.md.
constexpr int all_passed = 0, some_failed = 1, bad_usage = 2, cannot_run = 3;

const char* usage = R"usage(usage: grade [FOLDER] [options]
       grade --class DIR [options]

Grades the two files a student edits: FOLDER/stages.cpp and FOLDER/skinning.vert, and
FOLDER/skinning_dq.vert for the bonus stage 6 where the config grades it
(--config grader/config/stage6.json).
Without FOLDER: the working tree (student/stages.cpp and shaders/skinning*.vert).
With --class: DIR holds one submission per student, each a folder or a .zip/.tar.gz (the
two files anywhere inside), or DIR is Moodle's or Canvas's download of all submissions (the
folder, or its .zip). Each student gets their reports in OUT/<student>/; OUT/class.csv,
class.json and class.md sum up the class, and OUT/moodle-grades.csv and canvas-grades.csv
are the platforms' grade imports for the students their downloads named.

  --class DIR     grade every submission in DIR (a folder, or a platform's .zip)
  --jobs N        with --class: grade N submissions at a time, each confined as alone
                  (default: the number of cores)
  --force         with --class: grade again the submissions whose reports in OUT were made
                  with the same grader, config and files (skipped otherwise)
  --max-grade N   with --class: the assignment's maximum grade on the platform; the grades
                  imported are the points scaled to it (default: the grader's maximum points)
  --assignment NAME
                  with --class: the assignment's column in canvas-grades.csv, as Canvas's
                  own export names it: "Title (id)" (default: "Skeletal animation")
  --model DIR     grade on the model in DIR instead of the project's assets/human (for the
                  reference and the student alike; the reports say which model it was)
  --config FILE   settings over the defaults (grader/config/default.json lists them)
  --public        grade against the reference's recorded answers (the golden data), as the
                  student kit does, even where the reference is at hand
  --golden FILE   the same, with the golden data in FILE
  --no-hidden     leave out the hidden checks (grader/config/hidden.json), which run wherever
                  the reference is at hand and public mode is not asked for
  --write-golden FILE
                  grade the reference itself and record its answers in FILE: the golden data
                  of the student kit (scripts/make-kit.sh)
  --out DIR       where the reports and images go (default: grade-report)
  --html          also write report.html, with the animation strip (about 0.4 s more); with
                  --class the default, with index.html for the class
  --no-html       with --class: no HTML report (and no strip to draw)
  --similarity    with --class: also compare every pair of submissions' stages.cpp and
                  skinning.vert (Debian's similarity-tester), the skeleton's code left out,
                  and list the pairs that look copied in class.json and index.html
  --similarity-threshold PERCENT
                  list a pair when one has at least PERCENT of its own code in the other
                  (default: 80)
  --similarity-base DIR
                  the skeleton the students were given: DIR/stages.cpp and DIR/skinning.vert
                  (default: this project's student/stages.cpp and shaders/skinning.vert)
  --watch         grade, then grade again each time stages.cpp or skinning.vert is saved,
                  saying what changed (on a terminal, the report redrawn); Ctrl-C stops
  --no-colour     plain console output even on a terminal
  --lang ru|en    the language of the reports and messages (default: the locale's, LC_ALL,
                  LC_MESSAGES or LANG; English where it is neither)

For CI and course platforms (ci/README.md; scripts/ci-grade.sh passes these):
  --gradescope FILE   also write Gradescope's results.json
  --prairielearn FILE also write PrairieLearn's results.json (with the images check's pictures)
  --classroom FILE    also write the runners GitHub Classroom's grading reporter reads
  --score-line        end with the line "SKINNING_SCORE: 87.5% (35/40 points)", for a CI's
                      coverage regex (GitLab's coverage:)
Where the grader cannot grade (a missing file, a broken build), these files are still written:
zero points and the reason (PrairieLearn: not gradable, no attempt counted).
  --help          this text

In the student kit (no reference/) the grader is always in public mode.

Exit code: 0 all checks passed, 1 some check did not pass, 2 wrong usage, 3 the grader could not run.
)usage";

struct arguments {
    fs::path folder, class_dir, config, model, out = "grade-report", golden, write_golden;
    fs::path gradescope, prairielearn, classroom; // the platforms' results files, when asked for
    bool public_mode = false, no_hidden = false, force = false, score_line = false;
    bool similarity = false, watch = false;
    int similarity_threshold = 80;
    fs::path similarity_base;
    int html = -1; // --html 1, --no-html 0; -1: the default, an HTML report for a class only
    unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
    double max_grade = 0;
    std::string assignment = "Skeletal animation";
    bool colour = isatty(STDOUT_FILENO) != 0;
    bool help = false;
};

// What --lang takes: the two names alone, not a locale's ("ru_RU.UTF-8" is LANG's form).
bool is_language_name(std::string_view name) {
    return name == "ru" || name == "en";
}

arguments parse(int argc, char** argv) {
    arguments a;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(grader::tr("{0} needs a value", {arg}));
            const std::string next = argv[++i];
            if (next.empty())
                throw std::invalid_argument(grader::tr("{0} needs a value, not an empty one", {arg}));
            if (next.rfind("--", 0) == 0)
                throw std::invalid_argument(
                    grader::tr("{0} needs a value before the option '{1}'", {arg, next}));
            return next;
        };
        if (arg == "--help" || arg == "-h")
            a.help = true;
        else if (arg == "--config")
            a.config = value();
        else if (arg == "--class")
            a.class_dir = value();
        else if (arg == "--out")
            a.out = value();
        else if (arg == "--model")
            a.model = value();
        else if (arg == "--jobs") {
            const std::string n = value();
            char* end = nullptr;
            const unsigned long parsed = std::strtoul(n.c_str(), &end, 10);
            if (n.empty() || *end != '\0' || !std::isdigit(static_cast<unsigned char>(n[0])) || parsed < 1 ||
                parsed > 256)
                throw std::invalid_argument(
                    grader::tr("--jobs needs a whole number from 1 to 256, not '{0}'", {n}));
            a.jobs = static_cast<unsigned>(parsed);
        } else if (arg == "--max-grade") {
            const std::string n = value();
            char* end = nullptr;
            a.max_grade = std::strtod(n.c_str(), &end);
            if (*end != '\0' || !std::isfinite(a.max_grade) || a.max_grade <= 0 || a.max_grade > 1e6)
                throw std::invalid_argument(grader::tr("--max-grade needs a number above 0, not '{0}'", {n}));
        } else if (arg == "--assignment")
            a.assignment = value();
        else if (arg == "--force")
            a.force = true;
        else if (arg == "--similarity")
            a.similarity = true;
        else if (arg == "--watch")
            a.watch = true;
        else if (arg == "--similarity-threshold") {
            const std::string n = value();
            char* end = nullptr;
            const long parsed = std::strtol(n.c_str(), &end, 10);
            if (*end != '\0' || !std::isdigit(static_cast<unsigned char>(n[0])) || parsed < 1 || parsed > 100)
                throw std::invalid_argument(grader::tr(
                    "--similarity-threshold needs a whole percentage from 1 to 100, not '{0}'", {n}));
            a.similarity_threshold = static_cast<int>(parsed);
            a.similarity = true;
        } else if (arg == "--similarity-base") {
            a.similarity_base = value();
            a.similarity = true;
        } else if (arg == "--html")
            a.html = 1;
        else if (arg == "--no-html")
            a.html = 0;
        else if (arg == "--no-hidden")
            a.no_hidden = true;
        else if (arg == "--public")
            a.public_mode = true;
        else if (arg == "--golden")
            a.golden = value();
        else if (arg == "--write-golden")
            a.write_golden = value();
        else if (arg == "--no-colour" || arg == "--no-color")
            a.colour = false;
        else if (arg == "--lang") {
            // Set before the options are read (asked_language); here only checked.
            const std::string name = value();
            if (!is_language_name(name))
                throw std::invalid_argument(grader::tr("--lang is ru or en, not '{0}'", {name}));
        } else if (arg == "--gradescope")
            a.gradescope = value();
        else if (arg == "--prairielearn")
            a.prairielearn = value();
        else if (arg == "--classroom")
            a.classroom = value();
        else if (arg == "--score-line")
            a.score_line = true;
        else if (!arg.empty() && arg[0] == '-')
            throw std::invalid_argument(grader::tr("unknown option '{0}'", {arg}));
        else if (a.folder.empty())
            a.folder = arg;
        else
            throw std::invalid_argument(
                grader::tr("more than one folder given: '{0}' and '{1}'", {a.folder.string(), arg}));
    }
    if (!a.folder.empty() && !a.class_dir.empty())
        throw std::invalid_argument(grader::tr("give a FOLDER or --class DIR, not both"));
    if (!a.class_dir.empty() && (!a.gradescope.empty() || !a.prairielearn.empty() || !a.classroom.empty()))
        throw std::invalid_argument(
            grader::tr("--gradescope, --prairielearn and --classroom grade one submission, not --class"));
    if (a.watch && (!a.class_dir.empty() || !a.write_golden.empty() || !a.gradescope.empty() ||
                    !a.prairielearn.empty() || !a.classroom.empty() || a.score_line))
        throw std::invalid_argument(grader::tr(
            "--watch grades one submission as it is edited: not with --class, --write-golden or a platform's "
            "results"));
    if (a.similarity && a.class_dir.empty())
        throw std::invalid_argument(
            grader::tr("--similarity compares the submissions of a class: give --class DIR"));
    if (!a.write_golden.empty() &&
        (!a.folder.empty() || !a.class_dir.empty() || a.public_mode || !a.golden.empty()))
        throw std::invalid_argument(grader::tr(
            "--write-golden grades the reference itself: no FOLDER, --class, --public or --golden"));
    return a;
}

// The language --lang asks for (the last one given), looked for before the options are read, so
// that what is wrong with them is said in it too; else the locale's.
grader::language asked_language(int argc, char** argv) {
    grader::language chosen = grader::language_from_environment();
    for (int i = 1; i + 1 < argc; ++i) {
        const std::string_view arg = argv[i], name = argv[i + 1];
        if (arg == "--lang" && is_language_name(name)) chosen = *grader::parse_language(name);
    }
    return chosen;
}

// An error message as the one line on stderr the README promises, whatever a path in it holds.
std::string one_line(std::string text) {
    for (std::size_t at = 0; (at = text.find_first_of("\r\n", at)) != std::string::npos; at += 2)
        text.replace(at, 1, text[at] == '\n' ? "\\n" : "\\r");
    return text;
}

// The moment of grading as Moodle's own worksheet writes it (and PHP's strtotime reads it back):
// "Thursday, 17 December 2026, 11:53 PM", local time.
std::string now_text() {
    return grader::local_time("%A, %d %B %Y, %I:%M %p");
}

// The reports' folder, made if missing: a file in its place stops the grader before any grading.
void make_out_folder(const fs::path& out) {
    std::error_code error;
    if (fs::exists(out, error) && !fs::is_directory(out, error))
        throw grader::grader_error(grader::tr("--out {0}: not a folder", {out.string()}));
    fs::create_directories(out, error);
    if (error)
        throw grader::grader_error(
            grader::tr("--out {0}: cannot make the folder: {1}", {out.string(), error.message()}));
}

// Ctrl-C, a kill or a closed terminal: the children, in process groups of their own that Ctrl-C
// does not reach, are killed, then the grader ends by the same signal (SA_RESETHAND made it the
// default again). Reports not written yet stay absent; those written are whole (replace_file).
extern "C" void stop(int signal) {
    grader::stop_children();
    std::raise(signal);
}

void stop_on_signals() {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction action {};
        action.sa_handler = stop;
        action.sa_flags = SA_RESETHAND;
        sigemptyset(&action.sa_mask);
        struct sigaction before {};
        sigaction(s, &action, &before);
        if (before.sa_handler == SIG_IGN) sigaction(s, &before, nullptr); // nohup, a background job
    }
}

// Everything besides a submission's files that decides its grade: this grader and its runner, the
// reference (or the golden data), the config files, the options that change the grading, the model.
std::string settings_fingerprint(const grader::grade_request& request, const arguments& args,
                                 const fs::path& hidden) {
    grader::fingerprint f;
    f.add_file("/proc/self/exe").add_file(request.recipe.runner);
    if (request.golden)
        f.add_file(request.golden_file);
    else
        f.add_file(request.recipe.reference_library_dir / "libstages.so")
            .add_file(request.recipe.source_dir / "reference/skinning.vert")
            .add_file(request.recipe.source_dir / "reference/skinning_dq.vert");
    if (!args.config.empty()) f.add_file(args.config);
    if (!hidden.empty()) f.add_file(hidden);
    f.add(args.no_hidden ? "no hidden" : "").add(request.golden ? "public" : "");
    f.add(request.config.animation_strip ? "html" : "");
    f.add(grader::to_string(grader::report_language())); // the reports' words are in it
    return f.add_folder(request.model_dir).hex();
}

// Grades the reference's own two files with every answer of the reference recorded, and writes
// them as golden data. The reference must pass its own grading: anything else is a broken build.
int record_golden(grader::grade_request request, const fs::path& file) {
    request.work = grader::find_submission(request.recipe.source_dir / "reference", request.cache_dir);
    // The images go to a scratch folder: only the answers are wanted.
    request.out_dir = request.cache_dir / ("golden-" + std::to_string(::getpid()));
    grader::golden_data recorded;
    request.record = &recorded;
    const grader::grade_report report = grader::grade(request);
    std::error_code ignored;
    fs::remove_all(request.out_dir, ignored);
    for (const auto& check : report.checks)
        if (check.outcome != grader::verdict::pass)
            throw grader::grader_error(grader::tr("--write-golden: the reference fails its own {0}: {1}",
                                                  {check.title, check.diagnosis}));
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    grader::write_golden(file, recorded);
    std::cout << grader::tr(
                     "Golden data: {0} ({1}, {2})",
                     {file.string(),
                      grader::plural(static_cast<long long>(recorded.answers.size()),
                                     "{0} answer of the reference|{0} answers of the reference"),
                      grader::plural(static_cast<long long>(fs::file_size(file)), "{0} byte|{0} bytes")})
              << "\n";
    return all_passed;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "SKINNING_SCORE: 87.5% (35/40 points)": the percentage first, because GitLab's coverage regex
// takes the first number of its match; the same words in every language, for the regex.
std::string score_line(const grader::grade_report& report) {
    const double max = report.max_points();
    return "SKINNING_SCORE: " + grader::display::format_points(max > 0 ? 100 * report.points() / max : 0) +
           "% (" + grader::display::format_score(report.points(), max) + " points)";
}

void write_platform_results(const arguments& args, const grader::grade_report& report, double seconds) {
    if (!args.gradescope.empty())
        grader::write_file(args.gradescope, grader::gradescope_results(report, seconds));
    if (!args.prairielearn.empty())
        grader::write_file(args.prairielearn, grader::prairielearn_results(report, args.out));
    if (!args.classroom.empty()) grader::write_file(args.classroom, grader::classroom_results(report));
}

// The public checks' points from the config given (the built-in ones if it cannot be read).
double default_max_points(const arguments& args) {
    grader::grader_config config;
    try {
        if (!args.config.empty()) config = grader::load_config(args.config);
    } catch (const std::exception&) {
    }
    double sum = 0;
    for (const auto& [id, points] : config.points) sum += points;
    return sum;
}

// The platforms still get their file when nothing could be graded, with the reason; a platform
// without one shows an error of its own that tells the student nothing.
void write_platform_failure(const arguments& args, const std::string& problem, double seconds) {
    try {
        if (!args.gradescope.empty())
            grader::write_file(args.gradescope, grader::gradescope_failure(problem, seconds));
        if (!args.prairielearn.empty())
            grader::write_file(args.prairielearn, grader::prairielearn_not_gradable(problem));
        // The maximum from the config the grader would have used: Classroom shows 0 of it.
        if (!args.classroom.empty())
            grader::write_file(args.classroom, grader::classroom_failure(problem, default_max_points(args)));
    } catch (const std::exception& e) {
        std::cerr << "grade: " << one_line(e.what()) << '\n';
    }
}

} // namespace

int main(int argc, char** argv) {
    grader::reuse_freed_memory();
    grader::set_report_language(asked_language(argc, argv)); // for what is wrong with the options too
    arguments args;
    try {
        args = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "grade: " << grader::tr("{0} (grade --help lists the options)", {one_line(e.what())})
                  << '\n';
        return bad_usage;
    }
    if (args.help) {
        std::cout << usage;
        return all_passed;
    }
    stop_on_signals();
    const auto started = std::chrono::steady_clock::now();
    try {
        // Everything the command line names is checked before any grading starts.
        grader::grade_request request;
        request.recipe = grader::load_recipe(GRADER_RECIPE);
        const fs::path source = request.recipe.source_dir;
        const bool has_reference = !request.recipe.reference_library_dir.empty();
        const bool public_mode = args.public_mode || !args.golden.empty() || !has_reference;
        // The hidden checks' settings first, so that --config may change them too.
        const fs::path hidden = source / "grader/config/hidden.json";
        grader::grader_config base;
        if (!public_mode && args.write_golden.empty() && !args.no_hidden && fs::exists(hidden))
            base = grader::load_config(hidden);
        request.config = args.config.empty() ? base : grader::load_config(args.config, base);
        if (args.no_hidden || !args.write_golden.empty()) request.config.hidden.enabled = false;
        // The golden data holds the strip's reference frames, for a kit's grade --html.
        const bool html = args.html == 1 || (args.html == -1 && !args.class_dir.empty());
        request.config.animation_strip = html || !args.write_golden.empty();
        if (public_mode && request.config.hidden.enabled)
            throw grader::grader_error(
                grader::tr("{0}: hidden: the hidden checks need the reference, which public mode has not",
                           {args.config.string()}));
        for (const fs::path& m :
             request.config.hidden.enabled ? request.config.hidden.models : std::vector<fs::path>{})
            grader::load_hidden_model(grader::hidden_model_dir(m, source), m);
        if (args.model.empty()) {
            request.model_dir = source / "assets/human";
            request.model = grader::check_model(request.model_dir, "assets/human");
        } else {
            try {
                request.model = grader::check_model(args.model, args.model.string());
            } catch (const grader::grader_error& e) {
                throw grader::grader_error(std::string("--model ") + e.what());
            }
            request.model_dir = fs::absolute(args.model);
        }
        request.out_dir = args.out;
        request.cache_dir = GRADER_CACHE_DIR;
        if (!args.write_golden.empty()) {
            if (!has_reference)
                throw grader::grader_error(
                    grader::tr("--write-golden: this build has no reference (a student kit?)"));
            return record_golden(request, args.write_golden);
        }
        if (public_mode) {
            const fs::path file = args.golden.empty() ? request.recipe.golden : args.golden;
            request.golden = std::make_shared<grader::golden_data>(grader::read_golden(file));
            grader::check_golden_fits(*request.golden, file.string(), request.config, request.model,
                                      request.model_dir);
            request.golden_file = file.string();
        }
        request.settings =
            settings_fingerprint(request, args, request.config.hidden.enabled ? hidden : fs::path());
        if (args.class_dir.empty())
            request.work = args.folder.empty() ? grader::working_tree_submission(source)
                                               : grader::find_submission(args.folder, args.out);
        std::optional<grader::similarity_settings> similarity;
        if (args.similarity) {
            if (const std::string problem = grader::similarity_tool_problem(); !problem.empty())
                throw grader::grader_error(problem);
            similarity.emplace();
            similarity->threshold = args.similarity_threshold;
            const fs::path base_stages = args.similarity_base.empty() ? source / "student/stages.cpp"
                                                                      : args.similarity_base / "stages.cpp";
            const fs::path base_shader = args.similarity_base.empty()
                                             ? source / "shaders/skinning.vert"
                                             : args.similarity_base / "skinning.vert";
            for (const fs::path& file : {base_stages, base_shader})
                if (!fs::is_regular_file(file))
                    throw grader::grader_error(
                        grader::tr("--similarity-base: no {0} (the skeleton's file, whose code every "
                                   "student was given)",
                                   {file.string()}));
            similarity->base_stages_cpp = fs::absolute(base_stages).string();
            similarity->base_vertex_shader = fs::absolute(base_shader).string();
        }
        grader::class_listing class_listing; // before the reports' folder is made: a wrong --class makes none
        if (!args.class_dir.empty()) class_listing = grader::open_class(args.class_dir, args.out);
        make_out_folder(request.out_dir);
        grader::prepare_image_comparison(); // OpenImageIO loads while the submission builds
        if (!args.class_dir.empty())
            return grader::grade_class(request, class_listing, {args.max_grade, args.assignment, now_text()},
                                       html, args.out, args.jobs, args.force, isatty(STDOUT_FILENO) != 0,
                                       std::cout, similarity ? &*similarity : nullptr)
                       ? all_passed
                       : some_failed;

        if (args.watch)
            return grader::watch_and_grade(
                request,
                [&] {
                    return args.folder.empty() ? grader::working_tree_submission(source)
                                               : grader::find_submission(args.folder, args.out);
                },
                {isatty(STDOUT_FILENO) != 0, args.colour, html}, std::cout);
        const grader::grade_report report = grader::grade(request);
        grader::write_console(std::cout, report, args.colour);
        grader::write_reports(report, args.out);
        if (html) grader::write_student_html(report, args.out);
        write_platform_results(args, report, seconds_since(started));
        std::cout << grader::tr("Reports: {0}, report.xml (JUnit), report.md{1}; images in {2}",
                                {(args.out / "report.json").string(), html ? ", report.html" : "",
                                 (args.out / "images").string()})
                  << "\n";
        if (args.score_line) std::cout << score_line(report) << '\n';
        return report.all_passed() ? all_passed : some_failed;
    } catch (const std::exception& e) {
        std::cerr << "grade: " << one_line(e.what()) << '\n';
        write_platform_failure(args, one_line(e.what()), seconds_since(started));
        return cannot_run;
    }
}
