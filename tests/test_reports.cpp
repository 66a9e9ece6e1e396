// The report writers on one hand-made report that has every verdict and the text a student's program
// can put in a diagnosis: markup characters, a control character, a terminal escape, bytes that are
// not UTF-8, newlines. Each format must stay well-formed, say the same things, and be deterministic.

#include "core/report.hpp"
#include "messages/language.hpp"
#include "messages/translate.hpp"
#include "report/class_tables.hpp"
#include "report/console.hpp"
#include "report/display_text.hpp"
#include "report/html_report.hpp"
#include "report/json_report.hpp"
#include "report/junit_report.hpp"
#include "report/markdown_report.hpp"
#include "support/files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cwchar>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using grader::check_result;
using grader::grade_report;
using grader::verdict;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string fffd = "\xEF\xBF\xBD";

const std::string tricky_diagnosis = "bone_rotation[3] | is <wrong> & \"odd\" 'quoted' `code`\nsecond line";
const std::string long_diagnosis =
    "Поза 3: кость «forearm.L» повёрнута не туда, because the parent's transform was multiplied on the "
    "right instead of the left; every child of it inherits the error, so the whole arm is off by up to "
    "0.42 units at frame 17 and the hand ends up inside the torso Averyveryveryveryveryveryveryveryveryvery"
    "veryveryveryveryveryveryveryveryveryverylongunbreakableword and then some more words to wrap";

grade_report sample_report() {
    grade_report r;
    r.submission = "submissions/ivan <ivanov>";
    r.checks.push_back({"stage1", "Stage 1. Static pose", 20, 20, verdict::pass, "All six poses match", {}});
    r.checks.push_back(
        {"stage2",
         "Stage 2. Uniforms",
         12.5,
         20,
         verdict::fail,
         tricky_diagnosis,
         {"expected `w` = 1 ``` fence", "got \x01 and \xff bytes", "third", "fourth", "fifth"}});
    r.checks.push_back({"stage3",
                        "Stage 3. Skinning in the vertex shader",
                        0,
                        20,
                        verdict::not_implemented,
                        "the vertex shader still returns the input position",
                        {"expected (1, 2, 3)"}});
    r.checks.push_back({"stage4",
                        "Stage 4. Interpolation",
                        0,
                        20,
                        verdict::error,
                        "crashed: \x1b[2J signal 11 (segmentation fault)",
                        {"```` four backticks", "line\r\nwith crlf"}});
    r.checks.push_back({"stage5", "Stage 5. Easing", 9.5, 20, verdict::fail, long_diagnosis, {}});
    r.ignored_files = {"notes.txt", "helper|x.cpp"};
    r.protections = {"its own process group", "no bubblewrap (bubblewrap is not installed)"};
    return r;
}

std::string console_text(const grade_report& r, bool colour) {
    std::ostringstream out;
    grader::write_console(out, r, colour);
    return out.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// Terminal columns as the C library counts them, independently of the console writer's own table.
std::size_t columns(std::string_view s) {
    static const bool utf8_locale = std::setlocale(LC_CTYPE, "C.UTF-8") != nullptr;
    std::size_t n = 0;
    while (!s.empty()) {
        const grader::display::utf8_char c = grader::display::next_utf8(s);
        const int w = utf8_locale ? wcwidth(static_cast<wchar_t>(c.code)) : 1;
        n += w < 0 ? 1 : static_cast<std::size_t>(w);
        s.remove_prefix(c.length);
    }
    return n;
}

// ---------------------------------------------------------------------------------------------
// The result types

TEST(GradeReport, SumsPointsAndPassesOnlyWhenEveryCheckPasses) {
    const grade_report r = sample_report();
    EXPECT_DOUBLE_EQ(r.points(), 42.0);
    EXPECT_DOUBLE_EQ(r.max_points(), 100.0);
    EXPECT_FALSE(r.all_passed());

    grade_report good;
    good.checks.push_back({"stage1", "Stage 1. Static pose", 20, 20, verdict::pass, "", {}});
    EXPECT_TRUE(good.all_passed());
    EXPECT_FALSE(grade_report{}.all_passed()) << "nothing graded is not a pass";
}

TEST(GradeReport, VerdictWords) {
    EXPECT_STREQ(grader::to_string(verdict::pass), "pass");
    EXPECT_STREQ(grader::to_string(verdict::fail), "fail");
    EXPECT_STREQ(grader::to_string(verdict::not_implemented), "not implemented");
    EXPECT_STREQ(grader::to_string(verdict::error), "error");
}

// ---------------------------------------------------------------------------------------------
// Display text

TEST(DisplayText, ReplacesEachMaximalIllFormedSubpart) {
    using grader::display::valid_utf8;
    EXPECT_EQ(valid_utf8("Привет €𝄞 ok"), "Привет €𝄞 ok");
    EXPECT_EQ(valid_utf8("a\xff"
                         "b"),
              "a" + fffd + "b");
    EXPECT_EQ(valid_utf8("\xC0\x80"), fffd + fffd) << "overlong NUL";
    EXPECT_EQ(valid_utf8("\xED\xA0\x80"), fffd + fffd + fffd) << "a surrogate";
    EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd) << "past U+10FFFF";
    EXPECT_EQ(valid_utf8("\xE2\x82"
                         "A"),
              fffd + "A")
        << "cut short: one replacement, the A survives";
    EXPECT_EQ(valid_utf8("\xF0\x9F\x98"), fffd);
    EXPECT_EQ(valid_utf8(std::string("a\0b", 3)), std::string("a\0b", 3)) << "NUL is valid UTF-8";
}

TEST(DisplayText, PrintableTextRemovesControlsAndNormalisesLineEnds) {
    using grader::display::printable_text;
    EXPECT_EQ(printable_text("a\x01"
                             "b\x1b[2Jc"),
              "a" + fffd + "b" + fffd + "[2Jc");
    EXPECT_EQ(printable_text("one\r\ntwo\rthree\tfour\n"), "one\ntwo\nthree\tfour\n");
    EXPECT_EQ(printable_text("\xC2\x9B"
                             "31m"),
              fffd + "31m")
        << "C1 CSI";
    EXPECT_EQ(printable_text("\xEF\xBF\xBE"), fffd) << "U+FFFE is not an XML character";
    EXPECT_EQ(printable_text("\xE2\x80\xAE"
                             "evil"),
              fffd + "evil")
        << "right-to-left override";
    EXPECT_EQ(grader::display::one_line("  a \n\t b\r\n"), "a b");
}

TEST(DisplayText, FormatsPoints) {
    using grader::display::format_points;
    EXPECT_EQ(format_points(20), "20");
    EXPECT_EQ(format_points(12.5), "12.5");
    EXPECT_EQ(format_points(100.0 / 3), "33.33");
    EXPECT_EQ(format_points(0.1 + 0.2), "0.3");
    EXPECT_EQ(format_points(-0.0001), "0");
    EXPECT_EQ(format_points(-2.5), "-2.5");
    EXPECT_EQ(format_points(1e300).size(), 301u);
    EXPECT_EQ(grader::display::format_score(12.5, 20), "12.5/20");
}

// ---------------------------------------------------------------------------------------------
// JSON

TEST(JsonReport, ParsesBackWithTheDocumentedFieldsInOrder) {
    grade_report r = sample_report();
    r.checks[0].notes = {"composition: as on the slides"};
    const std::string text = grader::to_json(r);
    const auto j = nlohmann::ordered_json::parse(text);

    std::vector<std::string> keys;
    for (const auto& [key, value] : j.items()) keys.push_back(key);
    EXPECT_THAT(keys, ElementsAre("schema", "submission", "mode", "model", "points", "max_points", "passed",
                                  "checks", "hidden", "ignored_files", "protections"));
    EXPECT_EQ(j["mode"], "reference");
    EXPECT_TRUE(j["hidden"].is_null());
    EXPECT_EQ(j["schema"], "skinning-grader-report/1");
    EXPECT_EQ(j["submission"], "submissions/ivan <ivanov>");
    EXPECT_TRUE(j["points"].is_number_integer());
    EXPECT_EQ(j["points"], 42);
    EXPECT_EQ(j["max_points"], 100);
    EXPECT_EQ(j["passed"], false);
    EXPECT_EQ(j["ignored_files"], nlohmann::json::array({"notes.txt", "helper|x.cpp"}));
    EXPECT_EQ(j["protections"], nlohmann::json::array({"its own process group",
                                                       "no bubblewrap (bubblewrap is not installed)"}));

    ASSERT_EQ(j["checks"].size(), 5u);
    const auto& c = j["checks"][1];
    std::vector<std::string> check_keys;
    for (const auto& [key, value] : c.items()) check_keys.push_back(key);
    EXPECT_THAT(check_keys,
                ElementsAre("id", "title", "points", "max_points", "verdict", "error_cause", "diagnosis",
                            "details", "notes", "visibility", "bonus", "worst", "frames", "strip", "curve"));
    EXPECT_EQ(c["visibility"], "public");
    EXPECT_EQ(c["bonus"], false);
    EXPECT_EQ(c["id"], "stage2");
    EXPECT_EQ(c["title"], "Stage 2. Uniforms");
    EXPECT_TRUE(c["points"].is_number_float());
    EXPECT_EQ(c["points"], 12.5);
    EXPECT_TRUE(c["max_points"].is_number_integer());
    EXPECT_EQ(c["verdict"], "fail");
    EXPECT_EQ(c["diagnosis"], tricky_diagnosis) << "JSON keeps the text as it is";
    EXPECT_EQ(c["details"][1], "got \x01 and " + fffd + " bytes") << "only the bad byte is replaced";
    EXPECT_EQ(j["checks"][2]["verdict"], "not implemented");
    EXPECT_EQ(j["checks"][3]["verdict"], "error");
    EXPECT_EQ(j["checks"][3]["error_cause"], "grader") << "an error whose cause nobody recorded";
    EXPECT_TRUE(c["error_cause"].is_null()) << "only an error has a cause";
    EXPECT_EQ(j["checks"][0]["details"], nlohmann::json::array());
    EXPECT_EQ(j["checks"][0]["notes"], nlohmann::json::array({"composition: as on the slides"}));
    EXPECT_EQ(c["notes"], nlohmann::json::array());
}

// An error says whose fault it was, and a class run that keeps an earlier report reads it back.
TEST(JsonReport, AnErrorKeepsItsCauseThroughAReadBack) {
    grade_report r = sample_report();
    r.checks[3].cause = grader::error_cause::machine;
    const auto j = nlohmann::json::parse(grader::to_json(r));
    EXPECT_EQ(j["checks"][3]["error_cause"], "machine");
    const grade_report back = grader::from_json(grader::to_json(r));
    ASSERT_EQ(back.checks.size(), r.checks.size());
    EXPECT_EQ(back.checks[3].cause, grader::error_cause::machine);
    EXPECT_EQ(back.checks[1].cause, grader::error_cause::none);
}

// A note is information for every verdict: a pass shows it too, in each report for people.
TEST(Reports, ShowTheNotesOfAPassingCheck) {
    grade_report r = sample_report();
    r.checks[0].notes = {"composition: as on the slides"};
    std::ostringstream console;
    grader::write_console(console, r, false);
    EXPECT_NE(console.str().find("note: composition: as on the slides"), std::string::npos) << console.str();
    const std::string md = grader::to_markdown(r);
    EXPECT_NE(md.find("- Stage 1. Static pose: composition: as on the slides"), std::string::npos) << md;
}

TEST(JsonReport, PrintsWholeNumbersAsIntegersWithTwoSpaceIndent) {
    const std::string text = grader::to_json(sample_report());
    EXPECT_THAT(text, HasSubstr("\n  \"points\": 42,\n"));
    EXPECT_THAT(text, HasSubstr("\n      \"points\": 12.5,\n"));
    EXPECT_THAT(text, HasSubstr("\n      \"max_points\": 20,\n"));
    EXPECT_THAT(text, Not(HasSubstr("20.0")));
    EXPECT_THAT(text, HasSubstr("\\u0001")) << "control characters escaped, not raw";
    EXPECT_EQ(text.find('\x01'), std::string::npos);
    EXPECT_EQ(text.back(), '\n');
}

TEST(JsonReport, RoundsFloatingPointNoiseAndWritesNullForNonFinite) {
    grade_report r;
    r.checks.push_back({"a", "A", 0.1 + 0.2, 7.000000000000001, verdict::fail, "", {}});
    r.checks.push_back({"b", "B", std::numeric_limits<double>::quiet_NaN(), -0.0, verdict::error, "", {}});
    const auto j = nlohmann::json::parse(grader::to_json(r));
    EXPECT_EQ(j["checks"][0]["points"], 0.3);
    EXPECT_TRUE(j["checks"][0]["max_points"].is_number_integer());
    EXPECT_EQ(j["checks"][0]["max_points"], 7);
    EXPECT_TRUE(j["checks"][1]["points"].is_null());
    EXPECT_EQ(grader::to_json(r).find("-0"), std::string::npos);
    EXPECT_TRUE(j["points"].is_null()) << "a sum with a NaN in it";
}

TEST(JsonReport, EmptyReportHasEmptyArraysAndDoesNotPass) {
    const auto j = nlohmann::json::parse(grader::to_json(grade_report{}));
    EXPECT_EQ(j["checks"], nlohmann::json::array());
    EXPECT_EQ(j["ignored_files"], nlohmann::json::array());
    EXPECT_EQ(j["points"], 0);
    EXPECT_EQ(j["passed"], false);
}

// ---------------------------------------------------------------------------------------------
// JUnit XML

struct command_result {
    int status = -1;
    std::string output;
};

command_result run(const std::string& command) {
    command_result r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.output.append(buffer, n);
    r.status = pclose(pipe);
    return r;
}

bool have_xmllint() {
    return run("command -v xmllint").status == 0;
}

// In a folder of this test's own, removed when it ends.
std::string write_temp(const std::string& name, const std::string& text) {
    static const test_support::temp_folder dir("skinning-reports");
    const std::string path = (dir.path / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// The value of an XPath expression, without the newline xmllint puts after it.
std::string xpath(const std::string& file, const std::string& expression) {
    std::string value = run("xmllint --xpath '" + expression + "' " + file).output;
    if (!value.empty() && value.back() == '\n') value.pop_back();
    return value;
}

TEST(JunitReport, IsWellFormedAndCountsFailuresAndErrors) {
    if (!have_xmllint()) GTEST_SKIP() << "xmllint not installed (Debian: libxml2-utils)";
    const std::string file = write_temp("skinning_report.xml", grader::to_junit_xml(sample_report()));
    const command_result lint = run("xmllint --noout " + file);
    EXPECT_EQ(lint.status, 0) << lint.output;

    EXPECT_EQ(xpath(file, "count(/testsuite/testcase)"), "5");
    EXPECT_EQ(xpath(file, "string(/testsuite/@name)"), "skinning-grader");
    EXPECT_EQ(xpath(file, "string(/testsuite/@tests)"), "5");
    EXPECT_EQ(xpath(file, "string(/testsuite/@failures)"), "3");
    EXPECT_EQ(xpath(file, "string(/testsuite/@errors)"), "1");
    EXPECT_EQ(xpath(file, "count(//failure)"), "3");
    EXPECT_EQ(xpath(file, "count(//error)"), "1");
    EXPECT_EQ(xpath(file, "count(/testsuite/testcase[1]/*)"), "0") << "a pass has no child";
    EXPECT_EQ(xpath(file, "string(/testsuite/testcase[2]/@name)"), "stage2: Stage 2. Uniforms");
    EXPECT_EQ(xpath(file, "string(/testsuite/testcase[2]/@classname)"), "grader");
    EXPECT_EQ(xpath(file, "string(/testsuite/testcase[2]/failure/@message)"),
              "bone_rotation[3] | is <wrong> & \"odd\" 'quoted' `code` second line");
    EXPECT_EQ(xpath(file, "string(/testsuite/testcase[3]/failure/@type)"), "not implemented");
    EXPECT_EQ(xpath(file, "string(/testsuite/properties/property[@name=\"points\"]/@value)"), "42");
    EXPECT_EQ(xpath(file, "string(/testsuite/properties/property[@name=\"submission\"]/@value)"),
              "submissions/ivan <ivanov>");
    EXPECT_THAT(xpath(file, "string(/testsuite/testcase[2]/failure)"),
                HasSubstr("Points: 12.5/20\n" + tricky_diagnosis + "\nexpected `w` = 1 ``` fence\ngot " +
                          fffd + " and " + fffd + " bytes\nthird"));
    EXPECT_THAT(xpath(file, "string(/testsuite/testcase[4]/error)"), HasSubstr("line\nwith crlf"));
}

TEST(JunitReport, HasNoForbiddenBytesAndNoTimestamps) {
    const std::string xml = grader::to_junit_xml(sample_report());
    EXPECT_EQ(xml, grader::display::valid_utf8(xml));
    for (unsigned char c : xml) EXPECT_TRUE(c >= 0x20 || c == '\n') << "byte " << int(c);
    EXPECT_THAT(xml, Not(HasSubstr("timestamp")));
    EXPECT_THAT(xml, Not(HasSubstr("time=")));
    EXPECT_THAT(xml, HasSubstr("&lt;wrong&gt; &amp; &quot;odd&quot; &#39;quoted&#39;"));
}

TEST(JunitReport, EmptyReportIsWellFormed) {
    if (!have_xmllint()) GTEST_SKIP() << "xmllint not installed (Debian: libxml2-utils)";
    const std::string file = write_temp("skinning_empty.xml", grader::to_junit_xml(grade_report{}));
    EXPECT_EQ(run("xmllint --noout " + file).status, 0);
    EXPECT_EQ(xpath(file, "string(/testsuite/@tests)"), "0");
}

// ---------------------------------------------------------------------------------------------
// Markdown

// Cells of a table row, split at the pipes that are not escaped.
std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> result;
    std::string cell;
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size()) {
            cell += row.substr(i, 2);
            ++i;
        } else if (row[i] == '|') {
            result.push_back(cell);
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    result.push_back(cell);
    // "| a | b |" splits into "", " a ", " b ", "": drop the outer two
    return std::vector<std::string>(result.begin() + 1, result.end() - 1);
}

TEST(MarkdownReport, HasOneTableRowPerCheckWithEscapedPipes) {
    const std::string md = grader::to_markdown(sample_report());
    EXPECT_EQ(lines_of(md).front(), "## Skinning grader: 42/100");
    std::vector<std::string> rows;
    for (const std::string& line : lines_of(md))
        if (line.starts_with("|")) rows.push_back(line);
    ASSERT_EQ(rows.size(), 2u + 5u) << md;
    EXPECT_EQ(rows[0], "| Stage | Points | Verdict | Diagnosis |");
    for (const std::string& row : rows) EXPECT_EQ(cells(row).size(), 4u) << row;
    EXPECT_THAT(
        rows[3],
        HasSubstr("bone\\_rotation\\[3\\] \\| is \\<wrong\\> \\& \"odd\" 'quoted' \\`code\\` second line"));
    EXPECT_THAT(rows[3], HasSubstr("| 12.5/20 |"));
    EXPECT_THAT(md, HasSubstr("helper\\|x.cpp"));
}

TEST(MarkdownReport, EndsWithWhatConfinedTheStudentsCode) {
    const std::string md = grader::to_markdown(sample_report());
    const std::string end = "\n**Student code ran with:**\n- its own process group\n"
                            "- no bubblewrap (bubblewrap is not installed)\n";
    ASSERT_GE(md.size(), end.size());
    EXPECT_EQ(md.substr(md.size() - end.size()), end);
}

TEST(MarkdownReport, FailingChecksGetSectionsWithFencesLongerThanTheirBackticks) {
    const std::string md = grader::to_markdown(sample_report());
    EXPECT_THAT(md, Not(HasSubstr("### Stage 1.")));
    EXPECT_THAT(md, HasSubstr("### Stage 2. Uniforms: fail\n"));
    EXPECT_THAT(md, HasSubstr("### Stage 3. Skinning in the vertex shader: not implemented\n"));
    EXPECT_THAT(md, HasSubstr("### Stage 4. Interpolation: error\n"));
    EXPECT_THAT(md, HasSubstr("````text\nexpected `w` = 1 ``` fence\ngot " + fffd + " and " + fffd +
                              " bytes\nthird\nfourth\nfifth\n````\n"));
    EXPECT_THAT(md, HasSubstr("`````text\n```` four backticks\nline\nwith crlf\n`````\n"));
    EXPECT_THAT(md, HasSubstr("```text\nexpected (1, 2, 3)\n```\n"));
    EXPECT_EQ(md, grader::display::valid_utf8(md));
    for (unsigned char c : md) EXPECT_TRUE(c >= 0x20 || c == '\n') << "byte " << int(c);
}

// grade --model: the JSON, the Markdown and the console say which model the marks are for.
TEST(Reports, NameTheModelGradedOn) {
    grade_report r = sample_report();
    r.model = {"models/short_human", 55, 8, 10222};
    const auto j = nlohmann::ordered_json::parse(grader::to_json(r));
    EXPECT_EQ(j["model"],
              nlohmann::ordered_json::parse(
                  R"({"folder": "models/short_human", "bones": 55, "poses": 8, "vertices": 10222})"));
    EXPECT_THAT(grader::to_markdown(r),
                HasSubstr("\n**Model:** models/short\\_human (55 bones, 8 poses, 10222 vertices)\n"));
    EXPECT_EQ(lines_of(console_text(r, false)).front(),
              "Model: models/short_human (55 bones, 8 poses, 10222 vertices)");
    EXPECT_THAT(grader::to_junit_xml(r), HasSubstr("models/short_human (55 bones, 8 poses, 10222 vertices)"));
}

// ---------------------------------------------------------------------------------------------
// Console

TEST(ConsoleReport, PlainHasNoEscapesAndColouredHasThem) {
    const std::string plain = console_text(sample_report(), false);
    EXPECT_EQ(plain.find('\x1b'), std::string::npos) << "not even the student's";
    const std::string coloured = console_text(sample_report(), true);
    EXPECT_THAT(coloured, HasSubstr("\x1b[32mpass\x1b[0m"));
    EXPECT_THAT(coloured, HasSubstr("\x1b[31mfail\x1b[0m"));
    EXPECT_THAT(coloured, HasSubstr("\x1b[33mnot implemented\x1b[0m"));
    EXPECT_THAT(coloured, HasSubstr("\x1b[31merror\x1b[0m"));
    EXPECT_THAT(coloured, Not(HasSubstr("\x1b[2J")));
}

TEST(ConsoleReport, OneLinePerCheckThenDetailsThenTotal) {
    const std::string plain = console_text(sample_report(), false);
    const std::vector<std::string> lines = lines_of(plain);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back(), "Total: 42/100");
    EXPECT_EQ(lines[0],
              "Stage 1. Static pose                      20/20  pass             All six poses match");
    EXPECT_EQ(
        lines[1],
        "Stage 2. Uniforms                       12.5/20  fail             bone_rotation[3] | is <wrong> &");
    EXPECT_EQ(lines[2], std::string(66, ' ') + "\"odd\" 'quoted' `code` second line");
    EXPECT_THAT(plain, HasSubstr("\n    expected `w` = 1 ``` fence\n    got " + fffd + " and " + fffd +
                                 " bytes\n    third\n    \u2026 and 2 more\n"));
    EXPECT_THAT(plain, Not(HasSubstr("fourth")));
    EXPECT_THAT(plain, HasSubstr("\n    line with crlf\n"));
    EXPECT_THAT(plain, HasSubstr("Ignored files (not used for grading): notes.txt, helper|x.cpp\n"));
    for (const std::string& line : lines) {
        EXPECT_LE(columns(line), 100u) << line;
        EXPECT_FALSE(line.ends_with(" ")) << "trailing space: " << line;
    }
}

TEST(ConsoleReport, WrapsALongDiagnosisUnderItsColumnAndCutsIt) {
    const std::vector<std::string> lines = lines_of(console_text(sample_report(), false));
    const auto first = std::find_if(lines.begin(), lines.end(),
                                    [](const std::string& l) { return l.starts_with("Stage 5."); });
    ASSERT_NE(first, lines.end());
    const std::size_t column = first->find("Поза");
    ASSERT_NE(column, std::string::npos);
    ASSERT_LT(first + 2, lines.end() - 1);
    for (auto l = first + 1; l != first + 3; ++l) {
        EXPECT_EQ(l->find_first_not_of(' '), column) << *l;
    }
    EXPECT_TRUE((first + 2)->ends_with("\u2026")) << "three lines at most, the rest cut";
    EXPECT_EQ(*(first + 3), "Ignored files (not used for grading): notes.txt, helper|x.cpp");
}

TEST(ConsoleReport, CountsWideCharactersAsTwoColumns) {
    grade_report r;
    std::string wide;
    for (int i = 0; i < 30; ++i) wide += "骨骼动画🦴 ";
    r.checks.push_back({"stage1", "第一阶段。静态姿势 🦴", 0, 20, verdict::fail, wide, {wide}});
    const std::vector<std::string> lines = lines_of(console_text(r, false));
    ASSERT_EQ(lines.size(), 5u) << "three lines of diagnosis, one detail, the total";
    for (const std::string& line : lines) EXPECT_LE(columns(line), 100u) << line;
    EXPECT_GE(columns(lines[0]), 90u) << "filled, not cut early: " << lines[0];
    EXPECT_GE(columns(lines[3]), 90u) << "filled, not cut early: " << lines[3];
}

// ---------------------------------------------------------------------------------------------
// Any bytes at all

std::string random_bytes(std::mt19937& rng) {
    std::uniform_int_distribution<int> length(0, 80), byte(0, 255);
    std::string s(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : s) c = static_cast<char>(byte(rng));
    return s;
}

grade_report random_report() {
    std::mt19937 rng(20211110);
    grade_report r;
    r.submission = random_bytes(rng);
    for (int i = 0; i < 40; ++i) {
        check_result c{random_bytes(rng),           random_bytes(rng), 1.5, 2,
                       static_cast<verdict>(i % 4), random_bytes(rng), {}};
        for (int d = 0; d < 4; ++d) c.details.push_back(random_bytes(rng));
        r.checks.push_back(c);
    }
    r.ignored_files = {random_bytes(rng), random_bytes(rng)};
    return r;
}

TEST(Reports, RandomBytesKeepEveryFormatWellFormed) {
    const grade_report r = random_report();
    const auto j = nlohmann::json::parse(grader::to_json(r));
    EXPECT_EQ(j["checks"].size(), 40u);

    const std::string xml = grader::to_junit_xml(r);
    for (unsigned char c : xml) ASSERT_TRUE(c >= 0x20 || c == '\n' || c == '\t') << "byte " << int(c);
    if (have_xmllint()) {
        const std::string file = write_temp("skinning_random.xml", xml);
        const command_result lint = run("xmllint --noout " + file);
        EXPECT_EQ(lint.status, 0) << lint.output;
        EXPECT_EQ(xpath(file, "count(/testsuite/testcase)"), "40");
    }

    const std::string md = grader::to_markdown(r);
    EXPECT_EQ(md, grader::display::valid_utf8(md));
    std::size_t rows = 0;
    for (const std::string& line : lines_of(md))
        if (line.starts_with("|")) {
            ++rows;
            EXPECT_EQ(cells(line).size(), 4u) << line;
        }
    EXPECT_EQ(rows, 2u + 40u);

    const std::string plain = console_text(r, false);
    EXPECT_EQ(plain.find('\x1b'), std::string::npos);
    for (const std::string& line : lines_of(plain)) EXPECT_LE(columns(line), 100u) << line;
}

// ---------------------------------------------------------------------------------------------
// Determinism

TEST(Reports, SameReportGivesSameBytes) {
    const grade_report r = sample_report();
    EXPECT_EQ(grader::to_json(r), grader::to_json(sample_report()));
    EXPECT_EQ(grader::to_junit_xml(r), grader::to_junit_xml(sample_report()));
    EXPECT_EQ(grader::to_markdown(r), grader::to_markdown(sample_report()));
    EXPECT_EQ(console_text(r, true), console_text(sample_report(), true));
    EXPECT_EQ(console_text(r, false), console_text(sample_report(), false));
}

// Hidden checks: marked in report.json with what they asked; in the console and report.md after
// their own heading, and without their details when the config says so (report.json keeps them).
TEST(Reports, HiddenChecksAreMarkedAndTheirDetailsCanBeLeftOut) {
    grade_report r = sample_report();
    check_result hidden = r.checks[1];
    hidden.id += ".hidden";
    hidden.title += " (hidden)";
    hidden.hidden = true;
    hidden.details = {"secret detail: bone 7 at time 57.05"};
    r.checks.push_back(hidden);
    r.hidden.graded = true;
    r.hidden.seed = 7207;
    r.hidden.random_poses = 6;
    r.hidden.times = {0.15f, 57.05f};
    r.hidden.image_times = {0.7f};
    r.hidden.models = {"assets/short_human"};

    const auto j = nlohmann::json::parse(grader::to_json(r));
    EXPECT_EQ(j["checks"].back()["visibility"], "hidden");
    EXPECT_EQ(j["hidden"]["seed"], 7207);
    EXPECT_EQ(j["hidden"]["models"], nlohmann::json::array({"assets/short_human"}));

    std::ostringstream shown;
    grader::write_console(shown, r, false);
    EXPECT_NE(shown.str().find("Hidden checks (seed 7207, 6 random poses, 2 set times, 1 image time; also on "
                               "assets/short_human):"),
              std::string::npos)
        << shown.str();
    EXPECT_NE(shown.str().find("secret detail"), std::string::npos);
    EXPECT_NE(grader::to_markdown(r).find("secret detail"), std::string::npos);

    r.hidden.details = false;
    std::ostringstream without;
    grader::write_console(without, r, false);
    EXPECT_EQ(without.str().find("secret detail"), std::string::npos) << without.str();
    EXPECT_EQ(grader::to_markdown(r).find("secret detail"), std::string::npos);
    EXPECT_NE(grader::to_json(r).find("secret detail"), std::string::npos);
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The HTML report (tests/test_html_report opens it in a browser) and the class's tables

// Every check's words, with what a student can put in them, end up as text, never as markup.
TEST(HtmlReport, StudentPageEscapesEverythingAndHasASectionPerCheck) {
    for (const grade_report& r : {sample_report(), random_report()}) {
        const std::string page = grader::student_page(r, "../index.html");
        EXPECT_EQ(page, grader::display::valid_utf8(page));
        EXPECT_THAT(page, Not(HasSubstr("<wrong>")));
        EXPECT_THAT(page, Not(HasSubstr("<ivanov>")));
        for (unsigned char c : page) ASSERT_TRUE(c >= 0x20 || c == '\n' || c == '\t') << "byte " << int(c);
        std::size_t sections = 0;
        for (std::size_t at = 0; (at = page.find("<h2 id=\"check-", at)) != std::string::npos; ++at)
            ++sections;
        EXPECT_EQ(sections, r.checks.size());
        EXPECT_THAT(page, HasSubstr("<a href=\"../index.html\">"));
        if (have_xmllint()) {
            const std::string file = write_temp("skinning_page.html", page);
            const command_result lint = run("xmllint --html --noout " + file);
            EXPECT_EQ(lint.status, 0) << lint.output;
            EXPECT_EQ(lint.output, "") << lint.output;
        }
    }
    const std::string page = grader::student_page(sample_report());
    EXPECT_THAT(page, HasSubstr("is &lt;wrong&gt; &amp; &quot;odd&quot; &#39;quoted&#39;"));
    EXPECT_THAT(page, HasSubstr("submissions/ivan &lt;ivanov&gt;"));
    EXPECT_THAT(page, Not(HasSubstr("the class</a>"))) << "alone, no link to a class";
}

TEST(HtmlReport, FiguresOfTheChecksArePictures) {
    grade_report r = sample_report();
    r.checks[0].worst = {{"bone 3 (parent 1), worst in poses[2]", 0.5}, {"bone <4>", std::nan("")}};
    r.checks[1].frames = {{0.3f, "images/reference_t_0.300.png", "images/student_t_0.300.png",
                           "images/diff_t_0.300.png", 0.0123, false}};
    r.checks[1].strip = {{0, "images/strip_reference.png", "images/strip_student.png"},
                         {0.5f, "images/strip_reference.png", "images/strip_student.png"}};
    r.checks[4].curve = {{0, 0.5f, 1}, {0, 0.5f, 1}, {0, 0.7f, 1}};
    const std::string page = grader::student_page(r);
    EXPECT_THAT(page, HasSubstr("<td>bone 3 (parent 1), worst in poses[2]</td><td class=\"num\">0.5</td>"));
    EXPECT_THAT(page, HasSubstr("<td>bone &lt;4&gt;</td><td class=\"num\">not a number</td>"));
    EXPECT_THAT(page, HasSubstr("<img src=\"images/diff_t_0.300.png\""));
    EXPECT_THAT(page, HasSubstr("1.23 % of the pixels<br>differ: fails"));
    EXPECT_THAT(page, HasSubstr("data-frames=\"2\""));
    EXPECT_THAT(page, HasSubstr("<img src=\"easing.svg\""));

    const std::string svg = grader::easing_plot_svg(r.checks[4].curve);
    std::vector<std::string> curves;
    for (std::size_t at = 0; (at = svg.find("points=\"", at)) != std::string::npos; ++at)
        curves.push_back(svg.substr(at + 8, svg.find('"', at + 8) - at - 8));
    // The box is 290 wide from x = 50 and 290 high from y = 20: the reference's middle point is at
    // (195, 165), the student's 0.7 higher.
    EXPECT_THAT(curves,
                ElementsAre("50.0,310.0 195.0,165.0 340.0,20.0 ", "50.0,310.0 195.0,107.0 340.0,20.0 "));
    EXPECT_EQ(grader::easing_plot_svg({}), "");
}

grader::class_row row(std::string key, std::string name, std::string id, std::string platform, double points,
                      verdict v) {
    grade_report r;
    r.checks.push_back(
        {"stage1", "Stage 1. Static pose", points, 100, v, v == verdict::pass ? "" : "wrong", {}});
    return {std::move(key), std::move(name), std::move(id), std::move(platform), false, std::move(r)};
}

TEST(ClassTables, MoodleAndCanvasImportsHaveTheirColumnsAndScaledGrades) {
    const std::vector<grader::class_row> rows{
        row("Jane Doe_101", "Jane Doe", "101", "moodle", 87.5, verdict::fail),
        row("doejohn_2001", "doejohn", "2001", "canvas", 100, verdict::pass),
        row("anon_x1_", "", "anon_x1", "canvas", 50, verdict::fail),
        row("alice", "alice", "", "folder", 10, verdict::fail)};
    const grader::gradebook_settings settings{10, "Practice 10 (4321)", "Friday, 18 December 2026, 12:30 AM"};
    EXPECT_EQ(grader::moodle_worksheet(rows, settings),
              "Identifier,Full name,Grade,Maximum grade,Last modified (grade),Feedback comments\n"
              "\"Participant 101\",\"Jane Doe\",8.75,10,\"Friday, 18 December 2026, 12:30 AM\",\"87.5/100. "
              "Stage 1. "
              "Static pose: 87.5/100. First to fix: Stage 1. Static pose: wrong\"\n");
    EXPECT_EQ(grader::canvas_gradebook(rows, settings),
              "Student,ID,SIS User ID,SIS Login ID,Section,\"Practice 10 (4321)\"\n"
              "Points Possible,,,,,10\n"
              "\"doejohn\",2001,,,,10\n");
    // Without --max-grade, the grader's own points; a class without the platform's students, nothing.
    const grader::gradebook_settings own{0, "Skeletal animation", "now"};
    EXPECT_THAT(grader::moodle_worksheet(rows, own), HasSubstr("\"Jane Doe\",87.5,100,"));
    const std::vector<grader::class_row> plain{rows[3]};
    EXPECT_EQ(grader::moodle_worksheet(plain, own), "");
    EXPECT_EQ(grader::canvas_gradebook(plain, own), "");
}

TEST(ClassTables, TheIndexLinksEachStudentAndDrawsTheClass) {
    const std::vector<grader::class_row> rows{row("a b#c", "a b#c", "", "folder", 100, verdict::pass),
                                              row("<x>", "<x>", "", "archive", 0, verdict::fail)};
    const std::string page = grader::class_index_page(rows, {"stage1"});
    EXPECT_THAT(page, HasSubstr("<a href=\"a%20b%23c/report.html\">a b#c</a>"));
    EXPECT_THAT(page, HasSubstr("<a href=\"%3Cx%3E/report.html\">&lt;x&gt;</a>"));
    EXPECT_THAT(page, Not(HasSubstr("class=\"id\""))) << "no platform gave ids";
    EXPECT_THAT(page, HasSubstr("<span class=\"title\">Stage 1. <br>Static pose</span>"))
        << "the title, not the id";
    EXPECT_THAT(page, HasSubstr("<img src=\"histogram.svg\""));
    EXPECT_THAT(page, HasSubstr("2 submissions, 1 with every check passed"));
    EXPECT_THAT(grader::failure_shares_svg(rows, {"stage1"}), HasSubstr(">1 of 2 (50%)</text>"));
    const std::string histogram = grader::totals_histogram_svg(rows);
    EXPECT_THAT(histogram, HasSubstr("text-anchor=\"middle\">1</text>")); // a bar of one, twice
    const std::vector<grader::class_row> with_ids{
        row("Jane Doe_101", "Jane Doe", "101", "moodle", 5, verdict::fail)};
    EXPECT_THAT(grader::class_index_page(with_ids, {"stage1"}),
                HasSubstr(">Jane Doe</a> <span class=\"id\">101</span>"));
}

// A hidden check shares its stage's column (core/hidden_checks.cpp names it "<id>.hidden"): one
// heading, the stage's title, and both points in the student's cell, the hidden one framed.
TEST(ClassTables, TheIndexPutsAHiddenCheckInItsStagesColumn) {
    grader::class_row r = row("ann", "ann", "", "folder", 20, verdict::pass);
    check_result hidden{
        "stage1.hidden", "Stage 1. Static pose (hidden)", 2.5, 10, verdict::fail, "bone 3", {}};
    hidden.hidden = true;
    r.report.checks.push_back(hidden);
    const std::string page = grader::class_index_page({r}, {"stage1", "stage1.hidden"});
    EXPECT_THAT(page, HasSubstr("<th class=\"sortable check\" data-column=\"stage1\""));
    EXPECT_THAT(page, Not(HasSubstr("data-column=\"stage1.hidden\"")));
    EXPECT_THAT(page, HasSubstr("<span class=\"pt max\">100</span><span class=\"pt max hidden\">10</span>"));
    EXPECT_THAT(page, HasSubstr("<td class=\"check\" data-sort=\"22.5000\"><span class=\"pt pass\""));
    EXPECT_THAT(page,
                HasSubstr("<span class=\"pt fail hidden\" title=\"Stage 1. Static pose (hidden): 2.5/10, "
                          "fail\">2.5</span>"));
    EXPECT_THAT(page, HasSubstr("<tr class=\"diagnosis\"><td colspan=\"3\"><div title=\"Stage 1. Static pose "
                                "(hidden): bone 3\">"));
    // The failures' picture names the checks by their titles too.
    EXPECT_THAT(grader::failure_shares_svg({r}, {"stage1", "stage1.hidden"}),
                HasSubstr(">Stage 1. Static pose (hidden)</text>"));
}

// Moodle's feedback lists each check by its title, which for a hidden check already says so
// (combine_hidden): "(hidden)" once, in either language.
TEST(ClassTables, MoodleFeedbackSaysHiddenOnceForAHiddenCheck) {
    for (const grader::language language : {grader::language::en, grader::language::ru}) {
        grader::set_report_language(language);
        grader::class_row r = row("Jane Doe_101", "Jane Doe", "101", "moodle", 20, verdict::pass);
        r.report.checks[0].title = grader::tr("Stage 1. Static pose");
        check_result hidden = r.report.checks[0];
        hidden.id += ".hidden";
        hidden.title = grader::tr("{0} (hidden)", {hidden.title});
        hidden.points = 7.5, hidden.max_points = 10, hidden.hidden = true;
        r.report.checks.push_back(hidden);
        const std::string mark = hidden.title.substr(r.report.checks[0].title.size());
        const std::string csv = grader::moodle_worksheet({r}, {0, "", "now"});
        EXPECT_THAT(csv, HasSubstr(" " + hidden.title + ": 7.5/10.")) << csv;
        EXPECT_EQ(csv.find(mark), csv.rfind(mark)) << csv;
    }
    grader::set_report_language(grader::language::en);
}
