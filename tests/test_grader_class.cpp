// Grading a whole class in one run: one folder of reports per student, a CSV and a Markdown
// summary, and a folder without the two files graded as zero with the reason, not a stop.

#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using test_support::quoted;

using test_support::read_file;

TEST(ClassGrading, GradesEveryFolderAndSumsUp) {
    const fs::path source = SKINNING_SOURCE_DIR;
    const fs::path dir = fs::temp_directory_path() / ("skinning-class-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path class_dir = dir / "class";
    for (const char* student : {"alice", "bob", "dave"}) fs::create_directories(class_dir / student);
    fs::copy_file(source / "reference/stages.cpp", class_dir / "alice/stages.cpp");
    fs::copy_file(source / "reference/skinning.vert", class_dir / "alice/skinning.vert");
    fs::copy_file(source / "student/stages.cpp", class_dir / "bob/stages.cpp");
    fs::copy_file(source / "shaders/skinning.vert", class_dir / "bob/skinning.vert");
    std::ofstream(class_dir / "dave/notes.txt") << "forgot to hand in\n";

    const auto r =
        test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --class " +
                                  quoted(class_dir.string()) + " --out " + quoted((dir / "out").string()));
    EXPECT_EQ(r.exit_code, 1) << r.output; // some did not pass: not a failure of the grader
    const std::string csv = read_file(dir / "out/class.csv");
    EXPECT_NE(csv.find("student,points,max_points,stage1,stage2,stage3,stage4,stage5,images,status,diagnosis,"
                       "problem\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\"alice\",100,100,20,15,25,20,10,10,passed,\"\",\"\"\n"), std::string::npos) << csv;
    EXPECT_NE(
        csv.find("\"bob\",0,100,0,0,0,0,0,0,failed,\"Stage 1. Static pose: not implemented yet\",\"\"\n"),
        std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\"dave\",0,100,,,,,,,error,\"Submission: "), std::string::npos) << csv;
    EXPECT_NE(csv.find("stages.cpp: not found"), std::string::npos) << csv;
    EXPECT_NE(read_file(dir / "out/class.md").find("| alice | 100/100 |"), std::string::npos);
    const auto alice = nlohmann::json::parse(read_file(dir / "out/alice/report.json"));
    EXPECT_EQ(alice["passed"], true);
    // class.json: a row per student, in the folders' order, with the numbers of their report.json.
    const auto all = nlohmann::json::parse(read_file(dir / "out/class.json"));
    EXPECT_EQ(all["schema"], "skinning-grader-class/1");
    ASSERT_EQ(all["students"].size(), 3u);
    std::vector<std::string> order;
    for (const auto& row : all["students"]) order.push_back(row["student"]);
    EXPECT_EQ(order, (std::vector<std::string>{"alice", "bob", "dave"}));
    for (const auto& row : all["students"]) {
        if (row["student"] == "dave") continue;
        const auto own = nlohmann::json::parse(read_file(dir / "out" / row["report"].get<std::string>()));
        EXPECT_EQ(row["points"], own["points"]) << row.dump();
        EXPECT_EQ(row["max_points"], own["max_points"]);
        for (const auto& c : own["checks"]) EXPECT_EQ(row["checks"][c["id"].get<std::string>()], c["points"]);
    }
    EXPECT_EQ(all["students"][0]["status"], "passed");
    EXPECT_EQ(all["students"][1]["status"], "failed");
    EXPECT_EQ(all["students"][1]["diagnosis"], "Stage 1. Static pose: not implemented yet");
    EXPECT_EQ(all["students"][2]["status"], "error");
    EXPECT_TRUE(fs::exists(dir / "out/bob/report.xml"));
    if (!HasFailure()) fs::remove_all(dir);
}

} // namespace
