// Grading a whole class in one run: one folder of reports per student, a CSV and a Markdown
// summary, and a folder without the two files graded as zero with the reason, not a stop.

#include "support/archive_writer.hpp"
#include "support/files.hpp"
#include "support/run_program.hpp"
#include "support/zip_bytes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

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
    EXPECT_NE(csv.find("student,name,id,late,points,max_points,stage1,stage2,stage3,stage4,stage5,images,"
                       "status,diagnosis,"
                       "problem\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\"alice\",\"alice\",\"\",,100,100,20,15,25,20,10,10,passed,\"\",\"\"\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\"bob\",\"bob\",\"\",,0,100,0,0,0,0,0,0,failed,\"Stage 1. Static pose: not "
                       "implemented yet\",\"\"\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("\"dave\",\"dave\",\"\",,0,100,,,,,,,error,\"Submission: "), std::string::npos) << csv;
    // Named as the student knows the file, not by this machine's folders.
    EXPECT_NE(csv.find("\"Submission: dave/stages.cpp: not found"), std::string::npos) << csv;
    EXPECT_EQ(csv.find(class_dir.string()), std::string::npos) << csv;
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
    // A class gets the HTML report unless --no-html: each student's page, and the index.
    EXPECT_TRUE(fs::exists(dir / "out/index.html"));
    EXPECT_NE(read_file(dir / "out/bob/report.html").find("Stage 1. Static pose"), std::string::npos);
    // On a terminal (script(1) gives the grader one), a progress bar redrawn in place instead.
    const auto on_terminal = test_support::run_program(
        "script -qec " +
        quoted(quoted(GRADE_PROGRAM) + " --no-hidden --no-html --class " + quoted(class_dir.string()) +
               " --out " + quoted((dir / "out-terminal").string())) +
        " /dev/null");
    EXPECT_EQ(on_terminal.exit_code, 1) << on_terminal.output;
    EXPECT_NE(on_terminal.output.find("\r\x1b[K[####################] 3/3  2 not passed"), std::string::npos)
        << on_terminal.output;
    EXPECT_EQ(on_terminal.output.find("alice: 100/100"), std::string::npos) << on_terminal.output;
    if (!HasFailure()) fs::remove_all(dir);
}

// --similarity: class.json lists the disguised copy (tests/submissions/similarity/) with what it was
// copied from, and not the solution written apart; used wrongly, or without the tester, it says so
// before anything is graded.
TEST(ClassGrading, SimilarityListsTheCopyInClassJsonAndIsRefusedWhereItCannotRun) {
    const fs::path source = SKINNING_SOURCE_DIR;
    const test_support::temp_folder dir("skinning-class-similarity");
    const fs::path class_dir = dir.path / "class";
    for (const auto& [student, folder] : std::vector<std::pair<std::string, fs::path>>{
             {"alice", "tests/submissions/written_apart/ok_mat4"},
             {"Борис", "tests/submissions/similarity/copied_ok_mat4"},
             {"clara", "tests/submissions/written_apart/ok_own_slerp"}}) {
        fs::create_directories(class_dir / student);
        for (const char* file : {"stages.cpp", "skinning.vert"})
            fs::copy_file(source / folder / file, class_dir / student / file);
    }
    const std::string grade =
        quoted(GRADE_PROGRAM) + " --no-hidden --no-html --class " + quoted(class_dir.string());
    const auto r =
        test_support::run_program(grade + " --similarity --out " + quoted((dir.path / "out").string()));
    EXPECT_EQ(r.exit_code, 0) << r.output; // all three are correct
    EXPECT_NE(r.output.find("Similarity: 3 of 3 submissions compared; pairs at 80 % or more: 2 (class.json)"),
              std::string::npos)
        << r.output;
    const auto all = nlohmann::json::parse(read_file(dir.path / "out/class.json"));
    const auto& similarity = all["similarity"];
    EXPECT_EQ(similarity["threshold"], 80);
    EXPECT_EQ(similarity["submissions"], 3);
    EXPECT_EQ(similarity["base"]["stages.cpp"], fs::absolute(source / "student/stages.cpp").string());
    ASSERT_EQ(similarity["pairs"].size(), 2u) << similarity.dump(1);
    std::vector<std::string> files;
    for (const auto& pair : similarity["pairs"]) {
        EXPECT_EQ(pair["a"], "alice");
        EXPECT_EQ(pair["b"], "Борис");
        EXPECT_GE(pair["share"].get<int>(), 95);
        EXPECT_EQ(pair["share"], std::max(pair["a_share"].get<int>(), pair["b_share"].get<int>()));
        ASSERT_FALSE(pair["passages"].empty());
        EXPECT_GT(pair["passages"][0]["tokens"].get<int>(), 24);
        files.push_back(pair["file"]);
    }
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, (std::vector<std::string>{"skinning.vert", "stages.cpp"}));
    // Without it, class.json has no such part.
    const auto plain = test_support::run_program(grade + " --out " + quoted((dir.path / "plain").string()));
    EXPECT_FALSE(nlohmann::json::parse(read_file(dir.path / "plain/class.json")).contains("similarity"));

    // Wrong use: a usage error (2), nothing graded.
    for (const std::string& wrong :
         {quoted(GRADE_PROGRAM) + " --similarity " + quoted(class_dir.string() + "/alice"),
          grade + " --similarity-threshold 0", grade + " --similarity-threshold 80%"}) {
        const auto refused =
            test_support::run_program(wrong + " --out " + quoted((dir.path / "wrong").string()));
        EXPECT_EQ(refused.exit_code, 2) << wrong << "\n" << refused.output;
        EXPECT_NE(refused.output.find("--similarity"), std::string::npos) << refused.output;
    }
    EXPECT_FALSE(fs::exists(dir.path / "wrong"));
    // A base without the skeleton's files, and a machine without the tester: the grader cannot run (3),
    // says what is missing, and grades nobody.
    const auto no_base = test_support::run_program(grade + " --similarity-base " + quoted(dir.path.string()) +
                                                   " --out " + quoted((dir.path / "no-base").string()));
    EXPECT_EQ(no_base.exit_code, 3) << no_base.output;
    EXPECT_NE(no_base.output.find("--similarity-base: no " + (dir.path / "stages.cpp").string()),
              std::string::npos)
        << no_base.output;
    const auto no_tool =
        test_support::run_program("PATH=" + quoted(dir.path.string()) + " " + grade + " --similarity --out " +
                                  quoted((dir.path / "no-tool").string()));
    EXPECT_EQ(no_tool.exit_code, 3) << no_tool.output;
    EXPECT_NE(no_tool.output.find("apt install similarity-tester"), std::string::npos) << no_tool.output;
    EXPECT_FALSE(fs::exists(dir.path / "no-tool/alice"));
}

// A class as Moodle and Canvas hand it out: Moodle's "Download all submissions" zip (a folder per
// student, a zip inside one, a hostile archive in another) and Canvas's flat files (late, renamed
// on a second upload). Names and ids come from the platforms' names, the gradebook imports have
// the scaled grades, and a broken submission gets its reason while the rest are graded.
TEST(ClassGrading, PlatformDownloadsGiveNamesIdsAndGradeImports) {
    using test_support::archive_item;
    using test_support::archive_kind;
    const fs::path source = SKINNING_SOURCE_DIR;
    const test_support::temp_folder dir("skinning-class-platforms");
    const std::string stages = read_file(source / "reference/stages.cpp"),
                      shader = read_file(source / "reference/skinning.vert");
    // Moodle: the zip holds the students' folders; Jane's folder holds her own zip of her project.
    const fs::path jane_zip = dir.path / "jane-project.zip";
    test_support::write_archive(
        jane_zip, archive_kind::zip,
        {{"project/student/stages.cpp", stages}, {"project/shaders/skinning.vert", shader}});
    const fs::path evil_zip = dir.path / "evil.zip";
    test_support::write_archive(evil_zip, archive_kind::zip, {{"../../../stolen.cpp", stages}});
    const fs::path download = dir.path / "PR10-Skeletal animation-42.zip";
    test_support::write_archive(
        download, archive_kind::zip,
        {{"Jane Doe_101_assignsubmission_file/project.zip", read_file(jane_zip)},
         {"Ivan Petrov_102_assignsubmission_file_/stages.cpp", read_file(source / "student/stages.cpp")},
         {"Ivan Petrov_102_assignsubmission_file_/skinning.vert",
          read_file(source / "shaders/skinning.vert")},
         {"Eve Mallory_103_assignsubmission_file/evil.zip", read_file(evil_zip)}});
    const fs::path moodle_out = dir.path / "moodle-out";
    const auto moodle =
        test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --no-html --max-grade 10 --class " +
                                  quoted(download.string()) + " --out " + quoted(moodle_out.string()));
    EXPECT_EQ(moodle.exit_code, 1) << moodle.output;
    const std::string csv = read_file(moodle_out / "class.csv");
    EXPECT_NE(csv.find("\"Jane Doe_101\",\"Jane Doe\",\"101\",,100,100,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\"Ivan Petrov_102\",\"Ivan Petrov\",\"102\",,0,100,0,"), std::string::npos) << csv;
    EXPECT_NE(
        csv.find("\"Eve Mallory_103\",\"Eve Mallory\",\"103\",,0,100,,,,,,,error,\"Submission: evil.zip: "
                 "../../../stolen.cpp: goes up out of the archive's folder (..)\""),
        std::string::npos)
        << csv;
    for (const auto& e : fs::recursive_directory_iterator(dir.path))
        EXPECT_NE(e.path().filename(), "stolen.cpp") << e.path();
    const std::string worksheet = read_file(moodle_out / "moodle-grades.csv");
    EXPECT_EQ(worksheet.substr(0, worksheet.find('\n')),
              "Identifier,Full name,Grade,Maximum grade,Last modified (grade),Feedback comments");
    EXPECT_NE(worksheet.find("\"Participant 101\",\"Jane Doe\",10,10,\""), std::string::npos) << worksheet;
    EXPECT_NE(worksheet.find("\"Participant 102\",\"Ivan Petrov\",0,10,\""), std::string::npos) << worksheet;
    EXPECT_NE(worksheet.find("First to fix: Stage 1. Static pose: not implemented yet"), std::string::npos)
        << worksheet;
    EXPECT_FALSE(fs::exists(moodle_out / "canvas-grades.csv"));
    const auto jane = nlohmann::json::parse(read_file(moodle_out / "Jane Doe_101/report.json"));
    EXPECT_EQ(jane["points"], 100);

    // Canvas: flat files; John's shader came late and his stages.cpp was uploaded twice.
    const fs::path canvas = dir.path / "canvas";
    fs::create_directories(canvas);
    std::ofstream(canvas / "doejohn_LATE_2001_9001_stages-1.cpp") << stages;
    std::ofstream(canvas / "doejohn_LATE_2001_9002_skinning.vert") << shader;
    std::ofstream(canvas / "anon_k3x9_9003_stages.cpp") << "// nothing else handed in\n";
    const fs::path canvas_out = dir.path / "canvas-out";
    const auto c =
        test_support::run_program(quoted(GRADE_PROGRAM) +
                                  " --no-hidden --no-html --assignment \"Practice 10 (4321)\""
                                  " --class " +
                                  quoted(canvas.string()) + " --out " + quoted(canvas_out.string()));
    EXPECT_EQ(c.exit_code, 1) << c.output;
    EXPECT_NE(read_file(canvas_out / "class.csv").find("\"doejohn_2001\",\"doejohn\",\"2001\",late,100,100,"),
              std::string::npos)
        << read_file(canvas_out / "class.csv");
    EXPECT_EQ(read_file(canvas_out / "canvas-grades.csv"),
              "Student,ID,SIS User ID,SIS Login ID,Section,\"Practice 10 (4321)\"\n"
              "Points Possible,,,,,100\n"
              "\"doejohn\",2001,,,,100\n");
    const auto all = nlohmann::json::parse(read_file(canvas_out / "class.json"));
    ASSERT_EQ(all["students"].size(), 2u);
    EXPECT_EQ(all["students"][0]["student"], "anon_k3x9");
    EXPECT_EQ(all["students"][0]["status"], "error");
    EXPECT_EQ(all["students"][1]["platform"], "canvas");
    EXPECT_EQ(all["students"][1]["late"], true);
}

// Names in every script, as a Russian class's platforms hand them out: Moodle's and Canvas's
// downloads mark them as UTF-8 (Cyrillic, accented, CJK, emoji names here), a class folder zipped by
// Windows' compressed folder holds CP866 without the mark, and so does one student's own zip. They
// come out the same in class.csv, class.json, the gradebook imports and the pages, run in the C
// locale and in C.UTF-8. One student's entry of the download is damaged and another's own archive
// is no archive: each gets an error row with the reason, and everyone else is graded.
TEST(ClassGrading, NamesInAnyScriptAndEncodingComeOutTheSameInEveryLocale) {
    const fs::path source = SKINNING_SOURCE_DIR;
    const test_support::temp_folder dir("skinning-class-names");
    // The skeleton's files: cheap to grade (stage 1 says it is not implemented yet).
    const std::string stages = read_file(source / "student/stages.cpp"),
                      shader = read_file(source / "shaders/skinning.vert");
    auto grade = [&](const char* locale, const fs::path& input, const fs::path& out,
                     const std::string& options) {
        return test_support::run_program("LC_ALL=" + std::string(locale) + " " + quoted(GRADE_PROGRAM) +
                                         " --no-hidden " + options + " --class " + quoted(input.string()) +
                                         " --out " + quoted(out.string()));
    };
    // Run again in the other locale into the same folder: the same files are found under the same
    // names (the reports of all who were graded are kept, as graded before), and the tables come out
    // byte for byte the same.
    auto same_in_utf8_locale = [&](const fs::path& input, const fs::path& out, const std::string& options,
                                   const std::string& kept) {
        const std::string csv = read_file(out / "class.csv"), json = read_file(out / "class.json");
        const auto again = grade("C.UTF-8", input, out, options);
        EXPECT_EQ(again.exit_code, 1) << again.output;
        EXPECT_NE(again.output.find(kept + " graded before"), std::string::npos) << again.output;
        EXPECT_EQ(read_file(out / "class.csv"), csv);
        EXPECT_EQ(read_file(out / "class.json"), json);
    };
    const std::string not_yet =
        ",0,100,0,0,0,0,0,0,failed,\"Stage 1. Static pose: not implemented yet\",\"\"\n";

    // Moodle: Olga zipped her project with Windows (CP866, no mark); Petr's stages.cpp is damaged
    // in the download (its checksum is wrong); Anna's own zip is cut short.
    const std::string olga_zip =
        test_support::zip_bytes({{"\x8E\xAB\xEC\xA3\xA0\\stages.cpp", stages, false},
                                 {"\x8E\xAB\xEC\xA3\xA0\\skinning.vert", shader, false}});
    const fs::path moodle_zip = dir.path / "ПР10-Скелетная анимация-42.zip";
    test_support::write_zip(moodle_zip,
                            {{"Иванов Иван_12345_assignsubmission_file_/stages.cpp", stages},
                             {"Иванов Иван_12345_assignsubmission_file_/skinning.vert", shader},
                             {"José Núñez_12346_assignsubmission_file/stages.cpp", stages},
                             {"José Núñez_12346_assignsubmission_file/skinning.vert", shader},
                             {"王小明_12347_assignsubmission_file/stages.cpp", stages},
                             {"王小明_12347_assignsubmission_file/skinning.vert", shader},
                             {"Émilie 😀_12348_assignsubmission_file/stages.cpp", stages},
                             {"Émilie 😀_12348_assignsubmission_file/skinning.vert", shader},
                             {"Пётр Сидоров_12349_assignsubmission_file/stages.cpp", stages, true, true},
                             {"Пётр Сидоров_12349_assignsubmission_file/skinning.vert", shader},
                             {"Anna Broken_12350_assignsubmission_file/project.zip", olga_zip.substr(0, 100)},
                             {"Ольга Ким_12351_assignsubmission_file/работа.zip", olga_zip}});
    const fs::path moodle_out = dir.path / "moodle-out";
    const auto moodle = grade("C", moodle_zip, moodle_out, "");
    EXPECT_EQ(moodle.exit_code, 1) << moodle.output;
    const std::string csv = read_file(moodle_out / "class.csv");
    for (const char* row :
         {"\"Иванов Иван_12345\",\"Иванов Иван\",\"12345\",",
          "\"José Núñez_12346\",\"José Núñez\",\"12346\",", "\"王小明_12347\",\"王小明\",\"12347\",",
          "\"Émilie 😀_12348\",\"Émilie 😀\",\"12348\",", "\"Ольга Ким_12351\",\"Ольга Ким\",\"12351\","})
        EXPECT_NE(csv.find(row + not_yet), std::string::npos) << row << "\n" << csv;
    EXPECT_NE(
        csv.find(
            "\"Пётр Сидоров_12349\",\"Пётр Сидоров\",\"12349\",,0,100,,,,,,,error,\"Submission: the class's "
            "download: Пётр Сидоров_12349_assignsubmission_file/stages.cpp: damaged or encrypted (ZIP bad "
            "CRC"),
        std::string::npos)
        << csv;
    EXPECT_NE(
        csv.find(
            "\"Anna Broken_12350\",\"Anna Broken\",\"12350\",,0,100,,,,,,,error,\"Submission: project.zip: "),
        std::string::npos)
        << csv;
    EXPECT_TRUE(fs::exists(moodle_out / "Ольга Ким_12351/submission/работа/Ольга/stages.cpp"))
        << "Olga's CP866 names, decoded";
    const auto all = nlohmann::json::parse(read_file(moodle_out / "class.json"));
    std::vector<std::string> names;
    for (const auto& row : all["students"]) names.push_back(row["name"]);
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"Anna Broken", "José Núñez", "Émilie 😀", "Иванов Иван",
                                               "Ольга Ким", "Пётр Сидоров", "王小明"}));
    const std::string worksheet = read_file(moodle_out / "moodle-grades.csv");
    for (const char* row :
         {"\"Participant 12345\",\"Иванов Иван\",0,100,\"", "\"Participant 12346\",\"José Núñez\",0,100,\"",
          "\"Participant 12347\",\"王小明\",0,100,\"", "\"Participant 12348\",\"Émilie 😀\",0,100,\"",
          "\"Participant 12349\",\"Пётр Сидоров\",0,100,\""})
        EXPECT_NE(worksheet.find(row), std::string::npos) << row << "\n" << worksheet;
    // The class page: each name as it is, linked to the student's folder of reports (key), whose page names
    // the submission's folder in the download.
    const std::string index = read_file(moodle_out / "index.html");
    for (const std::string key :
         {"Иванов Иван_12345", "José Núñez_12346", "王小明_12347", "Émilie 😀_12348"}) {
        std::string link;
        for (const unsigned char c : key) {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            link += std::isalnum(c) || c == '_' ? std::string(1, static_cast<char>(c)) : std::string(hex);
        }
        const std::string name = key.substr(0, key.rfind('_')); // the page shows the id apart
        EXPECT_NE(index.find("<a href=\"" + link + "/report.html\">" + name + "</a>"), std::string::npos)
            << key << "\n"
            << index;
        EXPECT_TRUE(fs::exists(moodle_out / key / "report.html")) << key;
    }
    EXPECT_NE(read_file(moodle_out / "Иванов Иван_12345/report.html")
                  .find("Иванов Иван_12345_assignsubmission_file_"),
              std::string::npos);
    same_in_utf8_locale(moodle_zip, moodle_out, "", "5 of 7");

    // Canvas: flat files, sortable names in lower case without punctuation.
    const fs::path canvas_zip = dir.path / "submissions.zip";
    test_support::write_zip(canvas_zip, {{"ивановиван_2001_9001_stages.cpp", stages},
                                         {"ивановиван_2001_9002_skinning.vert", shader},
                                         {"núñezjosé_2002_9003_stages.cpp", stages},
                                         {"núñezjosé_2002_9004_skinning.vert", shader},
                                         {"王小明_2003_9005_stages.cpp", stages},
                                         {"王小明_2003_9006_skinning.vert", shader}});
    const fs::path canvas_out = dir.path / "canvas-out";
    const auto canvas = grade("C", canvas_zip, canvas_out, "--no-html --assignment \"Практика 10 (4321)\"");
    EXPECT_EQ(canvas.exit_code, 1) << canvas.output;
    const std::string canvas_csv = read_file(canvas_out / "class.csv");
    for (const char* row :
         {"\"ивановиван_2001\",\"ивановиван\",\"2001\",", "\"núñezjosé_2002\",\"núñezjosé\",\"2002\",",
          "\"王小明_2003\",\"王小明\",\"2003\","})
        EXPECT_NE(canvas_csv.find(row + not_yet), std::string::npos) << row << "\n" << canvas_csv;
    EXPECT_EQ(read_file(canvas_out / "canvas-grades.csv"),
              "Student,ID,SIS User ID,SIS Login ID,Section,\"Практика 10 (4321)\"\n"
              "Points Possible,,,,,100\n"
              "\"núñezjosé\",2002,,,,0\n"
              "\"ивановиван\",2001,,,,0\n"
              "\"王小明\",2003,,,,0\n");
    same_in_utf8_locale(canvas_zip, canvas_out, "--no-html", "3 of 3");

    // A class folder zipped by Windows on a Russian system: a folder per student, CP866 names.
    const fs::path windows_zip = dir.path / "group.zip";
    test_support::write_zip(
        windows_zip, {{"\x8F\xA5\xE2\xE0\xAE\xA2 \x8F\xF1\xE2\xE0\\stages.cpp", stages, false},
                      {"\x8F\xA5\xE2\xE0\xAE\xA2 \x8F\xF1\xE2\xE0\\skinning.vert", shader, false},
                      {"\x91\xA8\xA4\xAE\xE0\xAE\xA2\xA0 \x80\xAD\xAD\xA0\\stages.cpp", stages, false},
                      {"\x91\xA8\xA4\xAE\xE0\xAE\xA2\xA0 \x80\xAD\xAD\xA0\\skinning.vert", shader, false}});
    const fs::path windows_out = dir.path / "windows-out";
    const auto windows = grade("C", windows_zip, windows_out, "--no-html");
    EXPECT_EQ(windows.exit_code, 1) << windows.output;
    const std::string windows_csv = read_file(windows_out / "class.csv");
    for (const char* row :
         {"\"Петров Пётр\",\"Петров Пётр\",\"\",", "\"Сидорова Анна\",\"Сидорова Анна\",\"\","})
        EXPECT_NE(windows_csv.find(row + not_yet), std::string::npos) << row << "\n" << windows_csv;
    same_in_utf8_locale(windows_zip, windows_out, "--no-html", "2 of 2");
}

// Graded side by side (--jobs 2), a submission that loops for ever and one that forks without end
// change nothing of the others': every report is the same as when graded one at a time.
TEST(ClassGrading, InParallelHostileSubmissionsChangeNobodyElsesResult) {
    // Its 5-second limits end the hostile ones soon; a sanitizer build's correct gradings take
    // longer than that on a loaded machine. The plain build grades it.
    if (SANITIZED_BUILD) GTEST_SKIP() << "limits made for the plain build's speed";
    const fs::path source = SKINNING_SOURCE_DIR;
    const fs::path dir = fs::temp_directory_path() / ("skinning-class-jobs-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path class_dir = dir / "class";
    const std::string reference = read_file(source / "reference/stages.cpp");
    auto hand_in = [&](const std::string& student, const std::string& stages) {
        fs::create_directories(class_dir / student);
        std::ofstream(class_dir / student / "stages.cpp") << stages;
        fs::copy_file(source / "reference/skinning.vert", class_dir / student / "skinning.vert");
    };
    auto edited = [&](const std::string& from, const std::string& to) {
        std::string text = reference;
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "reference/stages.cpp changed: " << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return text;
    };
    hand_in("ann", reference);
    hand_in("endless", edited("    std::vector<bone_pose> result(bones.size());\n",
                              "    std::vector<bone_pose> result(bones.size());\n"
                              "    for (volatile int spin = 0;; spin = spin + 1) {\n    }\n"));
    hand_in("forks", "#include <unistd.h>\n" + edited("    const float whole = std::floor(time);\n",
                                                      "    for (;;) fork();\n"
                                                      "    const float whole = std::floor(time);\n"));
    hand_in("zoe", reference);
    std::ofstream(dir / "config.json") << R"({"stage_limits": {"cpu_seconds": 2}})";
    for (const char* jobs : {"1", "2"}) {
        const auto r = test_support::run_program(
            quoted(GRADE_PROGRAM) + " --no-hidden --no-html --jobs " + jobs + " --class " +
            quoted(class_dir.string()) + " --config " + quoted((dir / "config.json").string()) + " --out " +
            quoted((dir / ("out-" + std::string(jobs))).string()));
        EXPECT_EQ(r.exit_code, 1) << r.output;
        EXPECT_NE(r.output.find("[4/4, 2 not passed"), std::string::npos) << r.output;
    }
    for (const char* student : {"ann", "endless", "forks", "zoe"}) {
        const fs::path one = dir / "out-1" / student / "report.json",
                       two = dir / "out-2" / student / "report.json";
        EXPECT_EQ(read_file(one), read_file(two)) << student << " was graded otherwise beside the others";
    }
    for (const char* student : {"ann", "zoe"}) {
        const auto report = nlohmann::json::parse(read_file(dir / "out-2" / student / "report.json"));
        EXPECT_EQ(report["points"], 100) << student;
    }
    const auto endless = nlohmann::json::parse(read_file(dir / "out-2/endless/report.json"));
    EXPECT_EQ(endless["checks"][0]["verdict"], "fail"); // the student's loop: failed, not the grader's error
    EXPECT_EQ(read_file(dir / "out-1/class.csv"), read_file(dir / "out-2/class.csv"));
    if (!HasFailure()) fs::remove_all(dir);
}

// Killed halfway (SIGKILL, as a power cut would end it), a batch run again into the same folder
// keeps what was graded with the same grader, config and files, grades the rest, and ends with
// the reports a whole run gives; --force grades everything again.
TEST(ClassGrading, KilledHalfwayGoesOnWhereItWas) {
    const fs::path source = SKINNING_SOURCE_DIR;
    const fs::path dir = fs::temp_directory_path() / ("skinning-class-resume-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path class_dir = dir / "class", out = dir / "out";
    for (const char* student : {"a1", "a2", "a3", "a4"}) {
        fs::create_directories(class_dir / student);
        const bool done = std::string(student) < "a3";
        fs::copy_file(source / (done ? "reference/stages.cpp" : "student/stages.cpp"),
                      class_dir / student / "stages.cpp");
        fs::copy_file(source / (done ? "reference/skinning.vert" : "shaders/skinning.vert"),
                      class_dir / student / "skinning.vert");
    }
    const std::string command = quoted(GRADE_PROGRAM) + " --no-hidden --no-html --jobs 1 --class " +
                                quoted(class_dir.string()) + " --out " + quoted(out.string());
    // Started in the background; killed once the first submission's reports are complete.
    const auto started =
        test_support::run_program(command + " > " + quoted((dir / "first.log").string()) + " 2>&1 & echo $!");
    const pid_t pid = static_cast<pid_t>(std::stol(started.output));
    for (int k = 0; k < 600 && !fs::exists(out / "a1/.grading-key"); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    kill(pid, SIGKILL);
    for (int k = 0; k < 100 && ::kill(pid, 0) == 0; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_TRUE(fs::exists(out / "a1/report.json")) << read_file(dir / "first.log");
    EXPECT_FALSE(fs::exists(out / "class.csv")) << "killed after the end: nothing to resume\n"
                                                << read_file(dir / "first.log");

    const auto again = test_support::run_program(command);
    EXPECT_EQ(again.exit_code, 1) << again.output;
    EXPECT_NE(again.output.find("a1: 100/100 (graded before)"), std::string::npos) << again.output;
    EXPECT_NE(again.output.find("a4: 0/100\n"), std::string::npos) << again.output;
    EXPECT_NE(again.output.find("graded before with the same grader, config and files"), std::string::npos);

    const fs::path fresh = dir / "fresh";
    const auto whole =
        test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --no-html --class " +
                                  quoted(class_dir.string()) + " --out " + quoted(fresh.string()));
    EXPECT_EQ(read_file(out / "class.csv"), read_file(fresh / "class.csv"));
    EXPECT_EQ(read_file(out / "class.json"), read_file(fresh / "class.json"));
    for (const char* student : {"a1", "a2", "a3", "a4"})
        EXPECT_EQ(read_file(out / student / "report.json"), read_file(fresh / student / "report.json"))
            << student;

    // Another file, another grade: a1's stages.cpp changed is graded again; --force grades all.
    std::ofstream(class_dir / "a1/stages.cpp", std::ios::app) << "// changed\n";
    const auto changed = test_support::run_program(command);
    EXPECT_NE(changed.output.find("a1: 100/100\n"), std::string::npos) << changed.output;
    EXPECT_NE(changed.output.find("a2: 100/100 (graded before)"), std::string::npos) << changed.output;
    const auto forced = test_support::run_program(command + " --force");
    EXPECT_EQ(forced.output.find("(graded before)"), std::string::npos) << forced.output;
    if (!HasFailure()) fs::remove_all(dir);
}

} // namespace
