#include "report/class_tables.hpp"

#include "messages/translate.hpp"
#include "report/display_text.hpp"
#include "report/json_output.hpp"
#include "report/json_report.hpp"

#include <nlohmann/json.hpp>

namespace grader {
namespace {

std::string csv_field(const std::string& text) {
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// A platform's grade: the share of the points on its scale.
std::string grade_text(const grade_report& report, double max_grade) {
    const double scale = max_grade > 0 ? max_grade : report.max_points();
    return display::format_points(report.max_points() > 0 ? report.points() / report.max_points() * scale
                                                          : 0);
}

// The feedback a platform shows the student, in the report language: the points of each check,
// then what to look at first. A hidden check's title says it is hidden already (combine_hidden).
std::string feedback(const grade_report& report) {
    std::string text = display::format_score(report.points(), report.max_points()) + ".";
    for (const auto& c : report.checks)
        text += " " + display::one_line(c.title) + ": " + display::format_score(c.points, c.max_points) + ".";
    const std::string first = first_diagnosis(report);
    return first.empty() ? text : text + " " + tr("First to fix: {0}", {first});
}

} // namespace

std::string first_diagnosis(const grade_report& report) {
    for (const auto& c : report.checks)
        if (c.outcome != verdict::pass) return display::one_line(c.title + ": " + c.diagnosis);
    return "";
}

std::string class_status(const grade_report& report) {
    if (report.all_passed()) return "passed";
    for (const auto& c : report.checks)
        if (c.outcome == verdict::error) return "error";
    return "failed";
}

std::string class_csv(const std::vector<class_row>& rows, const std::vector<std::string>& ids) {
    std::string csv = "student,name,id,late,points,max_points";
    for (const auto& id : ids) csv += "," + id;
    csv += ",status,diagnosis,problem\n";
    for (const class_row& row : rows) {
        const grade_report& report = row.report;
        csv += csv_field(row.key) + "," + csv_field(row.name) + "," + csv_field(row.id) + "," +
               (row.late ? "late" : "") + "," + display::format_points(report.points()) + "," +
               display::format_points(report.max_points());
        for (const auto& id : ids) {
            csv += ",";
            for (const auto& c : report.checks)
                if (c.id == id) csv += display::format_points(c.points);
        }
        std::string problem; // the first check that could not run: a build error, a crash
        for (const auto& c : report.checks)
            if (c.outcome == verdict::error && problem.empty())
                problem = display::one_line(c.title + ": " + c.diagnosis);
        csv += "," + class_status(report) + "," + csv_field(first_diagnosis(report)) + "," +
               csv_field(problem) + "\n";
    }
    return csv;
}

std::string class_json(const std::vector<class_row>& rows, const class_similarity* similarity) {
    nlohmann::ordered_json students = nlohmann::ordered_json::array();
    for (const class_row& r : rows) {
        // The numbers as each student's report.json writes them.
        const auto own = nlohmann::ordered_json::parse(to_json(r.report));
        nlohmann::ordered_json row{{"student", r.key},
                                   {"name", r.name},
                                   {"id", r.id},
                                   {"platform", r.platform},
                                   {"late", r.late},
                                   {"points", own["points"]},
                                   {"max_points", own["max_points"]},
                                   {"status", class_status(r.report)},
                                   {"checks", nlohmann::ordered_json::object()},
                                   {"diagnosis", first_diagnosis(r.report)},
                                   {"report", r.key + "/report.json"}};
        for (const auto& c : own["checks"]) row["checks"][c["id"].get<std::string>()] = c["points"];
        students.push_back(row);
    }
    nlohmann::ordered_json whole{{"schema", "skinning-grader-class/1"}, {"students", students}};
    if (similarity) {
        const similarity_settings& s = similarity->settings;
        nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
        for (const similar_pair& pair : similarity->pairs) {
            nlohmann::ordered_json passages = nlohmann::ordered_json::array();
            for (const shared_passage& p : pair.passages)
                passages.push_back({{"a_lines", {p.a_first, p.a_last}},
                                    {"b_lines", {p.b_first, p.b_last}},
                                    {"tokens", p.tokens}});
            pairs.push_back({{"a", pair.a},
                             {"b", pair.b},
                             {"file", pair.file},
                             {"share", pair.share()},
                             {"a_share", pair.a_share},
                             {"b_share", pair.b_share},
                             {"passages", passages}});
        }
        whole["similarity"] = {
            {"tool", similarity->tool},
            {"threshold", s.threshold},
            {"min_tokens", s.min_tokens},
            {"run_tokens", s.run_tokens},
            {"base", {{"stages.cpp", s.base_stages_cpp}, {"skinning.vert", s.base_vertex_shader}}},
            {"submissions", similarity->submissions},
            {"pairs", pairs}};
    }
    // A folder name need not be UTF-8: replaced, not a throw.
    return json_text(whole, 2);
}

std::string class_markdown(const std::vector<class_row>& rows, const std::vector<std::string>& ids) {
    std::string md = "# " + tr("Class results") + "\n\n| " + tr("student") + " | " + tr("points") + " |",
                rule = "|---|---|";
    for (const auto& id : ids) md += " " + id + " |", rule += "---|";
    md += "\n" + rule + "\n";
    for (const class_row& row : rows) {
        std::string shown = row.key; // a folder name in a table cell: its | must not end the cell
        for (std::size_t at = 0; (at = shown.find('|', at)) != std::string::npos; at += 2)
            shown.insert(at, "\\");
        md += "| " + shown + " | " + display::format_points(row.report.points()) + "/" +
              display::format_points(row.report.max_points()) + " |";
        for (const auto& id : ids) {
            std::string cell = "-";
            for (const auto& c : row.report.checks)
                if (c.id == id) cell = display::format_points(c.points);
            md += " " + cell + " |";
        }
        md += "\n";
    }
    return md;
}

// Moodle's importer (mod/assign/feedback/offline) finds its columns by these English headers, needs
// Identifier, Grade and Last modified (grade), and reads the participant number after
// "Participant "; a grade above the maximum is skipped there, hence the scale.
std::string moodle_worksheet(const std::vector<class_row>& rows, const gradebook_settings& settings) {
    std::string csv;
    for (const class_row& row : rows) {
        if (row.platform != "moodle") continue;
        if (csv.empty())
            csv = "Identifier,Full name,Grade,Maximum grade,Last modified (grade),Feedback comments\n";
        const double max = settings.max_grade > 0 ? settings.max_grade : row.report.max_points();
        csv += csv_field("Participant " + row.id) + "," + csv_field(row.name) + "," +
               grade_text(row.report, settings.max_grade) + "," + display::format_points(max) + "," +
               csv_field(settings.graded_at) + "," + csv_field(feedback(row.report)) + "\n";
    }
    return csv;
}

// Canvas's importer (lib/gradebook_importer.rb) wants Student and ID first and Section last among
// the student's columns, matches a student by ID (the user id) first, and an assignment column by
// the id in "Title (123)", else by its exact title (an unknown title makes a new assignment).
std::string canvas_gradebook(const std::vector<class_row>& rows, const gradebook_settings& settings) {
    std::string body;
    double max = settings.max_grade;
    for (const class_row& row : rows) {
        if (row.platform != "canvas" || row.id.rfind("anon_", 0) == 0) continue;
        if (max <= 0) max = row.report.max_points();
        body +=
            csv_field(row.name) + "," + row.id + ",,,," + grade_text(row.report, settings.max_grade) + "\n";
    }
    if (body.empty()) return "";
    return "Student,ID,SIS User ID,SIS Login ID,Section," + csv_field(settings.assignment) + "\n" +
           "Points Possible,,,,," + display::format_points(max) + "\n" + body;
}

} // namespace grader
