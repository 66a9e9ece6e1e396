// The HTML reports in a real browser (Debian's chromium, headless). A small class graded, then
// its index and two students' pages opened: every image must load (naturalWidth > 0), the class's
// table must sort by a click on its headings. A class of 30 graded with the hidden checks, in
// English and in Russian, and pages written for 5 to 20 checks: the class page must fit windows
// 1280 and 1920 pixels wide, with rows of bounded height, headed by the checks' titles, and sort by
// name (in the page language's order), points and status. The screenshots are left in the build
// folder (html-screenshots/) for people to look at.

#include "messages/language.hpp"
#include "messages/translate.hpp"
#include "report/html_report.hpp"
#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

namespace {

namespace fs = std::filesystem;
using test_support::quoted;
using test_support::read_file;

// Chromium as root needs --no-sandbox; the others keep it quiet and headless, with no profile left.
std::string chromium(const fs::path& profile) {
    return "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run "
           "--user-data-dir=" +
           quoted(profile.string());
}

// The students' names in an order that tests/html/check_pages.html recorded.
std::vector<std::string> names(const nlohmann::json& order) {
    std::vector<std::string> out;
    for (const auto& student : order) out.push_back(student["name"].get<std::string>());
    return out;
}

// check_pages.html on `pages` (beside it in `out`, comma-separated, URL-encoded) at each of
// `widths`: what it found, page by page.
nlohmann::json check_in_chromium(const fs::path& profile, const fs::path& out, const std::string& pages,
                                 const std::string& widths = "1200") {
    fs::copy_file(fs::path(SKINNING_SOURCE_DIR) / "tests/html/check_pages.html", out / "check_pages.html",
                  fs::copy_options::overwrite_existing);
    const auto dom = test_support::run_program(
        chromium(profile) + " --allow-file-access-from-files --virtual-time-budget=30000 --dump-dom " +
        quoted("file://" + (out / "check_pages.html").string() + "?pages=" + pages + "&widths=" + widths));
    const std::string start = "<pre id=\"result\">", end = "</pre>";
    const auto at = dom.output.find(start);
    if (at == std::string::npos) {
        ADD_FAILURE() << dom.output;
        return {};
    }
    const std::string text =
        dom.output.substr(at + start.size(), dom.output.find(end, at) - at - start.size());
    if (text == "pending") {
        ADD_FAILURE() << "the pages did not all load within the time given";
        return {};
    }
    try {
        return nlohmann::json::parse(text);
    } catch (const std::exception& e) {
        ADD_FAILURE() << e.what() << ": " << text;
        return {};
    }
}

// The page at `url` as a window `width` wide shows it, into html-screenshots/<file>.
void screenshot(const fs::path& profile, const std::string& url, const std::string& file, int width,
                int height) {
    const fs::path shots = fs::path(BUILD_DIR) / "html-screenshots";
    fs::create_directories(shots);
    fs::remove(shots / file);
    const auto shot = test_support::run_program(
        chromium(profile) + " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
        " --virtual-time-budget=5000 --screenshot=" + quoted((shots / file).string()) + " " + quoted(url));
    ASSERT_TRUE(fs::exists(shots / file)) << shot.output;
    EXPECT_EQ(read_file(shots / file).substr(1, 3), "PNG") << file;
}

TEST(HtmlReport, EveryImageLoadsAndTheClassTableSortsInChromium) {
    if (SANITIZED_BUILD)
        GTEST_SKIP() << "the pages are the same in the sanitizer build; tests/test_reports checks "
                        "their text there";
    const fs::path source = SKINNING_SOURCE_DIR;
    const test_support::temp_folder dir("skinning-html");
    const fs::path class_dir = dir.path / "class", out = dir.path / "reports";
    // A whole solution, the untouched skeleton, and the reference's stages with the skeleton's shader.
    const std::vector<std::pair<std::string, std::pair<fs::path, fs::path>>> students{
        {"ann", {source / "reference/stages.cpp", source / "reference/skinning.vert"}},
        {"bob", {source / "student/stages.cpp", source / "shaders/skinning.vert"}},
        {"cy d", {source / "reference/stages.cpp", source / "shaders/skinning.vert"}}};
    for (const auto& [name, files] : students) {
        fs::create_directories(class_dir / name);
        fs::copy_file(files.first, class_dir / name / "stages.cpp");
        fs::copy_file(files.second, class_dir / name / "skinning.vert");
    }
    // With the similarity check: ann's and cy d's stages.cpp are the same file.
    const auto graded =
        test_support::run_program(quoted(GRADE_PROGRAM) + " --no-hidden --similarity --class " +
                                  quoted(class_dir.string()) + " --out " + quoted(out.string()));
    ASSERT_EQ(graded.exit_code, 1) << graded.output;
    ASSERT_TRUE(fs::exists(out / "index.html")) << graded.output;
    const std::string pages = "index.html,ann/report.html,cy%20d/report.html";
    const nlohmann::json result = check_in_chromium(dir.path / "profile", out, pages);
    ASSERT_FALSE(result.is_null());
    const std::string text = result.dump();

    for (const char* page : {"index.html", "ann/report.html", "cy d/report.html"}) {
        SCOPED_TRACE(page);
        ASSERT_TRUE(result.contains(page)) << text;
        ASSERT_FALSE(result[page].contains("error")) << result[page].dump();
        const auto& images = result[page]["images"];
        EXPECT_FALSE(images.empty());
        for (const auto& img : images) EXPECT_GT(img["width"].get<int>(), 0) << img["src"] << " did not load";
    }
    // The index: the totals' histogram and the failures' bars. A student's page: 3 frames at each
    // of the 5 set times, the two players, the two sprite sheets and the easing curve.
    EXPECT_EQ(result["index.html"]["images"].size(), 2u);
    EXPECT_EQ(result["ann/report.html"]["images"].size(), 15u + 2 + 2 + 1);
    // Sorted by points (ann 100, cy d 84... below, bob 0), then back, then by name.
    const auto& index = result["index.html"];
    ASSERT_EQ(index["links"].size(), 3u); // each student's name leads to their page
    for (const auto& link : index["links"]) EXPECT_TRUE(fs::is_regular_file(link.get<std::string>())) << link;
    EXPECT_EQ(index["links"][2], (out / "cy d/report.html").string());
    EXPECT_EQ(names(index["points_up"]), (std::vector<std::string>{"bob", "cy d", "ann"}));
    EXPECT_EQ(names(index["points_down"]), (std::vector<std::string>{"ann", "cy d", "bob"}));
    EXPECT_EQ(names(index["student_up"]), (std::vector<std::string>{"ann", "bob", "cy d"}));
    EXPECT_EQ(names(index["status_up"]), (std::vector<std::string>{"bob", "cy d", "ann"})); // failed first
    // The similarity section: one pair, ann's and cy d's stages.cpp, linked to both pages, with the
    // shared code side by side in two columns of like width.
    ASSERT_EQ(index["similarity"].size(), 1u) << index.dump();
    const auto& pair = index["similarity"][0];
    EXPECT_NE(pair["summary"].get<std::string>().find("100 % ann — cy d, stages.cpp"), std::string::npos)
        << pair;
    EXPECT_EQ(pair["links"],
              (nlohmann::json{(out / "ann/report.html").string(), (out / "cy d/report.html").string()}));
    ASSERT_FALSE(pair["passages"].empty());
    for (const auto& passage : pair["passages"]) {
        EXPECT_EQ(passage["a"], passage["b"]); // the same file: the same lines on both sides
        EXPECT_NEAR(passage["widths"][0].get<double>(), passage["widths"][1].get<double>(), 2.0);
        EXPECT_GT(passage["widths"][0].get<double>(), 300.0);
    }
    // The skeleton's code is not shown: the longest passage starts in compose_pose's body, below the
    // signature every student was given.
    const std::string longest = pair["passages"][0]["a"];
    EXPECT_NE(longest.find("result[parent] * pose[i]"), std::string::npos) << pair;
    EXPECT_EQ(longest.find("compose_pose("), std::string::npos) << pair;

    // The screenshots, for people: the index, and the page of the student with a wrong shader.
    screenshot(dir.path / "profile", "file://" + (out / "index.html").string(), "index.png", 1200, 3000);
    screenshot(dir.path / "profile", "file://" + (out / "cy%20d/report.html").string(), "student.png", 1200,
               3000);
}

// A class's students, in the order a reader expects them sorted: a page in either language must
// sort each alphabet so (Ё beside Е, not before А as by its code; "Mark 9" before "Mark 10"; case
// aside) and keep each alphabet together. The folders (Moodle's) come in the order of their bytes.
const std::vector<std::string> cyrillic_names{
    "Абрамов Алексей", "Васильев Василий",   "Дмитриев Павел", "Елисеев Олег",
    "Ёлкин Егор",      "Жуков Денис",        "Иванов Иван",    "Кузнецов Константин Константинович",
    "Ли Мин",          "Морозова Екатерина", "Новиков Никита", "Орлова Ольга",
    "Петров Пётр",     "Пустой Павел",       "Соколова Анна",  "Фёдоров Фёдор",
    "Цой Виктор",      "Щукина Мария",       "Юрченко Юлия",   "Яковлев Ян"};
const std::vector<std::string> latin_names{"Anna Lee", "Bob Smith",  "Chloé Martin", "Émile Durand",
                                           "Mark 9",   "Mark 10",    "Olivia Brown", "Peter O'Neil",
                                           "Zoe Park", "zoltan Kiss"};
// The one without a stages.cpp: an error, graded again each time at no cost.
const std::string nothing_handed_in = "Пустой Павел";

bool cyrillic(const std::string& name) {
    return !name.empty() &&
           (static_cast<unsigned char>(name[0]) == 0xD0 || static_cast<unsigned char>(name[0]) == 0xD1);
}

// What check_pages.html measured of a class page: it fits each window, its rows are a line or two
// (and the diagnosis under them, at most three), and a click on a heading sorts by it.
void expect_class_page_fits_and_sorts(const nlohmann::json& page, const std::vector<std::string>& titles,
                                      std::size_t students) {
    ASSERT_TRUE(page.contains("widths")) << page.dump();
    EXPECT_EQ(page["headings"].get<std::vector<std::string>>(), titles);
    ASSERT_EQ(page["widths"].size(), 2u);
    for (const auto& w : page["widths"]) {
        SCOPED_TRACE("a window " + w["window"].dump() + " px wide");
        EXPECT_LE(w["page"].get<double>(), w["window"].get<double>()) << "the page is wider than the window";
        EXPECT_LE(w["row"].get<double>(), 64) << "a student's row is taller than about two lines";
        EXPECT_LE(w["student"].get<double>(), 140)
            << "a student's row and diagnosis are taller than five lines";
        EXPECT_LE(w["heading"].get<double>(), 220) << "the headings are taller than a fifth of a screen";
    }
    EXPECT_EQ(page["widths"][0]["window"], 1280);
    EXPECT_EQ(page["widths"][1]["window"], 1920);
    for (const auto& [order, up] :
         {std::pair{"points_up", true}, {"points_down", false}, {"status_up", true}}) {
        SCOPED_TRACE(order);
        const auto& rows = page[order];
        ASSERT_EQ(rows.size(), students);
        for (std::size_t k = 1; k < rows.size(); ++k)
            EXPECT_TRUE(up ? rows[k - 1]["value"] <= rows[k]["value"]
                           : rows[k - 1]["value"] >= rows[k]["value"])
                << rows.dump();
    }
    const std::vector<std::string> sorted = names(page["student_up"]);
    ASSERT_EQ(sorted.size(), students);
    EXPECT_EQ(names(page["first"]), sorted) << "the page does not open sorted by name";
    std::vector<std::string> in_cyrillic, in_latin;
    for (const std::string& name : sorted) (cyrillic(name) ? in_cyrillic : in_latin).push_back(name);
    EXPECT_EQ(in_cyrillic, cyrillic_names);
    EXPECT_EQ(in_latin, latin_names);
    const auto changes = std::count_if(sorted.begin() + 1, sorted.end(),
                                       [&, k = std::size_t(0)](const std::string& n) mutable {
                                           return cyrillic(n) != cyrillic(sorted[k++]);
                                       });
    EXPECT_EQ(changes, 1) << "the alphabets are mixed: " << page["student_up"].dump();
}

// The public checks' titles of a student's report.json, in order: the class page's headings.
std::vector<std::string> public_titles(const nlohmann::json& report) {
    std::vector<std::string> titles;
    for (const auto& c : report["checks"])
        if (c["visibility"] == "public") titles.push_back(c["title"].get<std::string>());
    return titles;
}

// A class of 30 Moodle students with the hidden checks, in each language: three kinds of
// submission graded, each copied under other names (the reports with them, which the grader keeps
// as graded before), so that the page is made by the grader from 30 students' reports.
TEST(HtmlReport, TheClassPageOfThirtyWithHiddenChecksFitsAndSortsInBothLanguages) {
    if (SANITIZED_BUILD)
        GTEST_SKIP() << "the pages are the same in the sanitizer build; tests/test_reports checks "
                        "their text there";
    const fs::path source = SKINNING_SOURCE_DIR;
    const std::pair<fs::path, fs::path> kinds[] = {
        {source / "reference/stages.cpp", source / "reference/skinning.vert"}, // full marks
        {source / "student/stages.cpp", source / "shaders/skinning.vert"},     // the kit untouched
        {source / "reference/stages.cpp", source / "shaders/skinning.vert"}};  // no skinning
    std::vector<std::string> everyone = cyrillic_names;
    everyone.insert(everyone.end(), latin_names.begin(), latin_names.end());
    ASSERT_EQ(everyone.size(), 30u);
    const auto folder = [](const std::string& name, std::size_t k) {
        return name + "_" + std::to_string(1001 + k) + "_assignsubmission_file_";
    };
    const auto key = [](const std::string& name, std::size_t k) {
        return name + "_" + std::to_string(1001 + k);
    };

    for (const std::string language : {"en", "ru"}) {
        SCOPED_TRACE(language);
        const test_support::temp_folder dir("skinning-class-page");
        const fs::path class_dir = dir.path / "class", out = dir.path / "reports";
        const std::string grade = quoted(GRADE_PROGRAM) + " --lang " + language + " --class " +
                                  quoted(class_dir.string()) + " --out " + quoted(out.string());
        // The first of each kind graded, then the others copied from them and the class graded again.
        for (bool copies : {false, true}) {
            for (std::size_t k = 0; k < everyone.size(); ++k) {
                const bool first = k < 3;
                if (first == copies) continue;
                const fs::path own = class_dir / folder(everyone[k], k);
                fs::create_directories(own);
                if (everyone[k] == nothing_handed_in) {
                    std::ofstream(own / "readme.txt") << "I will send it later\n";
                    continue;
                }
                fs::copy_file(kinds[k % 3].first, own / "stages.cpp");
                fs::copy_file(kinds[k % 3].second, own / "skinning.vert");
                if (copies)
                    fs::copy(out / key(everyone[k % 3], k % 3), out / key(everyone[k], k),
                             fs::copy_options::recursive);
            }
            const auto graded = test_support::run_program(grade);
            ASSERT_EQ(graded.exit_code, 1) << graded.output;
        }
        ASSERT_TRUE(fs::exists(out / "index.html"));
        const auto report = nlohmann::json::parse(read_file(out / key(everyone[0], 0) / "report.json"));
        ASSERT_EQ(report["checks"].size(), 12u) << "the hidden checks were not graded";
        EXPECT_EQ(nlohmann::json::parse(read_file(out / "class.json"))["students"].size(), 30u);

        // Moodle's feedback names each hidden check once as hidden, as its title does.
        std::vector<std::string> hidden_titles;
        for (const auto& c : report["checks"])
            if (c["visibility"] == "hidden") hidden_titles.push_back(c["title"].get<std::string>());
        const std::string public_title = report["checks"][0]["title"], hidden_title = hidden_titles[0];
        ASSERT_EQ(hidden_title.rfind(public_title, 0), 0u) << hidden_title;
        const std::string mark = hidden_title.substr(public_title.size()); // " (hidden)"
        std::istringstream worksheet(read_file(out / "moodle-grades.csv"));
        std::string line;
        std::getline(worksheet, line);
        int graded_rows = 0;
        while (std::getline(worksheet, line)) {
            if (line.find(nothing_handed_in) != std::string::npos) continue;
            ++graded_rows;
            std::size_t marks = 0;
            for (std::size_t at = line.find(mark); at != std::string::npos; at = line.find(mark, at + 1))
                ++marks;
            EXPECT_EQ(marks, hidden_titles.size()) << line;
            for (const std::string& title : hidden_titles)
                EXPECT_NE(line.find(" " + title + ": "), std::string::npos) << title << " in " << line;
        }
        EXPECT_EQ(graded_rows, 29);

        const nlohmann::json result = check_in_chromium(dir.path / "profile", out, "index.html", "1280,1920");
        ASSERT_TRUE(result.contains("index.html")) << result.dump();
        const auto& index = result["index.html"];
        EXPECT_EQ(index["lang"], language);
        ASSERT_EQ(index["images"].size(), 2u);
        for (const auto& img : index["images"]) EXPECT_GT(img["width"].get<int>(), 0) << img["src"];
        ASSERT_EQ(index["links"].size(), 30u);
        for (const auto& link : index["links"])
            EXPECT_TRUE(fs::is_regular_file(link.get<std::string>())) << link;
        expect_class_page_fits_and_sorts(index, public_titles(report), 30);
        EXPECT_EQ(index["status_up"][0]["name"], nothing_handed_in) << "an error sorts first";

        for (int width : {1280, 1920})
            screenshot(dir.path / "profile", "file://" + (out / "index.html").string(),
                       "class-" + language + "-" + std::to_string(width) + ".png", width, 2600);
    }
}

// A made-up class of `stages` checks (with a hidden check each, if `hidden`) for the writer:
// the students of cyrillic_names and latin_names, with points, verdicts and diagnoses of every
// kind, a long diagnosis with a word longer than a line among them. Titles in the report language.
std::vector<grader::class_row> made_up_class(const std::vector<std::string>& titles, std::size_t stages,
                                             bool hidden, std::vector<std::string>& ids) {
    using grader::verdict;
    const bool ru = grader::report_language() == grader::language::ru;
    ids.clear();
    for (std::size_t s = 0; s < stages; ++s) ids.push_back("stage" + std::to_string(s + 1));
    if (hidden)
        for (std::size_t s = 0; s < stages; ++s) ids.push_back(ids[s] + ".hidden");
    const std::string long_diagnosis =
        std::string(ru ? "кость 12: матрица не та: ожидалось 1.5, получено 0.25 в позе 3 "
                       : "bone 12: the matrix differs: expected 1.5, got 0.25 in pose 3 ") +
        std::string(300, 'x');
    std::vector<std::string> everyone = latin_names;
    everyone.insert(everyone.end(), cyrillic_names.begin(), cyrillic_names.end());
    std::vector<grader::class_row> rows;
    for (std::size_t k = 0; k < everyone.size(); ++k) {
        grader::class_row row{
            everyone[k] + "_" + std::to_string(k), everyone[k], std::to_string(k), "moodle", k % 7 == 3, {}};
        for (std::size_t c = 0; c < ids.size(); ++c) {
            const std::size_t stage = c % stages;
            const verdict v = (k + c) % 5 == 0    ? verdict::fail
                              : (k + c) % 11 == 0 ? verdict::not_implemented
                              : (k * c) % 23 == 1 ? verdict::error
                                                  : verdict::pass;
            grader::check_result r;
            r.id = ids[c];
            r.hidden = c >= stages;
            r.title = r.hidden ? grader::tr("{0} (hidden)", {titles[stage]}) : titles[stage];
            r.max_points = r.hidden ? 7.5 : 12.5 + static_cast<double>(stage % 3) * 5;
            r.points = v == verdict::pass ? r.max_points : v == verdict::fail ? r.max_points / 2 : 0;
            r.outcome = v;
            if (v != verdict::pass)
                r.diagnosis = k % 4 == 0 ? long_diagnosis : ru ? "не сделано" : "not implemented yet";
            row.report.checks.push_back(r);
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

// The class page as the writer makes it for 5, 12 and 20 checks (stages with their hidden checks
// in one column), and for 20 checks of their own, in both languages.
TEST(HtmlReport, TheClassPageHoldsFiveToTwentyChecks) {
    if (SANITIZED_BUILD) GTEST_SKIP() << "the pages are the same in the sanitizer build";
    const test_support::temp_folder dir("skinning-class-checks");
    struct page {
        std::string file;
        std::vector<std::string> headings;
        std::size_t students = 0;
    };
    std::vector<page> pages;
    for (const grader::language language : {grader::language::en, grader::language::ru}) {
        grader::set_report_language(language);
        const bool ru = language == grader::language::ru;
        // The grader's own checks' titles, then made-up stages, as a longer assignment would have.
        std::vector<std::string> titles{
            grader::tr("Stage 1. Static pose"),
            grader::tr("Stage 2. Bone uniforms"),
            grader::tr("Stage 3. Skinning in the shader"),
            grader::tr("Stage 4. Interpolation between the poses"),
            grader::tr("Stage 5. Easing"),
            grader::tr("Images: the whole animation"),
            ru ? "Задание 6. Смешивание двух анимаций" : "Stage 6. Blending two animations",
            ru ? "Задание 7. Обратная кинематика руки" : "Stage 7. Inverse kinematics of the arm",
            ru ? "Задание 8. Скиннинг двойными кватернионами" : "Stage 8. Dual quaternion skinning",
            ru ? "Задание 9. Морфинг" : "Stage 9. Morph targets"};
        for (int s = 11; s <= 20; ++s)
            titles.push_back((ru ? "Задание " : "Stage ") + std::to_string(s) +
                             (ru ? ". Ещё одна проверка" : ". One more check"));
        for (const auto& [name, stages, hidden] : {std::tuple{"checks-5", 5, false},
                                                   {"checks-12", 6, true},
                                                   {"checks-20", 10, true},
                                                   {"checks-20-apart", 20, false}}) {
            std::vector<std::string> ids;
            const auto rows = made_up_class(titles, stages, hidden, ids);
            const std::string folder = std::string(name) + "-" + grader::to_string(language);
            fs::create_directories(dir.path / folder);
            grader::write_class_html(rows, ids, dir.path / folder);
            pages.push_back({folder + "/index.html",
                             std::vector<std::string>(titles.begin(), titles.begin() + stages), rows.size()});
        }
    }
    grader::set_report_language(grader::language::en);

    std::string list;
    for (const page& p : pages) list += (list.empty() ? "" : ",") + p.file;
    const nlohmann::json result = check_in_chromium(dir.path / "profile", dir.path, list, "1280,1920");
    for (const page& p : pages) {
        SCOPED_TRACE(p.file);
        ASSERT_TRUE(result.contains(p.file)) << result.dump();
        expect_class_page_fits_and_sorts(result[p.file], p.headings, p.students);
    }
    for (const char* language : {"en", "ru"})
        screenshot(dir.path / "profile",
                   "file://" + (dir.path / ("checks-20-" + std::string(language))).string() + "/index.html",
                   "checks-20-" + std::string(language) + "-1280.png", 1280, 2600);
}

} // namespace
