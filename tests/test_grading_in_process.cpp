// The grading of one submission run in this process: grading/grade.cpp and every check, on real
// submissions (the reference, the skeleton, a mistake of each stage from the mutants' corpus). The
// plain build grades the whole corpus through the grader's program (test_grader_mutants); this is
// where the sanitizer build sees the checks' own code at work.

#include "grading/grade.hpp"
#include "support/files.hpp"
#include "support/mutant_edits.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using test_support::read_file;

const fs::path source_dir = SKINNING_SOURCE_DIR;

// The two files in a folder of their own, graded; the folder goes with the grading. With a
// skinning_dq.vert, stage 6 (the bonus) is graded too.
grader::grade_report grade_files(const std::string& stages, const std::string& shader,
                                 const std::string& dq_shader = "") {
    const test_support::temp_folder dir("skinning-in-process");
    const fs::path folder = dir.path / "submission", out = dir.path / "out";
    fs::create_directories(folder);
    std::ofstream(folder / "stages.cpp", std::ios::binary) << stages;
    std::ofstream(folder / "skinning.vert", std::ios::binary) << shader;
    grader::grade_request request;
    if (!dq_shader.empty()) {
        std::ofstream(folder / "skinning_dq.vert", std::ios::binary) << dq_shader;
        request.config.bonus["stage6"] = 10;
    }
    request.recipe = grader::load_recipe(GRADER_RECIPE);
    request.model_dir = source_dir / "assets/human";
    request.model = grader::check_model(request.model_dir, "assets/human");
    request.out_dir = out;
    request.cache_dir = GRADER_CACHE_DIR;
    request.work = grader::find_submission(folder, out);
    return grader::grade(request);
}

const grader::check_result& check(const grader::grade_report& report, const std::string& id) {
    for (const grader::check_result& c : report.checks)
        if (c.id == id) return c;
    throw std::runtime_error("no check " + id);
}

TEST(InProcessGrading, TheReferencePassesEveryCheck) {
    const grader::grade_report report = grade_files(read_file(source_dir / "reference/stages.cpp"),
                                                    read_file(source_dir / "reference/skinning.vert"),
                                                    read_file(source_dir / "reference/skinning_dq.vert"));
    ASSERT_EQ(report.checks.size(), 7u);
    EXPECT_EQ(report.points(), 110);
    EXPECT_EQ(report.max_points(), 100);
    for (const grader::check_result& c : report.checks)
        EXPECT_EQ(c.outcome, grader::verdict::pass) << c.id << ": " << c.diagnosis;
}

TEST(InProcessGrading, TheSkeletonIsNotImplementedAnywhere) {
    const grader::grade_report report = grade_files(read_file(source_dir / "student/stages.cpp"),
                                                    read_file(source_dir / "shaders/skinning.vert"));
    for (const grader::check_result& c : report.checks) {
        EXPECT_NE(c.outcome, grader::verdict::pass) << c.id;
        EXPECT_NE(c.diagnosis.find("not implemented yet"), std::string::npos) << c.id << ": " << c.diagnosis;
    }
}

// The first plain mistake of each stage in the corpus (no config, nothing it needs of the machine):
// each stage's mistake search runs, and names it as the plain build's test of the program does.
std::vector<std::string> one_mistake_per_stage() {
    const json cases = json::parse(read_file(source_dir / "tests/submissions/mutants.json"));
    std::vector<std::string> names;
    for (const char* stage : {"stage1", "stage2", "stage3", "stage4", "stage5"})
        for (const json& c : cases["mutants"])
            if (c.value("stage", "") == stage && !c.contains("config") && !c.contains("needs") &&
                !c.contains("stages") && !c.contains("verdict")) {
                names.push_back(c["name"]);
                break;
            }
    return names;
}

class InProcessMistake : public testing::TestWithParam<std::string> {};

TEST_P(InProcessMistake, FailsItsStageWithItsDiagnosis) {
    const json cases = json::parse(read_file(source_dir / "tests/submissions/mutants.json"));
    json c;
    for (const json& m : cases["mutants"])
        if (m["name"] == GetParam()) c = m;
    const test_support::edited_files edited = test_support::apply_edits(c, source_dir);
    ASSERT_TRUE(edited.problems.empty()) << edited.problems.front();
    const grader::grade_report report =
        grade_files(edited.files.at("stages.cpp"), edited.files.at("skinning.vert"));
    const grader::check_result& failed = check(report, c["stage"]);
    EXPECT_EQ(failed.outcome, grader::verdict::fail) << failed.diagnosis;
    EXPECT_NE(failed.diagnosis.find(c["diagnosis"].get<std::string>()), std::string::npos)
        << failed.diagnosis << "\nexpected it to mention: " << c["diagnosis"];
    for (const char* other : {"stage1", "stage2", "stage3", "stage4", "stage5"}) {
        if (other != c["stage"]) {
            EXPECT_EQ(check(report, other).outcome, grader::verdict::pass) << other;
        }
    }
}

// Stage 6's mistake search (the mistake models of dual quaternions) on its first mutant.
TEST(InProcessGrading, AStage6MistakeIsNamed) {
    const json cases = json::parse(read_file(source_dir / "tests/submissions/stage6/cases.json"));
    const json& c = cases["mutants"][0];
    std::string dq = read_file(source_dir / "reference/skinning_dq.vert");
    for (const json& edit : c["edits"]) {
        const auto at = dq.find(edit["from"].get<std::string>());
        ASSERT_NE(at, std::string::npos) << edit["from"];
        dq.replace(at, edit["from"].get<std::string>().size(), edit["to"].get<std::string>());
    }
    const grader::grade_report report = grade_files(read_file(source_dir / "reference/stages.cpp"),
                                                    read_file(source_dir / "reference/skinning.vert"), dq);
    const grader::check_result& stage6 = check(report, "stage6");
    EXPECT_EQ(stage6.outcome, grader::verdict::fail);
    EXPECT_NE(stage6.diagnosis.find(c["diagnosis"].get<std::string>()), std::string::npos)
        << stage6.diagnosis;
    EXPECT_TRUE(report.all_passed()) << "a bonus stage fails nobody";
}

INSTANTIATE_TEST_SUITE_P(Corpus, InProcessMistake, testing::ValuesIn(one_mistake_per_stage()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

} // namespace
