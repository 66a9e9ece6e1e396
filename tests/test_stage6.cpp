// Stage 6 (bonus), dual-quaternion skinning, graded by the real `grade` program on a class of
// submissions (tests/submissions/stage6/cases.json): every mistake named and every correct way of
// writing it given full marks, in English on the course's model in public mode (the student kit's
// golden data) and in Russian on the second model against the reference; the other stages untouched
// by it; off unless the config gives it points.

#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::quoted;
using test_support::read_file;

const fs::path source_dir = SKINNING_SOURCE_DIR;
const fs::path stage6_config = source_dir / "grader/config/stage6.json";

const json& cases() {
    static const json all = json::parse(read_file(source_dir / "tests/submissions/stage6/cases.json"));
    return all;
}

// A folder of its own, removed when the test ends.
struct temp_folder {
    fs::path path;
    explicit temp_folder(const std::string& name)
        : path(fs::temp_directory_path() / ("skinning-stage6-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~temp_folder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

// The case's skinning_dq.vert beside the reference's other two files.
void make_submission(const json& c, const fs::path& folder) {
    fs::create_directories(folder);
    fs::copy_file(source_dir / "reference/stages.cpp", folder / "stages.cpp");
    fs::copy_file(source_dir / "reference/skinning.vert", folder / "skinning.vert");
    const fs::path dq = folder / "skinning_dq.vert";
    if (c.contains("copy")) {
        if (!c["copy"].is_null()) fs::copy_file(source_dir / c["copy"].get<std::string>(), dq);
        return;
    }
    if (c.contains("file")) {
        fs::copy_file(source_dir / c["file"].get<std::string>(), dq);
        return;
    }
    std::string text = read_file(source_dir / "reference/skinning_dq.vert");
    for (const json& edit : c["edits"]) {
        const std::string from = edit["from"];
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << c["name"] << ": the edit does not apply: " << from;
        ASSERT_EQ(text.find(from, at + 1), std::string::npos) << c["name"] << ": occurs twice: " << from;
        text.replace(at, from.size(), edit["to"].get<std::string>());
    }
    std::ofstream(dq, std::ios::binary) << text;
}

const json& check(const json& report, const std::string& id) {
    static const json none;
    for (const json& c : report["checks"])
        if (c["id"] == id) return c;
    return none;
}

// Grades every case as one class with `options` and checks each report: stage 6's verdict, points
// and diagnosis (`diagnosis_key`: in the report's language), every other stage passed. `config`:
// grader settings besides stage 6's points, or null.
void grade_the_class(const std::string& name, const std::string& options, const std::string& diagnosis_key,
                     const json& config = nullptr) {
    const temp_folder dir(name);
    fs::path config_file = stage6_config;
    if (!config.is_null()) {
        json settings = config;
        settings["bonus"]["stage6"] = 10;
        std::ofstream(config_file = dir.path / "config.json") << settings.dump();
    }
    for (const char* kind : {"mutants", "correct"})
        for (const json& c : cases()[kind])
            make_submission(c, dir.path / "class" / c["name"].get<std::string>());
    const auto r = test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --no-html --config " +
                                             quoted(config_file.string()) + " " + options + " --class " +
                                             quoted((dir.path / "class").string()) + " --out " +
                                             quoted((dir.path / "out").string()));
    // Every student passes the five stages: a bonus stage's failure fails nobody.
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The class table has a column for the bonus stage, the reference's way 10 points in it.
    const std::string csv = read_file(dir.path / "out/class.csv");
    EXPECT_NE(csv.find(",stage1,stage2,stage3,stage4,stage5,images,stage6,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\"as_matrix\",\"as_matrix\",\"\",,110,100,20,15,25,20,10,10,10,passed,"),
              std::string::npos)
        << csv;
    for (const char* kind : {"mutants", "correct"})
        for (const json& c : cases()[kind]) {
            const std::string student = c["name"];
            const json report = json::parse(read_file(dir.path / "out" / student / "report.json"));
            const json& stage6 = check(report, "stage6");
            ASSERT_FALSE(stage6.is_null()) << student << ": no stage 6 in the report";
            EXPECT_EQ(stage6["bonus"], true) << student;
            EXPECT_EQ(stage6["max_points"], 10) << student;
            for (const json& other : report["checks"]) {
                if (other["id"] != "stage6") {
                    EXPECT_EQ(other["verdict"], "pass")
                        << student << ": " << other["id"] << " " << other["diagnosis"];
                }
            }
            // The bonus adds to the points, never to the maximum.
            EXPECT_EQ(report["max_points"], 100) << student;
            EXPECT_EQ(report["points"], 100 + stage6["points"].get<double>()) << student;
            if (std::string(kind) == "correct") {
                EXPECT_EQ(stage6["verdict"], "pass")
                    << student << " (" << c["written"] << "): " << stage6["diagnosis"];
                EXPECT_EQ(stage6["points"], 10) << student;
                continue;
            }
            EXPECT_EQ(stage6["verdict"], c.value("verdict", "fail"))
                << student << ": " << stage6["diagnosis"];
            EXPECT_NE(stage6["diagnosis"].get<std::string>().find(c[diagnosis_key].get<std::string>()),
                      std::string::npos)
                << student << ": " << stage6["diagnosis"] << "\nexpected it to contain " << c[diagnosis_key];
            EXPECT_EQ(stage6["points"], c.value("points", 0)) << student << ": " << stage6["diagnosis"];
        }
}

// As the student kit grades: its grader has no reference, and its golden data hold stage 6's answers
// and its mistake models' (grade --write-golden records them whatever the config).
TEST(Stage6, EachMistakeIsNamedAndEachCorrectWayGetsFullMarksInPublicMode) {
    grade_the_class("public", "--lang en --golden " + quoted(GOLDEN_FILE), "diagnosis");
}

// Against the reference and the instructor's mistake models, on another rig, in Russian. With one
// image time and two random poses: the stages besides stage 6 are the reference's here, and this
// keeps their share of the grading small.
TEST(Stage6, InRussianOnTheSecondModelAgainstTheReference) {
    grade_the_class("ru", "--lang ru --model " + quoted((source_dir / "assets/short_human").string()),
                    "diagnosis_ru", json{{"image_times", {0.3}}, {"random_poses", 2}});
}

// Off by default: a submission with skinning_dq.vert is graded on the five stages only, and the
// file is not listed as ignored. With the hidden checks, stage 6 has a hidden check of its own.
TEST(Stage6, IsOffByDefaultAndHasAHiddenCheckWhenOn) {
    const temp_folder dir("default");
    make_submission(json{{"name", "reference"}, {"copy", "reference/skinning_dq.vert"}}, dir.path / "s");
    const auto off = test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --lang en " +
                                               quoted((dir.path / "s").string()) + " --out " +
                                               quoted((dir.path / "off").string()));
    ASSERT_EQ(off.exit_code, 0) << off.output;
    const json report = json::parse(read_file(dir.path / "off/report.json"));
    EXPECT_TRUE(check(report, "stage6").is_null()) << off.output;
    EXPECT_EQ(report["ignored_files"], json::array()) << off.output;
    EXPECT_EQ(off.output.find("Stage 6"), std::string::npos) << off.output;

    const auto on = test_support::run_program(
        quoted(GRADE_PROGRAM) + " --lang en --config " + quoted(stage6_config.string()) + " " +
        quoted((dir.path / "s").string()) + " --out " + quoted((dir.path / "on").string()));
    ASSERT_EQ(on.exit_code, 0) << on.output;
    const json with = json::parse(read_file(dir.path / "on/report.json"));
    const json& hidden = check(with, "stage6.hidden");
    ASSERT_FALSE(hidden.is_null()) << on.output;
    EXPECT_EQ(hidden["verdict"], "pass") << hidden["diagnosis"];
    EXPECT_EQ(hidden["bonus"], true);
    EXPECT_EQ(hidden["points"], 5);
    EXPECT_EQ(with["points"], with["max_points"].get<double>() + 15) << on.output;
    EXPECT_NE(on.output.find("Stage 6 (bonus). Dual quaternions"), std::string::npos) << on.output;
}

} // namespace
