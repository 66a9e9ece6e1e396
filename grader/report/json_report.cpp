#include "report/json_report.hpp"

#include "report/display_text.hpp"
#include "report/json_output.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace grader {

namespace {

using json = nlohmann::ordered_json; // keys in the order written, which is the order documented

// JSON keeps the text as it is (newlines and control characters are escaped by the format); only
// bytes that are not UTF-8 must go, because a JSON string is Unicode.
std::string text(const std::string& s) {
    return display::valid_utf8(s);
}

// A float as the shortest decimal that reads back as it (0.15, not 0.15000000596046448).
json float_list(const std::vector<float>& values) {
    json list = json::array();
    for (float v : values) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, v).ptr;
        list.push_back(std::strtod(std::string(text, end).c_str(), nullptr));
    }
    return list;
}

json text_list(const std::vector<std::string>& items) {
    json list = json::array();
    for (const std::string& item : items) list.push_back(text(item));
    return list;
}

json check_json(const check_result& check) {
    json c;
    c["id"] = text(check.id);
    c["title"] = text(check.title);
    c["points"] = json_points(check.points);
    c["max_points"] = json_points(check.max_points);
    c["verdict"] = to_string(check.outcome);
    // An error whose cause nobody recorded is the grader's own.
    c["error_cause"] = check.outcome != verdict::error    ? json()
                       : check.cause == error_cause::none ? json("grader")
                                                          : json(to_string(check.cause));
    c["diagnosis"] = text(check.diagnosis);
    c["details"] = text_list(check.details);
    c["notes"] = text_list(check.notes);
    c["visibility"] = check.hidden ? "hidden" : "public";
    c["bonus"] = check.bonus;
    // What the HTML report draws: empty where the check measured none of it.
    c["worst"] = json::array();
    for (const worst_case& w : check.worst)
        c["worst"].push_back(
            {{"where", text(w.where)},
             {"error", std::isfinite(w.error) ? float_list({static_cast<float>(w.error)})[0] : json()}});
    c["frames"] = json::array();
    for (const frame_picture& f : check.frames)
        c["frames"].push_back({{"time", float_list({f.time})[0]},
                               {"reference", text(f.reference)},
                               {"student", text(f.student)},
                               {"diff", text(f.diff)},
                               {"differing", float_list({static_cast<float>(f.differing)})[0]},
                               {"matches", f.matches}});
    c["strip"] = json::array();
    for (const strip_picture& p : check.strip)
        c["strip"].push_back({{"time", float_list({p.time})[0]},
                              {"reference", text(p.reference)},
                              {"student", text(p.student)}});
    c["curve"] = {{"x", float_list(check.curve.x)},
                  {"reference", float_list(check.curve.reference)},
                  {"student", float_list(check.curve.student)}};
    return c;
}

} // namespace

std::string to_json(const grade_report& report) {
    json j;
    j["schema"] = json_report_schema;
    j["submission"] = text(report.submission);
    j["mode"] = text(report.mode);
    j["model"] = {{"folder", text(report.model.folder)},
                  {"bones", report.model.bones},
                  {"poses", report.model.poses},
                  {"vertices", report.model.vertices}};
    j["points"] = json_points(report.points());
    j["max_points"] = json_points(report.max_points());
    j["passed"] = report.all_passed();
    j["checks"] = json::array();
    for (const check_result& check : report.checks) j["checks"].push_back(check_json(check));
    if (report.hidden.graded)
        j["hidden"] = {{"seed", report.hidden.seed},
                       {"random_poses", report.hidden.random_poses},
                       {"times", float_list(report.hidden.times)},
                       {"image_times", float_list(report.hidden.image_times)},
                       {"models", text_list(report.hidden.models)}};
    else
        j["hidden"] = nullptr;
    j["ignored_files"] = text_list(report.ignored_files);
    j["protections"] = text_list(report.protections);
    return json_text(j, 2);
}

grade_report from_json(const std::string& text) {
    const json j = json::parse(text);
    if (j.value("schema", "") != json_report_schema) throw std::runtime_error("not a report of this grader");
    grade_report r;
    r.submission = j.value("submission", "");
    r.mode = j.value("mode", "reference");
    for (const json& c : j.at("checks")) {
        check_result check;
        check.id = c.at("id").get<std::string>();
        check.title = c.at("title").get<std::string>();
        check.points = c.at("points").is_number() ? c.at("points").get<double>() : 0.0;
        check.max_points = c.at("max_points").is_number() ? c.at("max_points").get<double>() : 0.0;
        const std::string word = c.at("verdict").get<std::string>();
        check.outcome = verdict::error;
        for (verdict v : {verdict::pass, verdict::fail, verdict::not_implemented, verdict::error})
            if (word == to_string(v)) check.outcome = v;
        const std::string cause =
            c.value("error_cause", json()).is_string() ? c["error_cause"].get<std::string>() : "";
        for (error_cause e : {error_cause::grader, error_cause::machine, error_cause::submission})
            if (cause == to_string(e)) check.cause = e;
        check.diagnosis = c.at("diagnosis").get<std::string>();
        check.details = c.at("details").get<std::vector<std::string>>();
        check.notes = c.at("notes").get<std::vector<std::string>>();
        check.hidden = c.value("visibility", "public") == "hidden";
        check.bonus = c.value("bonus", false);
        r.checks.push_back(std::move(check));
    }
    return r;
}

} // namespace grader
