// The results files of the course platforms (report/gradescope_results, prairielearn_results,
// classroom_results), field by field as the platforms' specifications name them; the kit's test
// (tests/kit/test_ci_templates.sh) runs them end to end on a real grading.

#include "messages/language.hpp"
#include "report/classroom_results.hpp"
#include "report/gradescope_results.hpp"
#include "report/markdown_report.hpp"
#include "report/prairielearn_results.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using grader::check_result;
using grader::grade_report;
using grader::verdict;
using json = nlohmann::json;

grade_report sample() {
    grade_report r;
    r.checks.push_back({"stage1", "Stage 1. Static pose", 20, 20, verdict::pass, "", {}});
    r.checks.push_back({"stage2",
                        "Stage 2. Bone uniforms",
                        7.5,
                        15,
                        verdict::fail,
                        "bone 3 not uploaded",
                        {"expected 1", "got 0"},
                        {"seen this"}});
    r.checks.push_back({"images", "Images", 0, 10, verdict::error, "crashed: signal 11", {}});
    check_result hidden{"stage1",         "Stage 1. Static pose", 3, 10, verdict::fail,
                        "poses[2] wrong", {"secret detail"}};
    hidden.hidden = true;
    r.checks.push_back(hidden);
    r.hidden.graded = true;
    r.hidden.details = false;
    return r;
}

// A folder of this test's own, removed at the end.
struct scratch_folder {
    fs::path path = fs::temp_directory_path() / ("platform-results-" + std::to_string(getpid()));
    scratch_folder() { fs::create_directories(path / "images"); }
    ~scratch_folder() { fs::remove_all(path); }
};

void write(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
}

} // namespace

TEST(Gradescope, ScoreTestsAndVisibilityAsTheSpecificationNamesThem) {
    const grade_report r = sample();
    const json j = json::parse(grader::gradescope_results(r, 12.3));
    EXPECT_EQ(j["score"], 30.5);
    EXPECT_EQ(j["execution_time"], 13) << "whole seconds, rounded up";
    EXPECT_EQ(j["output_format"], "md");
    EXPECT_EQ(j["output"], grader::to_markdown(r));
    ASSERT_EQ(j["tests"].size(), 4u);
    const json& t = j["tests"][1];
    EXPECT_EQ(t["name"], "Stage 2. Bone uniforms");
    EXPECT_EQ(t["score"], 7.5);
    EXPECT_EQ(t["max_score"], 15);
    EXPECT_EQ(t["status"], "failed");
    EXPECT_EQ(t["visibility"], "visible");
    EXPECT_EQ(t["number"], "2");
    const std::string output = t["output"];
    EXPECT_NE(output.find("fail: bone 3 not uploaded"), std::string::npos) << output;
    EXPECT_NE(output.find("expected 1\ngot 0"), std::string::npos) << output;
    EXPECT_EQ(j["tests"][0]["status"], "passed");
    EXPECT_EQ(j["tests"][2]["status"], "failed") << "an error is a failed test";
    // The hidden check: shown when the grades are published, without the details kept back.
    EXPECT_EQ(j["tests"][3]["visibility"], "after_published");
    EXPECT_EQ(std::string(j["tests"][3]["output"]).find("secret detail"), std::string::npos);
    for (const json& test : j["tests"])
        for (const char* key : {"name", "score", "max_score", "status", "output", "visibility"})
            EXPECT_TRUE(test.contains(key)) << key;
}

TEST(Gradescope, AFailureIsAZeroWithTheReason) {
    const json j = json::parse(grader::gradescope_failure("work/skinning.vert: not found", 0.2));
    EXPECT_EQ(j["score"], 0);
    EXPECT_EQ(j["execution_time"], 1);
    EXPECT_NE(std::string(j["output"]).find("work/skinning.vert: not found"), std::string::npos);
    EXPECT_TRUE(j["tests"].empty());
}

// A bonus stage's points show in the message and its test, never in a score above 1.
TEST(PrairieLearn, ABonusAboveTheMaximumKeepsTheScoreAtOne) {
    scratch_folder dir;
    grade_report r;
    r.checks.push_back({"stage1", "Stage 1. Static pose", 100, 100, verdict::pass, "", {}});
    check_result bonus{"stage6", "Stage 6 (bonus). Dual quaternions", 10, 10, verdict::pass, "", {}};
    bonus.bonus = true;
    r.checks.push_back(bonus);
    const json j = json::parse(grader::prairielearn_results(r, dir.path));
    EXPECT_EQ(j["score"], 1);
    EXPECT_EQ(j["tests"][1]["points"], 10);
    EXPECT_NE(j["message"].get<std::string>().find("110 of 100 points"), std::string::npos) << j.dump(1);
}

TEST(PrairieLearn, AFractionTheTestsAndThePicturesAsDataUrls) {
    scratch_folder dir;
    grade_report r = sample();
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string(300, 'x');
    for (const char* name : {"r.png", "s.png", "d.png"}) write(dir.path / "images" / name, png);
    r.checks[2].frames.push_back({0.3f, "images/r.png", "images/s.png", "images/d.png", 0.5, false});
    const json j = json::parse(grader::prairielearn_results(r, dir.path));
    EXPECT_EQ(j["gradable"], true);
    EXPECT_NEAR(j["score"].get<double>(), 30.5 / 55, 1e-6) << "six decimals";
    ASSERT_EQ(j["tests"].size(), 4u);
    EXPECT_EQ(j["tests"][1]["points"], 7.5);
    EXPECT_EQ(j["tests"][1]["max_points"], 15);
    EXPECT_EQ(j["tests"][1]["message"], "fail: bone 3 not uploaded");
    const json& images = j["tests"][2]["images"];
    ASSERT_EQ(images.size(), 3u);
    EXPECT_EQ(images[0]["label"], "reference at t = 0.300");
    EXPECT_EQ(images[1]["label"], "your program at t = 0.300");
    EXPECT_EQ(images[0]["url"], "data:image/png;base64," + grader::base64(png));
    EXPECT_FALSE(j["tests"][0].contains("images")) << "only the images check has pictures";

    // Over the budget: the pictures that do not fit are left out, and the message says so.
    const json small = json::parse(grader::prairielearn_results(r, dir.path, 500));
    EXPECT_EQ(small["tests"][2]["images"].size(), 1u);
    EXPECT_NE(std::string(small["message"]).find("2 pictures left out"), std::string::npos)
        << small["message"];
}

TEST(PrairieLearn, Base64AsRfc4648) {
    EXPECT_EQ(grader::base64(""), "");
    EXPECT_EQ(grader::base64("f"), "Zg==");
    EXPECT_EQ(grader::base64("fo"), "Zm8=");
    EXPECT_EQ(grader::base64("foo"), "Zm9v");
    EXPECT_EQ(grader::base64("foobar"), "Zm9vYmFy");
    EXPECT_EQ(grader::base64(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(PrairieLearn, NotGradableWithTheReason) {
    const json j = json::parse(grader::prairielearn_not_gradable("skinning.vert: not found"));
    EXPECT_EQ(j["gradable"], false);
    EXPECT_FALSE(j.contains("score"));
    EXPECT_EQ(j["format_errors"], json::array({"skinning.vert: not found"}));
}

namespace {

// The runners of classroom_results: one a line, "<id> <result as one line of JSON>".
std::vector<std::pair<std::string, json>> classroom_runners(const std::string& text) {
    std::vector<std::pair<std::string, json>> runners;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const std::size_t space = line.find(' ');
        EXPECT_NE(space, std::string::npos) << line;
        if (space == std::string::npos) continue;
        runners.emplace_back(line.substr(0, space), json::parse(line.substr(space + 1)));
    }
    return runners;
}

// What classroom-resources/autograding-grading-reporter v1 (src/) says, in its own arithmetic:
// left-to-right sums of doubles over the runners in the order given.
struct reporter_totals {
    double table = 0;      // its log: each runner (tests passed / tests) * max_score
    double notice = 0;     // "Points X/Y", which Classroom records: every test's score, summed
    double table_max = 0;  // the table's maxima
    double notice_max = 0; // the notice's Y: the runners' max_score, those of 0 left out
};

reporter_totals reporter_would_say(const std::vector<std::pair<std::string, json>>& runners) {
    reporter_totals r;
    for (const auto& [id, result] : runners) {
        const double max = result.value("max_score", 0.0);
        int passed = 0;
        for (const json& t : result["tests"]) passed += t["status"] == "pass";
        r.table += static_cast<double>(passed) / static_cast<double>(result["tests"].size()) * max;
        r.table_max += max;
        if (max == 0) continue;
        r.notice_max += max;
        for (const json& t : result["tests"]) r.notice += t["score"].get<double>();
    }
    return r;
}

// The property that makes the log agree with the notice: in every runner, each test scores the
// runner's whole maximum when it passes and 0 otherwise, and it has one test, so that (passed /
// tests) * max_score is its score. Then both totals are the same sums of the same numbers; and
// they are the report's points and maximum.
void expect_log_agrees_with_notice(const grade_report& report) {
    SCOPED_TRACE(::testing::Message() << report.points() << "/" << report.max_points());
    const std::string text = grader::classroom_results(report);
    const auto runners = classroom_runners(text);
    ASSERT_FALSE(runners.empty());
    std::set<std::string> ids;
    for (const auto& [id, result] : runners) {
        EXPECT_TRUE(!id.empty() &&
                    std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isalnum(c); }))
            << id << ": the runners input takes letters and digits";
        EXPECT_TRUE(ids.insert(id).second) << id << " twice";
        EXPECT_EQ(result["version"], 1);
        ASSERT_EQ(result["tests"].size(), 1u) << id;
        const json& test = result["tests"][0];
        EXPECT_EQ(test["score"], test["status"] == "pass" ? result["max_score"] : json(0))
            << id << ": " << result;
    }
    const reporter_totals said = reporter_would_say(runners);
    EXPECT_EQ(said.table, said.notice) << "the log's total and Classroom's points";
    EXPECT_EQ(said.table_max, said.notice_max);
    EXPECT_NEAR(said.notice, report.points(), 0.006);
    // Bit for bit the maximum of one runner a check (the maxima to two decimals), for every student.
    double whole = 0; // a bonus stage's runner is worth what it earned
    for (const check_result& c : report.checks)
        whole += std::round((c.bonus ? c.points : c.max_points) * 100) / 100;
    EXPECT_EQ(said.notice_max, whole);
    double bonus = 0;
    for (const check_result& c : report.checks) bonus += c.bonus ? c.points : 0;
    EXPECT_NEAR(said.notice_max, report.max_points() + bonus, 0.006);
}

grade_report all_passed() {
    grade_report r;
    r.checks.push_back({"stage1", "Stage 1. Static pose", 20, 20, verdict::pass, "", {}});
    r.checks.push_back({"stage2", "Stage 2. Bone uniforms", 15, 15, verdict::pass, "", {}});
    r.checks.push_back({"stage3", "Stage 3. Skinning", 25, 25, verdict::pass, "", {}});
    r.checks.push_back({"stage4", "Stage 4. Interpolation", 20, 20, verdict::pass, "", {}});
    r.checks.push_back({"stage5", "Stage 5. Easing", 10, 10, verdict::pass, "", {}});
    r.checks.push_back({"images", "Images", 10, 10, verdict::pass, "", {}});
    return r;
}

// all_passed with the hidden checks of grader/config/hidden.json after the public ones.
grade_report with_hidden(grade_report r) {
    const std::size_t public_checks = r.checks.size();
    for (std::size_t i = 0; i < public_checks; ++i) {
        check_result h = r.checks[i];
        h.id += ".hidden";
        h.title += " (hidden)";
        h.max_points /= 2;
        h.points /= 2;
        h.hidden = true;
        r.checks.push_back(h);
    }
    r.hidden.graded = true;
    return r;
}

void set(check_result& c, double points, verdict v = verdict::fail) {
    c.points = points;
    c.outcome = v;
    c.diagnosis = "wrong";
}

} // namespace

TEST(Classroom, TheReportersFormatARunnerPerCheck) {
    const std::string text = grader::classroom_results(sample());
    const auto runners = classroom_runners(text);
    EXPECT_EQ(text.back(), '\n');
    std::vector<std::string> ids;
    for (const auto& [id, result] : runners) ids.push_back(id);
    EXPECT_EQ(ids, (std::vector<std::string>{"stage1", "stage2earned", "stage2lost", "images", "stage1earned",
                                             "stage1lost"}))
        << "a check with part of its points is two runners";
    const json& stage1 = runners[0].second;
    EXPECT_EQ(stage1["status"], "pass");
    EXPECT_EQ(stage1["max_score"], 20);
    EXPECT_EQ(stage1["tests"][0]["name"], "Stage 1. Static pose");
    EXPECT_EQ(stage1["tests"][0]["score"], 20);
    const json& earned = runners[1].second;
    EXPECT_EQ(earned["status"], "fail") << "the check's status: the reporter fails the job on it";
    EXPECT_EQ(earned["max_score"], 7.5);
    EXPECT_EQ(earned["tests"][0]["status"], "pass");
    EXPECT_EQ(earned["tests"][0]["score"], 7.5);
    EXPECT_EQ(earned["tests"][0]["name"], "Stage 2. Bone uniforms: 7.5 of 15 points earned");
    const json& lost = runners[2].second;
    EXPECT_EQ(lost["max_score"], 7.5);
    EXPECT_EQ(lost["tests"][0]["status"], "fail");
    EXPECT_EQ(lost["tests"][0]["score"], 0);
    EXPECT_EQ(lost["tests"][0]["name"], "Stage 2. Bone uniforms: 7.5 of 15 points lost");
    EXPECT_EQ(lost["tests"][0]["message"], "fail: bone 3 not uploaded");
    const json& images = runners[3].second;
    EXPECT_EQ(images["status"], "error");
    EXPECT_EQ(images["max_score"], 10);
    EXPECT_EQ(images["tests"][0]["status"], "error") << "the reporter prints the message of an error";
    EXPECT_EQ(images["tests"][0]["score"], 0);
    EXPECT_EQ(runners[4].second["tests"][0]["name"], "Stage 1. Static pose: 3 of 10 points earned");
    // The hidden checks' ids without their dots; an id given twice gets a number.
    grade_report twice = with_hidden(all_passed());
    twice.checks.push_back(twice.checks[0]);
    const auto twice_runners = classroom_runners(grader::classroom_results(twice));
    EXPECT_EQ(twice_runners[6].first, "stage1hidden");
    EXPECT_EQ(twice_runners.back().first, "stage12");

    const auto failure = classroom_runners(grader::classroom_failure("no stages.cpp", 100));
    ASSERT_EQ(failure.size(), 1u);
    EXPECT_EQ(failure[0].first, "grading");
    EXPECT_EQ(failure[0].second["status"], "error");
    EXPECT_EQ(failure[0].second["max_score"], 100) << "a maximum of 0 would make the reporter skip it";
    EXPECT_EQ(failure[0].second["tests"][0]["score"], 0);
    EXPECT_NE(std::string(failure[0].second["tests"][0]["message"]).find("no stages.cpp"), std::string::npos);
}

// The reporter's log (a line per runner, a table) and its notice, which Classroom records, give the
// same points: all passed, a stage failed, part of the points, hidden checks or not, zero points.
TEST(Classroom, TheReportersLogSaysThePointsClassroomRecords) {
    expect_log_agrees_with_notice(sample());
    expect_log_agrees_with_notice(all_passed());
    expect_log_agrees_with_notice(with_hidden(all_passed()));

    grade_report stage4 = with_hidden(all_passed());
    set(stage4.checks[3], 10);
    set(stage4.checks[9], 5);
    set(stage4.checks[5], 0);
    set(stage4.checks[11], 0);
    expect_log_agrees_with_notice(stage4);
    // Without the hidden checks (the student kit), with points no double holds exactly.
    grade_report public_only = all_passed();
    set(public_only.checks[3], 20.0 / 3);
    set(public_only.checks[5], 10.0 * 5 / 6, verdict::error);
    expect_log_agrees_with_notice(public_only);

    grade_report zero = with_hidden(all_passed());
    for (check_result& c : zero.checks) set(c, 0, verdict::not_implemented);
    expect_log_agrees_with_notice(zero);
    for (check_result& c : zero.checks) c.max_points = 0;
    expect_log_agrees_with_notice(zero);
}

// Stage 6, a bonus: Classroom records 100 + what it earned of 100 + what it earned, never a maximum
// that a student without the bonus misses, and its failure does not fail the job.
TEST(Classroom, ABonusStageAddsItsPointsAndFailsNobody) {
    for (const double earned : {10.0, 6.0, 0.0}) {
        grade_report r = all_passed();
        check_result bonus{"stage6", "Stage 6 (bonus). Dual quaternions",          earned,
                           10,       earned == 10 ? verdict::pass : verdict::fail, "",
                           {}};
        bonus.bonus = true;
        r.checks.push_back(bonus);
        expect_log_agrees_with_notice(r);
        const auto runners = classroom_runners(grader::classroom_results(r));
        ASSERT_EQ(runners.size(), 7u);
        EXPECT_EQ(runners.back().second["status"], "pass") << runners.back().second;
        EXPECT_EQ(runners.back().second["tests"][0]["status"], earned > 0 ? "pass" : "fail")
            << runners.back().second;
        const reporter_totals said = reporter_would_say(runners);
        EXPECT_EQ(said.notice, 100 + earned);
        EXPECT_EQ(said.notice_max, 100 + earned);
    }
}

// Every split of a check's points (in hundredths) beside an inexact split of another: the maximum
// the reporter sums is the same double as for everyone else, and its log still agrees with it.
TEST(Classroom, EveryPartOfAChecksPointsKeepsTheMaximumExact) {
    grade_report r = with_hidden(all_passed());
    set(r.checks[8], 4.17); // 4.17 of 12.5 here and 12.21 of 20 in stage 4 would add to 150.00000000000003
    set(r.checks[11], 1.67);
    for (int cents = 1; cents < 2000; ++cents) {
        set(r.checks[3], cents / 100.0);
        set(r.checks[9], (2000 - cents) / 200.0);
        expect_log_agrees_with_notice(r);
        if (::testing::Test::HasFailure()) break;
    }
}

TEST(PlatformResults, InRussianTheWordsChangeAndTheFieldsDoNot) {
    grader::set_report_language(grader::language::ru);
    const json gradescope = json::parse(grader::gradescope_results(sample(), 1));
    const auto classroom = classroom_runners(grader::classroom_results(sample()));
    grader::set_report_language(grader::language::en);
    EXPECT_EQ(gradescope["tests"][1]["status"], "failed");
    EXPECT_EQ(gradescope["tests"][3]["visibility"], "after_published");
    EXPECT_EQ(classroom[2].second["tests"][0]["status"], "fail");
    EXPECT_EQ(classroom[1].second["tests"][0]["name"], "Stage 2. Bone uniforms: получено баллов — 7.5 из 15");
    const std::string output = gradescope["tests"][1]["output"];
    EXPECT_EQ(output.find("fail:"), std::string::npos) << output;
}
