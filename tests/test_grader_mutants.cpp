// The grader graded: the reference gets full marks, the untouched skeleton zero on every stage,
// each mutant (tests/submissions/mutants.json) fails exactly its own stage with the matching
// diagnosis, and each differently written correct solution gets full marks. Every submission is
// built and graded by the real grader program, as an instructor would run it.

#include "support/files.hpp"
#include "support/mutant_edits.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include <csignal>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::quoted;

const fs::path source_dir = SKINNING_SOURCE_DIR;

using test_support::read_file;

// One mutant per kind of crash and stage function: the crash put first in the function. The images
// check runs every stage function, so it fails with the same diagnosis.
json crash_mutants(const json& all) {
    json result = json::array();
    for (const json& crash : all["crashes"])
        for (const auto& [stage, anchor] : all["stage_functions"].items()) {
            const std::string kind = crash["kind"];
            json edits = json::array();
            edits.push_back({{"file", "stages.cpp"},
                             {"from", "#include <cmath>\n"},
                             {"to", "#include <cmath>\n#include <cstdlib>\n#include <exception>\n"
                                    "#include <stdexcept>\n\n" +
                                        crash.value("prelude", std::string())}});
            edits.push_back({{"file", "stages.cpp"},
                             {"from", anchor},
                             {"to", crash["code"].get<std::string>() + anchor.get<std::string>()}});
            result.push_back({{"name", kind + "_in_" + stage},
                              {"stage", stage},
                              {"diagnosis", crash["diagnosis"]},
                              {"images", {{"diagnosis", crash["diagnosis"]}}},
                              {"crashes_as", kind},
                              {"edits", edits}});
        }
    return result;
}

const json& cases() {
    static const json all = [] {
        json c = json::parse(read_file(source_dir / "tests/submissions/mutants.json"));
        for (json& m : crash_mutants(c)) c["mutants"].push_back(std::move(m));
        return c;
    }();
    return all;
}

std::vector<std::string> names(const char* list) {
    std::vector<std::string> result;
    for (const json& c : cases()[list]) result.push_back(c["name"]);
    return result;
}

const json& find(const char* list, const std::string& name) {
    for (const json& c : cases()[list])
        if (c["name"] == name) return c;
    throw std::runtime_error("no case " + name);
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("skinning-grader-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// The reference's two files with the edits applied; fails the test if an edit does not apply.
fs::path make_submission(const json& c, const fs::path& dir) {
    const test_support::edited_files edited = test_support::apply_edits(c, source_dir);
    for (const std::string& problem : edited.problems) ADD_FAILURE() << problem;
    const auto& files = edited.files;
    const json extra = c.value("extra_files", json::object());
    const fs::path folder = dir / "submission";
    fs::create_directories(folder);
    for (const auto& [name, text] : files) std::ofstream(folder / name, std::ios::binary) << text;
    for (const auto& [name, text] : extra.items()) {
        fs::create_directories((folder / name).parent_path());
        std::ofstream(folder / name, std::ios::binary) << text.get<std::string>();
    }
    return folder;
}

// A submission folder holding two of the project's files (paths relative to the project).
fs::path copy_submission(const char* stages, const char* shader, const fs::path& folder) {
    fs::create_directories(folder);
    fs::copy_file(source_dir / stages, folder / "stages.cpp");
    fs::copy_file(source_dir / shader, folder / "skinning.vert");
    return folder;
}

struct graded {
    int exit_code;
    std::string output;
    json report;
};

// `model`: the model folder relative to the project, or empty for the grader's default.
graded grade(const fs::path& folder, const fs::path& dir, const json& config = nullptr,
             const std::string& model = "", const std::string& extra_options = "") {
    // The hidden checks (grader/config/hidden.json) have tests of their own (HardCoded, below):
    // here they would only triple the time of every grading.
    std::string options = " --no-hidden" + (extra_options.empty() ? "" : " " + extra_options);
    if (!model.empty()) options += " --model " + quoted((source_dir / model).string());
    if (!config.is_null()) {
        std::ofstream(dir / "config.json") << config.dump();
        options += " --config " + quoted((dir / "config.json").string());
    }
    const fs::path out = dir / (extra_options.empty() ? "report" : "report-public");
    const auto r = test_support::run_program(quoted(GRADE_PROGRAM) + " " + quoted(folder.string()) +
                                             " --no-colour --out " + quoted(out.string()) + options);
    json report;
    if (fs::exists(out / "report.json")) report = json::parse(read_file(out / "report.json"));
    return {r.exit_code, r.output, report};
}

// The instructor's report of each case of the corpus (Corpus.IsWrittenAsClassesByConfig, below),
// kept as CORPUS_REPORTS/<its folder in the class>/report.json whatever the outcome: the test
// student_kit_corpus (tests/kit/test_kit_corpus.sh) grades the same folders with the student
// kit's grader (public mode: the reference's and the mistake models' answers read from the golden
// data) and expects these reports, once for all instead of a second grading per case here.
void keep_for_the_kit(const std::string& folder_name, const fs::path& dir) {
    const fs::path kept = fs::path(CORPUS_REPORTS) / folder_name;
    fs::remove_all(kept); // no report of an earlier build left to compare with
    fs::create_directories(kept);
    if (fs::exists(dir / "report/report.json"))
        fs::copy_file(dir / "report/report.json", kept / "report.json", fs::copy_options::overwrite_existing);
}

const json& check(const json& report, const std::string& id) {
    for (const json& c : report["checks"])
        if (c["id"] == id) return c;
    static const json none;
    ADD_FAILURE() << "no check " << id;
    return none;
}

// The second model (assets/short_human): another bone count, 8 poses, bones in another order.
const char* const second_model = "assets/short_human";

const std::vector<std::string> stage_ids{"stage1", "stage2", "stage3", "stage4", "stage5"};

bool protected_by(const json& report, const std::string& protection) {
    for (const json& line : report.value("protections", json::array()))
        if (line.get<std::string>().rfind(protection + ":", 0) == 0) return true;
    return false;
}

// The project files a case names as `untouched`, read before it is graded.
std::map<std::string, std::string> snapshot(const json& c) {
    std::map<std::string, std::string> files;
    for (const json& name : c.value("untouched", json::array()))
        files[name] = read_file(source_dir / name.get<std::string>());
    return files;
}

// What a case expects of the grading besides verdicts: files left alone, extra files listed.
void expect_no_side_effects(const json& c, const std::map<std::string, std::string>& before,
                            const graded& g) {
    for (const auto& [name, text] : before)
        EXPECT_EQ(read_file(source_dir / name), text) << name << " was changed by grading " << c["name"];
    for (const json& name : c.value("absent", json::array()))
        EXPECT_FALSE(fs::exists(source_dir / name.get<std::string>()))
            << name << " was written by " << c["name"];
    if (c.contains("ignored_files")) {
        EXPECT_EQ(g.report["ignored_files"], c["ignored_files"]) << g.output;
    }
}

std::string trimmed(std::string s) {
    const auto first = s.find_first_not_of(' ');
    return first == std::string::npos ? std::string() : s.substr(first, s.find_last_not_of(' ') - first + 1);
}

// The report never misleads: no detail shows an expected value equal to the value it got (the
// numbers are printed with the digits it takes to tell them apart), and a diagnosis says
// "nothing ..." only of a mutant made to do nothing there.
void expect_no_misleading_words(const json& c, const json& report) {
    static const std::regex pair("expected (.+), got (.+)$");
    for (const json& check : report["checks"]) {
        const auto details = check["details"].get<std::vector<std::string>>();
        for (std::size_t i = 0; i < details.size(); ++i) {
            std::smatch m;
            if (std::regex_search(details[i], m, pair)) {
                EXPECT_NE(trimmed(m[1]), trimmed(m[2])) << check["id"] << ": " << details[i];
            }
            if (details[i].rfind("expected ", 0) == 0 && i + 1 < details.size() &&
                details[i + 1].rfind("got ", 0) == 0) {
                EXPECT_NE(trimmed(details[i].substr(9)), trimmed(details[i + 1].substr(4)))
                    << check["id"] << ": " << details[i] << " / " << details[i + 1];
            }
        }
        if (check["diagnosis"].get<std::string>().find("nothing") != std::string::npos) {
            EXPECT_NE(c["diagnosis"].get<std::string>().find("nothing"), std::string::npos)
                << check["id"] << " says \"nothing\" of " << c["name"] << ": " << check["diagnosis"];
        }
    }
}

class Mutant : public testing::TestWithParam<std::string> {};

// Grades the case on `model` and expects it to fail exactly its own stages with its diagnosis.
// `dir_suffix`: told apart from the same case's folder in another test running beside it;
// `kept_for_the_kit`: its report kept for the kit's comparison (keep_for_the_kit), on the first model.
void expect_fails_its_own_stages(const json& c, const std::string& model, const std::string& dir_suffix = "",
                                 bool kept_for_the_kit = true) {
    const std::string name = c["name"];
    const fs::path dir = fresh_dir(name + (model.empty() ? "" : "-second-model") + dir_suffix);
    const auto before = snapshot(c);
    const fs::path folder = make_submission(c, dir);
    const graded g = grade(folder, dir, c.value("config", json()), model);
    if (model.empty() && kept_for_the_kit) keep_for_the_kit("mutant-" + name, dir);
    if (c.contains("needs") && !protected_by(g.report, c["needs"])) {
        GTEST_SKIP() << name << " needs " << c["needs"] << ", not in force here: " << g.report["protections"];
    }
    ASSERT_EQ(g.exit_code, 1) << g.output;
    expect_no_side_effects(c, before, g);
    expect_no_misleading_words(c, g.report);
    const std::vector<std::string> failing = c.contains("stages")
                                                 ? c["stages"].get<std::vector<std::string>>()
                                                 : std::vector<std::string>{c["stage"]};
    // A student's mistake, whatever it does, is a failed check: "error" is the grader's or the machine's.
    for (const json& result : g.report["checks"]) {
        EXPECT_NE(result["verdict"], "error")
            << result["id"] << " of " << name << ": " << result["diagnosis"];
    }
    if (c.contains("images") && model.empty()) {
        const json& result = check(g.report, "images");
        EXPECT_EQ(result["verdict"], c["images"].value("verdict", "fail")) << g.output;
        EXPECT_NE(result["diagnosis"].get<std::string>().find(c["images"]["diagnosis"].get<std::string>()),
                  std::string::npos)
            << "images diagnosis: " << result["diagnosis"]
            << "\nexpected it to mention: " << c["images"]["diagnosis"];
    }
    for (const std::string& id : stage_ids) {
        const json& result = check(g.report, id);
        if (std::find(failing.begin(), failing.end(), id) != failing.end()) {
            EXPECT_EQ(result["verdict"], c.value("verdict", "fail")) << id << ":\n" << g.output;
            EXPECT_NE(result["diagnosis"].get<std::string>().find(c["diagnosis"].get<std::string>()),
                      std::string::npos)
                << id << " diagnosis: " << result["diagnosis"]
                << "\nexpected it to mention: " << c["diagnosis"];
            EXPECT_LT(result["points"].get<double>(), result["max_points"].get<double>());
            if (c.contains("points")) {
                EXPECT_EQ(result["points"].get<double>(), c["points"].get<double>()) << id << ":\n"
                                                                                     << g.output;
            }
        } else {
            EXPECT_EQ(result["verdict"], "pass") << id << " should not be affected by " << name << ":\n"
                                                 << g.output;
        }
    }
    if (!testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST_P(Mutant, FailsExactlyItsOwnStageWithTheDiagnosis) {
    expect_fails_its_own_stages(find("mutants", GetParam()), "");
}

// The sanitizer build tests the project's code under AddressSanitizer and UBSan, where a grading
// takes 13 s instead of 1: there the mistakes are graded on the first model only (the second runs
// the same code), and of the correct solutions only the reference (a pass runs one path; the
// plain build grades them all, and test_grader_timing checks their rates and easings there too).
bool second_model_left_out() {
    return SANITIZED_BUILD;
}
bool correct_ones_left_out(const std::string& name) {
    return SANITIZED_BUILD && name != "reference_as_is";
}

// Named by the case, so that ctest and a failure say which submission it was.
std::string case_name(const testing::TestParamInfo<std::string>& info) {
    return info.param;
}

INSTANTIATE_TEST_SUITE_P(Submissions, Mutant, testing::ValuesIn(names("mutants")), case_name);

// The second model (assets/short_human: another bone count, 8 poses, bones in another order):
// every mistake shows there as on the first, and so do the mistakes that only a model unlike the
// course's shows (a bone or pose count written into the code): the `second_model` cases.
std::vector<std::string> second_model_cases() {
    std::vector<std::string> result;
    for (const json& c : cases()["mutants"])
        if (!c.contains("crashes_as") && !c.contains("first_model_only")) result.push_back(c["name"]);
    for (const json& c : cases()["second_model"]) result.push_back(c["name"]);
    return result;
}

const json& find_any(const std::string& name) {
    for (const char* list : {"mutants", "second_model"})
        for (const json& c : cases()[list])
            if (c["name"] == name) return c;
    throw std::runtime_error("no case " + name);
}

class MutantOnTheSecondModel : public testing::TestWithParam<std::string> {};

TEST_P(MutantOnTheSecondModel, FailsExactlyItsOwnStageWithTheDiagnosis) {
    if (second_model_left_out()) GTEST_SKIP() << "the plain build grades the second model";
    expect_fails_its_own_stages(find_any(GetParam()), second_model);
}

INSTANTIATE_TEST_SUITE_P(Submissions, MutantOnTheSecondModel, testing::ValuesIn(second_model_cases()),
                         case_name);

// The mistakes that meet a limit of the sandbox (time, memory, file size, output, exit): their
// verdicts and diagnoses must not depend on what else the machine is doing.
std::vector<std::string> hostile_cases() {
    static const std::vector<std::string> limit_words{"timed out",         "ran out of memory",
                                                      "file size limit",   "printed more than",
                                                      "exit() or _exit()", "blocks?"};
    std::vector<std::string> result;
    for (const json& c : cases()["mutants"])
        for (const std::string& word : limit_words)
            if (c["diagnosis"].get<std::string>().find(word) != std::string::npos) {
                result.push_back(c["name"]);
                break;
            }
    return result;
}

// Processes that spin while they live, at the grader's own priority; they die with the test
// (PR_SET_PDEATHSIG) if it crashes.
class busy_machine {
  public:
    explicit busy_machine(unsigned processes) {
        for (unsigned k = 0; k < processes; ++k) {
            const pid_t pid = fork();
            if (pid == 0) {
                prctl(PR_SET_PDEATHSIG, SIGKILL);
                volatile unsigned long spin = 0;
                for (;;) spin = spin + 1;
            }
            if (pid > 0) spinners_.push_back(pid);
        }
    }
    ~busy_machine() {
        for (const pid_t pid : spinners_) kill(pid, SIGKILL), waitpid(pid, nullptr, 0);
    }
    busy_machine(const busy_machine&) = delete;
    busy_machine& operator=(const busy_machine&) = delete;

  private:
    std::vector<pid_t> spinners_;
};

class UnderLoad : public testing::TestWithParam<std::string> {};

// Twice as many spinning processes as the machine has cores, beside the grading (and beside
// whatever else ctest runs): the same verdicts and diagnoses as on a quiet machine, which the
// case's own expectations are (Mutant tests them there).
TEST_P(UnderLoad, AHostileMutantGetsItsQuietVerdict) {
    const busy_machine busy(2 * std::max(1u, std::thread::hardware_concurrency()));
    expect_fails_its_own_stages(find("mutants", GetParam()), "", "-under-load", false);
}

INSTANTIATE_TEST_SUITE_P(Submissions, UnderLoad, testing::ValuesIn(hostile_cases()), case_name);

class CorrectVariant : public testing::TestWithParam<std::string> {};

TEST_P(CorrectVariant, GetsFullMarks) {
    if (correct_ones_left_out(GetParam())) GTEST_SKIP() << "the plain build grades every correct variant";
    const json& c = find("correct", GetParam());
    const fs::path dir = fresh_dir(GetParam());
    const auto before = snapshot(c);
    const fs::path folder = make_submission(c, dir);
    const graded g = grade(folder, dir);
    keep_for_the_kit("correct-" + GetParam(), dir);
    EXPECT_EQ(g.exit_code, 0) << g.output;
    expect_no_side_effects(c, before, g);
    EXPECT_EQ(g.report["points"], g.report["max_points"]) << g.output;
    for (const json& result : g.report["checks"]) EXPECT_EQ(result["verdict"], "pass") << result.dump(2);
    if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Submissions, CorrectVariant, testing::ValuesIn(names("correct")), case_name);

class CorrectVariantOnTheSecondModel : public testing::TestWithParam<std::string> {};

TEST_P(CorrectVariantOnTheSecondModel, GetsFullMarks) {
    if (second_model_left_out()) GTEST_SKIP() << "the plain build grades the second model";
    const json& c = find("correct", GetParam());
    const fs::path dir = fresh_dir(GetParam() + "-second-model");
    const graded g = grade(make_submission(c, dir), dir, nullptr, second_model);
    EXPECT_EQ(g.exit_code, 0) << g.output;
    EXPECT_EQ(g.report["model"]["poses"], 8) << g.output;
    for (const json& result : g.report["checks"]) EXPECT_EQ(result["verdict"], "pass") << result.dump(2);
    if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Submissions, CorrectVariantOnTheSecondModel, testing::ValuesIn(names("correct")),
                         case_name);

// Submissions written apart from the project (tests/submissions/written_apart/cases.json).
const fs::path written_apart = source_dir / "tests/submissions/written_apart";

const json& written_apart_cases() {
    static const json all = json::parse(read_file(written_apart / "cases.json"));
    return all["cases"];
}

std::vector<std::string> written_apart_names() {
    std::vector<std::string> result;
    for (const json& c : written_apart_cases()) result.push_back(c["name"]);
    return result;
}

// The written-apart submission `c` in `folder`: its author's two files, with its edits applied.
fs::path make_written_apart(const json& c, const fs::path& folder) {
    fs::create_directories(folder);
    for (const char* file : {"stages.cpp", "skinning.vert"}) {
        std::string text =
            read_file(written_apart / c.value("based_on", c["name"].get<std::string>()) / file);
        for (const json& edit : c.value("edits", json::array())) {
            if (edit["file"] != file) continue;
            const std::string from = edit["from"];
            const auto at = text.find(from);
            EXPECT_NE(at, std::string::npos) << c["name"] << ": edit does not apply: " << from;
            if (at != std::string::npos) text.replace(at, from.size(), edit["to"].get<std::string>());
        }
        std::ofstream(folder / file, std::ios::binary) << text;
    }
    return folder;
}

class WrittenApart : public testing::TestWithParam<std::string> {};

TEST_P(WrittenApart, IsGradedAsItsAuthorMeantIt) {
    json c;
    for (const json& each : written_apart_cases())
        if (each["name"] == GetParam()) c = each;
    if (!c.contains("stage") && correct_ones_left_out(GetParam()))
        GTEST_SKIP() << "the plain build grades every correct submission";
    const fs::path dir = fresh_dir("written-apart-" + GetParam());
    const fs::path folder = make_written_apart(c, dir / "submission");
    const graded g = grade(folder, dir);
    keep_for_the_kit("written-apart-" + GetParam(), dir);
    for (const json& result : g.report["checks"]) {
        EXPECT_NE(result["verdict"], "error") << result["id"] << ": " << result["diagnosis"];
    }
    for (const std::string& id : stage_ids) {
        const json& result = check(g.report, id);
        if (c.value("stage", "") == id) {
            EXPECT_EQ(result["verdict"], "fail") << c["written"] << "\n" << g.output;
            EXPECT_NE(result["diagnosis"].get<std::string>().find(c["diagnosis"].get<std::string>()),
                      std::string::npos)
                << c["written"] << "\n"
                << id << " diagnosis: " << result["diagnosis"];
        } else {
            EXPECT_EQ(result["verdict"], "pass") << c["written"] << "\n" << g.output;
        }
    }
    if (!c.contains("stage")) {
        EXPECT_EQ(g.report["points"], g.report["max_points"]) << g.output;
    }
    expect_no_misleading_words(c.contains("diagnosis") ? c : json{{"name", GetParam()}, {"diagnosis", ""}},
                               g.report);
    if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Submissions, WrittenApart, testing::ValuesIn(written_apart_names()), case_name);

// Issue 19: a pose count written into the code costs the same at any pose rate, in stage 4 and in
// the images (which draw the student at its own rate), on the model where it shows.
TEST(PoseRate, ACountWrittenIntoTheCodeCostsTheSameAtAnyRate) {
    if (second_model_left_out()) GTEST_SKIP() << "the plain build grades the second model";
    std::map<std::string, json> points;
    for (const char* name : {"six_poses_hard_coded_at_one_per_unit", "six_poses_hard_coded_at_ten_per_unit",
                             "six_poses_hard_coded_at_half_a_pose_per_unit"}) {
        const fs::path dir = fresh_dir(std::string(name) + "-costs");
        const graded g = grade(make_submission(find("mutants", name), dir), dir, nullptr, second_model);
        for (const char* id : {"stage4", "images"}) {
            const json& c = check(g.report, id);
            EXPECT_LT(c["points"].get<double>(), c["max_points"].get<double>()) << name << " " << id;
            points[name][id] = c["points"];
        }
        if (!HasFailure()) fs::remove_all(dir);
    }
    const json& at_one = points["six_poses_hard_coded_at_one_per_unit"];
    for (const auto& [name, p] : points) EXPECT_EQ(p, at_one) << name;
}

TEST(Skeleton, GetsZeroOnEveryStageAsNotImplemented) {
    const fs::path dir = fresh_dir("skeleton");
    const fs::path folder =
        copy_submission("student/stages.cpp", "shaders/skinning.vert", dir / "submission");
    const graded g = grade(folder, dir);
    keep_for_the_kit("skeleton", dir);
    EXPECT_EQ(g.exit_code, 1) << g.output;
    EXPECT_EQ(g.report["points"], 0) << g.output;
    for (const json& result : g.report["checks"]) {
        EXPECT_EQ(result["verdict"], "not implemented") << result.dump(2);
        EXPECT_NE(result["diagnosis"].get<std::string>().find("not implemented yet"), std::string::npos)
            << result.dump(2);
        EXPECT_TRUE(result["details"].empty()) << "no wall of numbers for untouched work: " << result.dump(2);
    }
    if (!HasFailure()) fs::remove_all(dir);
}

// The Russian reports (--lang ru) of mutants with a mistake in each stage, of one with a choice the
// slides leave open (notes) and of the skeleton: the words are Russian, and every machine field
// is what the English report has. The Russian diagnoses are printed, to be read.
bool has_cyrillic(const std::string& text) {
    return std::any_of(text.begin(), text.end(), [](char c) {
        const auto b = static_cast<unsigned char>(c);
        return b >= 0xD0 && b <= 0xD3;
    });
}

// An English sentence left untranslated shows itself by its little words (outside identifiers).
std::string english_words(const std::string& text) {
    static const std::regex words(
        R"((^|[^A-Za-z_])(the|is|are|not|must|should|expected|got|of|and|with)([^A-Za-z_]|$))");
    std::smatch m;
    return std::regex_search(text, m, words) ? m.str(2) : std::string();
}

TEST(InRussian, MutantsReportsReadInRussianWithTheSameMachineFields) {
    // A mistake in each stage, choices the slides leave open (notes), a framework message from the
    // child, a timeout, the skeleton. The English report beside the Russian for three of them (the
    // machine fields are the same code's for all); under the sanitizers, one.
    const std::vector<std::string> all{"parent_on_wrong_side",   "arrays_swapped",   "weights_ignored",
                                       "no_wrap_around",         "different_easing", "no_easing",
                                       "endless_loop_in_choose", "skeleton"},
        few{"no_wrap_around"}, with_english{"parent_on_wrong_side", "no_wrap_around", "different_easing"};
    for (const std::string& name : SANITIZED_BUILD ? few : all) {
        SCOPED_TRACE(name);
        const fs::path dir = fresh_dir("russian-" + name);
        const fs::path folder =
            name == "skeleton"
                ? copy_submission("student/stages.cpp", "shaders/skinning.vert", dir / "submission")
                : make_submission(find("mutants", name), dir);
        const graded ru = grade(folder, dir / "ru", nullptr, "", "--lang ru --html");
        ASSERT_FALSE(ru.report["checks"].empty()) << ru.output;
        if (std::find(with_english.begin(), with_english.end(), name) != with_english.end()) {
            const graded en = grade(folder, dir / "en", nullptr, "", "--lang en");
            ASSERT_EQ(en.report["checks"].size(), ru.report["checks"].size()) << ru.output;
            EXPECT_EQ(en.exit_code, ru.exit_code);
            EXPECT_EQ(en.report["points"], ru.report["points"]);
            for (std::size_t i = 0; i < en.report["checks"].size(); ++i) {
                const json &e = en.report["checks"][i], &r = ru.report["checks"][i];
                for (const char* field : {"id", "verdict", "points", "max_points", "visibility"})
                    EXPECT_EQ(e[field], r[field]) << field;
                EXPECT_EQ(e["details"].size(), r["details"].size()) << r.dump(2);
                EXPECT_EQ(e["notes"].size(), r["notes"].size()) << r.dump(2);
                for (const char* field : {"title", "diagnosis"})
                    EXPECT_FALSE(has_cyrillic(e[field].get<std::string>()))
                        << "Russian in the English report: " << e[field];
            }
        }
        for (const json& r : ru.report["checks"]) {
            // Details may be numbers alone; the rest must be in Russian.
            std::vector<std::string> sentences{r["title"], r["diagnosis"]}, details;
            for (const json& n : r["notes"]) sentences.push_back(n);
            for (const json& d : r["details"]) details.push_back(d);
            for (const std::string& text : sentences) {
                if (!text.empty()) {
                    EXPECT_TRUE(has_cyrillic(text)) << "not Russian: " << text;
                }
            }
            for (const auto* list : {&sentences, &details})
                for (const std::string& text : *list)
                    EXPECT_EQ(english_words(text), "") << "English left in: " << text;
            if (r["verdict"] != "pass") std::cout << name << " " << r["id"] << ": " << r["diagnosis"] << "\n";
            for (const json& n : r["notes"]) std::cout << name << " " << r["id"] << " note: " << n << "\n";
        }
        const std::string md = read_file(dir / "ru" / "report-public" / "report.md");
        EXPECT_TRUE(has_cyrillic(md.substr(0, md.find('\n')))) << "the heading of report.md: " << md;
        const std::string page = read_file(dir / "ru" / "report-public" / "report.html");
        EXPECT_NE(page.find("<html lang=\"ru\""), std::string::npos) << "report.html must say it is Russian";
        if (!HasFailure()) fs::remove_all(dir);
    }
}

// Every report file and image under `reports`, by its path relative to it, with its bytes.
std::map<std::string, std::string> files_under(const fs::path& reports) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(reports))
        if (entry.is_regular_file())
            files[fs::relative(entry.path(), reports).string()] = read_file(entry.path());
    return files;
}

// Grading is deterministic: the same submission graded again gives the same bytes in every
// report and image (the JSON report holds no timings or dates; GRADER_TIMING goes to stderr).
// Each run writes a folder of its own, so that a file left over from an earlier run cannot pass.
void expect_identical_reports(const fs::path& folder, const fs::path& dir, int runs) {
    std::map<std::string, std::string> first;
    for (int run = 0; run < runs; ++run) {
        const fs::path reports = dir / ("report-" + std::to_string(run));
        // With the hidden checks, but under the sanitizers (13 s a grading there).
        const auto r = test_support::run_program(
            quoted(GRADE_PROGRAM) + (SANITIZED_BUILD ? " --no-hidden " : " ") + quoted(folder.string()) +
            " --no-colour --out " + quoted(reports.string()));
        ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
        const auto files = files_under(reports);
        if (run == 0) {
            first = files;
            for (const char* name : {"report.json", "report.xml", "report.md", "images/diff_t_0.300.png"})
                EXPECT_TRUE(first.count(name)) << name;
            continue;
        }
        EXPECT_EQ(files.size(), first.size()) << "run " << run;
        for (const auto& [name, bytes] : first) {
            const auto again = files.find(name);
            EXPECT_TRUE(again != files.end() && again->second == bytes)
                << "run " << run << ": " << name << " differs";
        }
    }
}

TEST(Grading, TheSameSubmissionGivesIdenticalReports) {
    const fs::path dir = fresh_dir("identical");
    const fs::path reference =
        copy_submission("reference/stages.cpp", "reference/skinning.vert", dir / "reference");
    expect_identical_reports(reference, dir / "graded-reference", SANITIZED_BUILD ? 3 : 10);
    // A failing submission's diagnoses and details too.
    expect_identical_reports(make_submission(find("mutants", "parent_on_wrong_side"), dir),
                             dir / "graded-mutant", 2);
    if (!HasFailure()) fs::remove_all(dir);
}

// As root without bubblewrap, children run as another user and open the project themselves: from
// a folder that user cannot enter (a clone in root's home), the grader says so at the start and
// grades nothing (grade_in_private_folders tests that). What else would be tested here cannot be.
bool closed_to_children(const std::string& output) {
    return output.find("which cannot reach") != std::string::npos;
}

// Where bubblewrap is off or cannot start, the grader still grades, says so once, and the report
// records what was in force instead.
TEST(Sandbox, TurnedOffInTheConfigIsRecordedInTheReport) {
    const fs::path dir = fresh_dir("no-bubblewrap");
    const graded g = grade(make_submission(find("correct", "reference_as_is"), dir), dir,
                           json{{"sandbox", {{"bubblewrap", false}}}});
    if (g.exit_code == 3 && closed_to_children(g.output)) GTEST_SKIP() << g.output;
    EXPECT_EQ(g.exit_code, 0) << g.output;
    EXPECT_EQ(g.report["protections"].back(), "no bubblewrap (turned off in the config)") << g.output;
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(Sandbox, BubblewrapThatCannotStartIsNamedOnceAndGradingGoesOn) {
    const fs::path dir = fresh_dir("broken-bubblewrap");
    fs::create_directories(dir / "bin");
    // A bwrap that fails as it does where user namespaces are forbidden.
    std::ofstream(dir / "bin/bwrap")
        << "#!/bin/sh\necho 'bwrap: No permissions to create new namespace' >&2\nexit 1\n";
    fs::permissions(dir / "bin/bwrap", fs::perms(0755));
    const fs::path folder = make_submission(find("correct", "reference_as_is"), dir);
    const auto r = test_support::run_program(
        "PATH=" + quoted((dir / "bin").string()) + ":\"$PATH\" " + quoted(GRADE_PROGRAM) + " --no-hidden " +
        quoted(folder.string()) + " --no-colour --out " + quoted((dir / "report").string()));
    if (r.exit_code == 3 && closed_to_children(r.output)) GTEST_SKIP() << r.output;
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const std::string said =
        "grade: bubblewrap cannot start here: bwrap: No permissions to create new namespace; "
        "student code runs with the limits alone\n";
    const auto first = r.output.find(said);
    EXPECT_NE(first, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(said, first + 1), std::string::npos) << "said more than once:\n" << r.output;
    const json report = json::parse(read_file(dir / "report/report.json"));
    EXPECT_EQ(report["protections"].back(),
              "no bubblewrap (bubblewrap cannot start here: bwrap: No permissions to create new namespace)");
    if (!HasFailure()) fs::remove_all(dir);
}

// A submission that writes the public checks' answers into its code (tests/tools/make_hardcoded.cpp,
// made from the golden data) gets full marks in public mode, as the kit grades it; the instructor's
// hidden checks fail it, saying that its results hold only for the public inputs. Its shader is the
// reference's (a shader cannot look up 23,006 vertices), so stage 3's hidden check passes.
TEST(HardCoded, PassesThePublicChecksAndFailsTheHiddenOnes) {
    const fs::path dir = fresh_dir("hard-coded");
    const fs::path folder = dir / "submission";
    const auto made = test_support::run_program(quoted(MAKE_HARDCODED_PROGRAM) + " " + quoted(GOLDEN_FILE) +
                                                " " + quoted((source_dir / "assets/human").string()) + " " +
                                                quoted(folder.string()));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    fs::copy_file(source_dir / "reference/skinning.vert", folder / "skinning.vert");

    const graded in_public = grade(folder, dir, nullptr, "", "--public");
    EXPECT_EQ(in_public.exit_code, 0) << in_public.output;
    EXPECT_EQ(in_public.report["points"], 100) << in_public.output;
    EXPECT_TRUE(in_public.report["hidden"].is_null());

    const fs::path out = dir / "report-hidden";
    const auto r = test_support::run_program(quoted(GRADE_PROGRAM) + " " + quoted(folder.string()) +
                                             " --no-colour --out " + quoted(out.string()));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const json report = json::parse(read_file(out / "report.json"));
    EXPECT_EQ(report["hidden"]["seed"], 7207) << r.output;
    for (const json& c : report["checks"]) {
        const std::string id = c["id"];
        const bool hidden = id.size() > 7 && id.substr(id.size() - 7) == ".hidden";
        EXPECT_EQ(c["visibility"], hidden ? "hidden" : "public") << id;
        if (!hidden || id == "stage3.hidden") {
            EXPECT_EQ(c["verdict"], "pass") << c.dump(2);
            continue;
        }
        EXPECT_EQ(c["verdict"], "fail") << c.dump(2);
        EXPECT_EQ(c["points"], 0) << c.dump(2);
        EXPECT_NE(c["diagnosis"].get<std::string>().find("the results hold only for the public inputs"),
                  std::string::npos)
            << c.dump(2);
    }
    EXPECT_EQ(report["checks"].size(), 12u) << r.output;
    if (!HasFailure()) fs::remove_all(dir);
}

// The kit's golden frames and vertices come from the Mesa of whoever made the kit; a student's
// machine may run another. Mesa's other software renderer, softpipe (another rasteriser, shaders
// interpreted instead of compiled by LLVM), differs from llvmpipe in some 4 % of the pixels, all at
// edges: the public grading of correct submissions (the reference, another easing, another rate:
// the students' frames drawn three ways) and of mistakes that show in the pictures must not
// change. A mistake whose frames differ by about the threshold (no_easing: 0.21 % of the pixels at
// time 0.3, where 0.2 % may) can fall either side on another renderer, as on another Mesa.
class AnotherRenderer : public testing::TestWithParam<std::string> {};

TEST_P(AnotherRenderer, GradesAsLlvmpipeDoes) {
    if (SANITIZED_BUILD) GTEST_SKIP() << "the plain build compares the renderers";
    const bool correct = GetParam() == "reference_as_is" || GetParam().rfind("easing_", 0) == 0 ||
                         GetParam().find("per_second") != std::string::npos;
    const json& c = correct ? find("correct", GetParam()) : find("mutants", GetParam());
    const fs::path dir = fresh_dir("softpipe-" + GetParam());
    const fs::path folder = make_submission(c, dir);
    const graded llvmpipe = grade(folder, dir, nullptr, "", "--public");
    fs::rename(dir / "report-public", dir / "report-llvmpipe");
    const std::string command = "GALLIUM_DRIVER=softpipe " + quoted(GRADE_PROGRAM) + " " +
                                quoted(folder.string()) + " --public --no-colour --out " +
                                quoted((dir / "report-softpipe").string());
    const auto r = test_support::run_program(command);
    EXPECT_EQ(r.exit_code, llvmpipe.exit_code) << r.output;
    const json other = json::parse(read_file(dir / "report-softpipe/report.json"));
    // Drawn by the other renderer indeed: its pictures are not llvmpipe's.
    EXPECT_NE(read_file(dir / "report-softpipe/images/student_t_0.300.png"),
              read_file(dir / "report-llvmpipe/images/student_t_0.300.png"));
    ASSERT_EQ(other["checks"].size(), llvmpipe.report["checks"].size());
    for (std::size_t i = 0; i < other["checks"].size(); ++i) {
        const json &a = llvmpipe.report["checks"][i], &b = other["checks"][i];
        EXPECT_EQ(a["points"], b["points"]) << a["id"] << "\n" << r.output;
        EXPECT_EQ(a["verdict"], b["verdict"]) << a["id"];
        EXPECT_EQ(a["diagnosis"], b["diagnosis"]) << a["id"];
    }
    if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Submissions, AnotherRenderer,
                         testing::Values("reference_as_is", "easing_sine", "two_poses_per_second",
                                         "translation_on_normals", "lerp_not_normalised"),
                         case_name);

// The corpus as classes, for the test student_kit_corpus (tests/kit/test_kit_corpus.sh): every
// mutant, correct variant and written-apart submission on the first model, and the skeleton, one
// folder each, named as keep_for_the_kit names its report, in one class folder per config they are
// graded with (class-0 with none; class-N with its class-N.json beside it). That test grades each
// class with the kit's grader and expects the reports this build's grader gave the same cases
// (--no-hidden, in the tests above): the kit's grader has no mistake models' code, only their
// recorded answers. SKINNING_CORPUS_OUT names where; without it, a scratch folder that is removed,
// and the test checks only that every case was written.
TEST(Corpus, IsWrittenAsClassesByConfig) {
    const char* wanted = std::getenv("SKINNING_CORPUS_OUT");
    const fs::path out = wanted ? fs::path(wanted) : fresh_dir("corpus");
    std::vector<json> configs{nullptr};
    std::size_t written = 0;
    const auto class_of = [&](const json& config) {
        auto at = std::find(configs.begin(), configs.end(), config);
        if (at == configs.end()) {
            configs.push_back(config);
            at = configs.end() - 1;
            std::ofstream(out / ("class-" + std::to_string(at - configs.begin()) + ".json"))
                << config.dump(1);
        }
        return out / ("class-" + std::to_string(at - configs.begin()));
    };
    const auto add = [&](const json& c, const std::string& prefix) {
        const fs::path scratch = fresh_dir("corpus-case");
        const fs::path made = make_submission(c, scratch);
        const fs::path folder = class_of(c.value("config", json())) / (prefix + c["name"].get<std::string>());
        fs::create_directories(folder.parent_path());
        fs::remove_all(folder);
        fs::copy(made, folder, fs::copy_options::recursive);
        fs::remove_all(scratch);
        ++written;
    };
    for (const json& c : cases()["mutants"]) add(c, "mutant-");
    for (const json& c : cases()["correct"]) add(c, "correct-");
    for (const json& c : written_apart_cases()) {
        make_written_apart(c, class_of(nullptr) / ("written-apart-" + c["name"].get<std::string>()));
        ++written;
    }
    copy_submission("student/stages.cpp", "shaders/skinning.vert", class_of(nullptr) / "skeleton");
    ++written;
    std::size_t found = 0;
    for (std::size_t k = 0; k < configs.size(); ++k)
        for (const auto& entry : fs::directory_iterator(out / ("class-" + std::to_string(k))))
            found += entry.is_directory();
    EXPECT_EQ(found, written);
    EXPECT_EQ(written,
              cases()["mutants"].size() + cases()["correct"].size() + written_apart_cases().size() + 1);
    if (!wanted && !HasFailure()) fs::remove_all(out);
}

} // namespace
