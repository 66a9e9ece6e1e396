#include "report/html_report.hpp"

#include "base/replace_file.hpp"
#include "messages/language.hpp"
#include "messages/translate.hpp"
#include "report/check_text.hpp"
#include "report/display_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace grader {
namespace {

// Text from anywhere (a student's output, a folder's name) as HTML text or attribute value.
std::string html(std::string_view raw) {
    return display::markup_escape(raw, display::markup_context::attribute);
}

// A folder's name in a link: every byte but the unreserved ones percent-encoded.
std::string url_part(std::string_view raw) {
    std::string out;
    for (unsigned char c : raw) {
        if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
            out += static_cast<char>(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            out += hex;
        }
    }
    return out;
}

std::string fixed(double v, int decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    return text;
}

// A verdict as a CSS class: "not_implemented", not two classes.
std::string verdict_class(verdict v) {
    std::string name = to_string(v);
    std::replace(name.begin(), name.end(), ' ', '_');
    return name;
}

// class_status's word for people: it stays "passed", "failed" or "error" in class.csv and class.json.
std::string status_words(const std::string& status) {
    if (status == "passed") return tr("passed");
    if (status == "failed") return tr("failed");
    if (status == "error") return tr("error");
    return status;
}

// The page's look: one stylesheet for both pages, plain system fonts, readable on a projector.
const char* style = R"css(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 84em; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
.meta { color: #555; margin-top: 0; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; white-space: nowrap; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #17692b; } .fail { color: #a11d1d; } .not_implemented { color: #8a5a00; } .error { color: #7b1fa2; }
tr.pass td:first-child { border-left: 4px solid #2e9e4a; } tr.fail td:first-child { border-left: 4px solid #c62828; }
tr.not_implemented td:first-child { border-left: 4px solid #e0a000; } tr.error td:first-child { border-left: 4px solid #8e24aa; }
pre { background: #f7f7f7; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; }
.frames { display: grid; grid-template-columns: auto repeat(3, auto); gap: 0.4em 0.8em; align-items: center; justify-content: start; }
.frames img, .strip img.sheet { image-rendering: pixelated; border: 1px solid #ccc; }
.frames .head { font-weight: 600; }
.player { display: inline-block; margin-right: 1.5em; text-align: center; }
.view { width: 192px; height: 192px; overflow: hidden; border: 1px solid #ccc; }
.view img { height: 192px; transform-origin: 0 0; }
.strip img.sheet { max-width: 100%; display: block; margin: 0.3em 0; }
th.sortable { cursor: pointer; } th.sortable::after { content: " \2195"; color: #999; }
th.sortable[data-order="up"]::after { content: " \25B2"; color: #555; }
th.sortable[data-order="down"]::after { content: " \25BC"; color: #555; }
.pictures img { margin-right: 1.5em; vertical-align: top; max-width: 100%; height: auto; }
body.class-page { max-width: 120em; padding: 0 0.75em; } #class { width: 100%; }
#class th, #class td { padding: 0.25em 0.3em; }
#class th { white-space: normal; vertical-align: bottom; }
#class th.check { font-size: 0.85em; text-align: center; overflow-wrap: anywhere; padding: 0.25em 0.2em; }
#class td.student { min-width: 7em; overflow-wrap: break-word; }
#class .id, #class .late { color: #666; font-size: 0.85em; }
#class td.num { white-space: nowrap; }
#class td.check { text-align: center; white-space: nowrap; padding: 0.25em 0.2em; }
#class tbody { border-top: 2px solid #bbb; }
#class tbody:nth-of-type(even) { background: #f8f8f8; }
#class tbody.row-pass td.student { border-left: 4px solid #2e9e4a; } #class tbody.row-fail td.student { border-left: 4px solid #c62828; }
#class tbody.row-error td.student { border-left: 4px solid #8e24aa; }
#class tr.diagnosis td { font-size: 0.9em; color: #444; overflow-wrap: anywhere; }
#class tr.diagnosis div { display: -webkit-box; -webkit-box-orient: vertical; -webkit-line-clamp: 3; line-clamp: 3; overflow: hidden; }
.pt { display: inline-block; min-width: 2.1em; padding: 0 0.1em; margin: 1px; font-size: 0.85em; border: 1px solid transparent; border-radius: 3px; text-align: center; white-space: nowrap; font-variant-numeric: tabular-nums; }
.pt.pass { background: #e0f2e4; color: #17692b; } .pt.fail { background: #f9dede; color: #a11d1d; }
.pt.not_implemented { background: #fbefd0; color: #8a5a00; } .pt.error { background: #f1e0f6; color: #7b1fa2; }
.pt.max, .pt.none { background: #ececec; color: #444; font-weight: normal; } .pt.hidden { border: 1px dashed currentColor; }
.legend .pt { min-width: 0; padding: 0 0.4em; }
#similarity details { margin: 0.6em 0; } #similarity summary { cursor: pointer; font-weight: 600; }
#similarity table.passage { width: 100%; table-layout: fixed; } #similarity table.passage pre { margin: 0; font-size: 0.85em; }
#similarity .share { font-variant-numeric: tabular-nums; }
)css";

// The page's words are in the report language; its lang attribute says which ("en", "ru").
// `body_class`: "class-page" for the class's index, wider than a student's page.
std::string page_start(const std::string& title, const std::string& body_class = "") {
    return "<!DOCTYPE html>\n<html lang=\"" + std::string(to_string(report_language())) +
           "\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" "
           "content=\"width=device-width, initial-scale=1\">\n<title>" +
           html(title) + "</title>\n<style>" + style + "</style>\n</head>\n<body" +
           (body_class.empty() ? "" : " class=\"" + body_class + "\"") + ">\n";
}

std::string check_anchor(const check_result& c) {
    std::string id = "check-";
    for (char ch : c.id) id += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
    return id;
}

std::string summary_table(const grade_report& report) {
    std::string t = "<table class=\"checks\">\n<thead><tr><th>" + tr("Check") + "</th><th class=\"num\">" +
                    tr("Points") + "</th><th>" + tr("Verdict") + "</th><th>" + tr("Diagnosis") +
                    "</th></tr></thead>\n<tbody>\n";
    for (const check_result& c : report.checks)
        t += "<tr class=\"" + verdict_class(c.outcome) + "\"><td><a href=\"#" + check_anchor(c) + "\">" +
             html(c.title) + "</a></td><td class=\"num\">" +
             html(display::format_score(c.points, c.max_points)) + "</td><td class=\"" +
             verdict_class(c.outcome) + "\">" + html(verdict_words(c.outcome)) + "</td><td>" +
             html(display::one_line(c.diagnosis)) + "</td></tr>\n";
    return t + "</tbody>\n</table>\n";
}

std::string worst_table(const check_result& c) {
    if (c.worst.empty()) return "";
    std::string t = "<p>" + tr("Where it is most wrong (the largest differences from the reference's):") +
                    "</p>\n<table class=\"worst\">\n<thead><tr><th>" + tr("Where") +
                    "</th><th class=\"num\">" + tr("Largest difference") + "</th></tr></thead>\n<tbody>\n";
    for (const worst_case& w : c.worst)
        t += "<tr><td>" + html(w.where) + "</td><td class=\"num\">" +
             (std::isfinite(w.error) ? html(display::format_points(w.error)) : tr("not a number")) +
             "</td></tr>\n";
    return t + "</tbody>\n</table>\n";
}

std::string frames_grid(const check_result& c) {
    if (c.frames.empty()) return "";
    std::string g = "<div class=\"frames\">\n";
    for (const std::string& head : {tr("time"), tr("reference"), tr("student"), tr("difference (x4)")})
        g += "<div class=\"head\">" + head + "</div>";
    g += "\n";
    for (const frame_picture& f : c.frames) {
        const std::string t = display::format_points(f.time), share = fixed(100.0 * f.differing, 2);
        g += std::string("<div class=\"") + (f.matches ? "pass" : "fail") + "\">t = " + html(t) + "<br>" +
             (f.matches ? tr("{0} % of the pixels<br>differ: matches", {share})
                        : tr("{0} % of the pixels<br>differ: fails", {share})) +
             "</div>";
        for (const std::string* file : {&f.reference, &f.student, &f.diff})
            g += "<img src=\"" + html(*file) + "\" width=\"192\" height=\"192\" alt=\"" +
                 (file == &f.reference ? tr("reference at t = {0}", {html(t)})
                  : file == &f.student ? tr("student at t = {0}", {html(t)})
                                       : tr("difference at t = {0}", {html(t)})) +
                 "\">";
        g += "\n";
    }
    return g + "</div>\n";
}

// Two players stepping through the sprite sheets together (one frame of 96 px each), and the sheets
// themselves below for a reader without scripts.
std::string strip_players(const check_result& c) {
    if (c.strip.empty()) return "";
    const std::string frames = std::to_string(c.strip.size()),
                      span = display::format_points(
                          c.strip.back().time + (c.strip.size() > 1 ? c.strip[1].time - c.strip[0].time : 0));
    // The button's words, in the page and in the script that switches them.
    const std::string pause = tr("pause"), play = tr("play");
    std::string s =
        "<div class=\"strip\">\n<p>" +
        tr("The animation over t = 0 to {0} ({1}; the student's drawn at the reference's moments):",
           {html(span), plural(static_cast<long long>(c.strip.size()), "{0} frames|{0} frames")}) +
        " <button id=\"play\" type=\"button\">" + pause + "</button> <span id=\"strip-time\"></span></p>\n";
    const std::pair<std::string, std::string> players[] = {
        {c.strip[0].reference, tr("the reference's animation")},
        {c.strip[0].student, tr("the student's animation")}};
    const std::string names[] = {tr("reference"), tr("student")};
    for (std::size_t k = 0; k < 2; ++k)
        s += "<div class=\"player\"><div class=\"view\"><img class=\"frame\" src=\"" +
             html(players[k].first) + "\" alt=\"" + players[k].second + "\" data-frames=\"" + frames +
             "\"></div>" + names[k] + "</div>\n";
    s += "<p>" + tr("Every frame, the reference's above the student's:") +
         "</p>\n<img class=\"sheet\" src=\"" + html(c.strip[0].reference) + "\" alt=\"" +
         tr("the reference's frames") + "\">\n<img class=\"sheet\" src=\"" + html(c.strip[0].student) +
         "\" alt=\"" + tr("the student's frames") + "\">\n";
    std::string times;
    for (const strip_picture& p : c.strip)
        times += (times.empty() ? "" : ",") + display::format_points(p.time);
    s += "<script>\n(function () {\n  var times = [" + times +
         "], k = 0, playing = true;\n"
         "  var frames = document.querySelectorAll('.view img.frame');\n"
         "  function show() {\n"
         "    frames.forEach(function (img) { img.style.transform = 'translateX(' + (-192 * k) + 'px)'; });\n"
         "    document.getElementById('strip-time').textContent = 't = ' + times[k];\n  }\n"
         "  setInterval(function () { if (playing) { k = (k + 1) % times.length; show(); } }, 250);\n"
         "  document.getElementById('play').onclick = function () {\n"
         "    playing = !playing; this.textContent = playing ? '" +
         pause + "' : '" + play +
         "';\n  };\n  show();\n})();\n"
         "</script>\n</div>\n";
    return s;
}

std::string check_section(const check_result& c) {
    std::string s = "<h2 id=\"" + check_anchor(c) + "\">" + html(c.title) + "</h2>\n<p><strong>" +
                    html(display::format_score(c.points, c.max_points)) + "</strong>, <span class=\"" +
                    verdict_class(c.outcome) + "\">" + html(verdict_words(c.outcome)) + "</span>" +
                    (c.diagnosis.empty() ? "" : ": " + html(display::one_line(c.diagnosis))) + "</p>\n";
    if (!c.notes.empty()) {
        s += "<ul class=\"notes\">\n";
        for (const std::string& n : c.notes) s += "<li>" + html(n) + "</li>\n";
        s += "</ul>\n";
    }
    if (!c.details.empty()) {
        s += "<pre class=\"details\">";
        for (const std::string& d : c.details) s += html(d) + "\n";
        s += "</pre>\n";
    }
    s += worst_table(c);
    if (!c.curve.x.empty())
        s += "<p>" + tr("The student's easing (solid) over the reference's (dashed):") +
             "</p>\n<img src=\"easing.svg\" width=\"360\" height=\"360\" alt=\"" + tr("the easing curve") +
             "\">\n";
    s += frames_grid(c) + strip_players(c);
    return s;
}

// A plot's frame in SVG: `width` x `height`, the drawing in [left, left + w] x [top, top + h].
struct plot_box {
    double left = 50, top = 20, w = 290, h = 290;
};

std::string svg_start(int width, int height, const std::string& title) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
           std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
           std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n<title>" + html(title) +
           "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

std::string polyline(const std::vector<float>& x, const std::vector<float>& y, double y_low, double y_high,
                     const plot_box& b, const char* attributes) {
    std::string points;
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) {
        if (!std::isfinite(y[k])) continue;
        const double py = b.top + b.h * (y_high - std::clamp<double>(y[k], y_low, y_high)) / (y_high - y_low);
        points += fixed(b.left + b.w * x[k], 1) + "," + fixed(py, 1) + " ";
    }
    return "<polyline fill=\"none\" " + std::string(attributes) + " points=\"" + points + "\"/>\n";
}

} // namespace

std::string easing_plot_svg(const sampled_curve& curve) {
    if (curve.x.empty()) return "";
    double low = 0, high = 1; // widened to what the student's values reach, within reason
    for (float v : curve.student)
        if (std::isfinite(v))
            low = std::min<double>(low, std::max(v, -1.f)), high = std::max<double>(high, std::min(v, 2.f));
    const plot_box b;
    std::string s = svg_start(360, 360, tr("The student's easing over the reference's"));
    for (int k = 0; k <= 4; ++k) { // a grid at quarters of t, and the value axis' ends
        const double x = b.left + b.w * k / 4.0;
        s += "<line x1=\"" + fixed(x, 1) + "\" y1=\"" + fixed(b.top, 1) + "\" x2=\"" + fixed(x, 1) +
             "\" y2=\"" + fixed(b.top + b.h, 1) + "\" stroke=\"#eee\"/>\n<text x=\"" + fixed(x, 1) +
             "\" y=\"" + fixed(b.top + b.h + 16, 1) + "\" text-anchor=\"middle\">" + fixed(k / 4.0, 2) +
             "</text>\n";
    }
    std::vector<double> levels{0.0, 1.0};
    if (low < 0) levels.push_back(low);
    if (high > 1) levels.push_back(high);
    for (double v : levels) {
        const double y = b.top + b.h * (high - v) / (high - low);
        s += "<line x1=\"" + fixed(b.left, 1) + "\" y1=\"" + fixed(y, 1) + "\" x2=\"" +
             fixed(b.left + b.w, 1) + "\" y2=\"" + fixed(y, 1) + "\" stroke=\"#eee\"/>\n<text x=\"" +
             fixed(b.left - 6, 1) + "\" y=\"" + fixed(y + 4, 1) + "\" text-anchor=\"end\">" +
             html(display::format_points(v)) + "</text>\n";
    }
    s += "<rect x=\"" + fixed(b.left, 1) + "\" y=\"" + fixed(b.top, 1) + "\" width=\"" + fixed(b.w, 1) +
         "\" height=\"" + fixed(b.h, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    s += polyline(curve.x, curve.reference, low, high, b,
                  "stroke=\"#888\" stroke-width=\"2\" stroke-dasharray=\"6 4\"");
    s += polyline(curve.x, curve.student, low, high, b, "stroke=\"#1565c0\" stroke-width=\"2.5\"");
    s += "<text x=\"" + fixed(b.left + b.w / 2, 1) +
         "\" y=\"354\" text-anchor=\"middle\">t</text>\n"
         "<text x=\"" +
         fixed(b.left + 8, 1) + "\" y=\"" + fixed(b.top + 14, 1) + "\" fill=\"#1565c0\">" + tr("student") +
         "</text>\n"
         "<text x=\"" +
         fixed(b.left + 8, 1) + "\" y=\"" + fixed(b.top + 30, 1) + "\" fill=\"#666\">" + tr("reference") +
         "</text>\n";
    return s + "</svg>\n";
}

std::string student_page(const grade_report& report, const std::string& class_index) {
    std::string p = page_start(tr("Grade: {0}", {report.submission}));
    if (!class_index.empty())
        p += "<p><a href=\"" + html(class_index) + "\">&larr; " + tr("the class") + "</a></p>\n";
    p += "<h1>" +
         tr("Skeletal animation: {0}", {html(display::format_score(report.points(), report.max_points()))}) +
         "</h1>\n<p class=\"meta\">" + html(report.submission) + "; " +
         tr("model {0}", {html(report.model.text())}) + "; " +
         (report.mode == "public" ? tr("graded against the reference's recorded answers (public mode)")
                                  : tr("graded against the reference")) +
         (report.hidden.graded ? "; " + tr("hidden checks: {0}", {html(report.hidden.text())})
                               : std::string()) +
         "</p>\n";
    p += summary_table(report);
    for (const check_result& c : report.checks) p += check_section(c);
    if (!report.ignored_files.empty()) {
        p += "<h2>" + tr("Not used for grading") + "</h2>\n<ul>\n";
        for (const std::string& f : report.ignored_files) p += "<li>" + html(f) + "</li>\n";
        p += "</ul>\n";
    }
    return p + "</body>\n</html>\n";
}

namespace {

const check_result* find_check(const grade_report& report, const std::string& id) {
    for (const check_result& c : report.checks)
        if (c.id == id) return &c;
    return nullptr;
}

// The first report's result of check `id`, for what every report says alike (title, max points).
const check_result* first_check(const std::vector<class_row>& rows, const std::string& id) {
    for (const class_row& r : rows)
        if (const check_result* c = find_check(r.report, id)) return c;
    return nullptr;
}

// A check's title for the class's pages; its id when no report has the check.
std::string check_title(const std::vector<class_row>& rows, const std::string& id) {
    const check_result* c = first_check(rows, id);
    return c ? display::one_line(c->title) : id;
}

// A column of the class's table: a check and the hidden check graded from it, which
// core/hidden_checks.cpp names "<id>.hidden" (either may be missing), under the public check's title.
struct check_column {
    std::string base, public_id, hidden_id, title;
};

std::vector<check_column> check_columns(const std::vector<class_row>& rows,
                                        const std::vector<std::string>& ids) {
    const std::string mark = ".hidden";
    std::vector<check_column> columns;
    for (const std::string& id : ids) {
        const bool hidden = id.size() > mark.size() && id.ends_with(mark);
        const std::string base = hidden ? id.substr(0, id.size() - mark.size()) : id;
        auto column = std::find_if(columns.begin(), columns.end(),
                                   [&](const check_column& c) { return c.base == base; });
        if (column == columns.end()) column = columns.insert(columns.end(), check_column{base, "", "", ""});
        (hidden ? column->hidden_id : column->public_id) = id;
    }
    for (check_column& c : columns) {
        const check_result* shown = first_check(rows, c.public_id);
        if (!shown) shown = first_check(rows, c.hidden_id);
        c.title = shown ? display::one_line(shown->title) : c.base;
    }
    return columns;
}

// A title in a narrow heading: a short label ("Stage 1.", "Задание 1.", up to 32 bytes) on a line of
// its own, above "Static pose"; the text stays the title, the break is markup.
std::string heading_lines(const std::string& title) {
    const std::size_t number = title.find(". ");
    if (number == std::string::npos || number > 32) return html(title);
    return html(title.substr(0, number + 2)) + "<br>" + html(title.substr(number + 2));
}

// A check's points in its cell, coloured by its verdict, and all it says on hover; a dash where
// the check did not run.
std::string points_mark(const check_result* c, bool hidden) {
    const std::string frame = hidden ? " hidden" : "";
    if (!c) return "<span class=\"pt none" + frame + "\">-</span>";
    return "<span class=\"pt " + verdict_class(c->outcome) + frame + "\" title=\"" +
           html(display::one_line(c->title) + ": " + display::format_score(c->points, c->max_points) + ", " +
                verdict_words(c->outcome)) +
           "\">" + html(display::format_points(c->points)) + "</span>";
}

// failures.svg's size: room on the left for the longest title, and a bar for each check.
struct failures_picture {
    int label_width = 0, width = 0, height = 0;
};

failures_picture failures_size(const std::vector<class_row>& rows, const std::vector<std::string>& ids) {
    std::size_t longest = 0; // in characters: 12 px sans-serif averages under 8 px for both alphabets
    for (const std::string& id : ids) {
        const std::string title = check_title(rows, id);
        std::size_t characters = 0;
        for (std::string_view t = title; !t.empty(); ++characters)
            t.remove_prefix(std::max<std::size_t>(1, display::next_utf8(t).length));
        longest = std::max(longest, characters);
    }
    failures_picture f;
    f.label_width = std::max(100, static_cast<int>(8 * longest));
    f.width = f.label_width + 10 + 300 + 110;
    f.height = 30 + 24 * static_cast<int>(ids.size());
    return f;
}

} // namespace

std::string totals_histogram_svg(const std::vector<class_row>& rows) {
    std::vector<int> bins(10, 0);
    for (const class_row& r : rows) {
        const double share = r.report.max_points() > 0 ? r.report.points() / r.report.max_points() : 0;
        ++bins[std::clamp(static_cast<int>(share * 10), 0, 9)]; // full marks in the last tenth
    }
    const int most = std::max(1, *std::max_element(bins.begin(), bins.end()));
    const plot_box b{40, 20, 400, 200};
    std::string s = svg_start(460, 260, tr("How many students got each tenth of the points"));
    for (int k = 0; k < 10; ++k) {
        const double h = b.h * bins[k] / most, x = b.left + b.w * k / 10.0;
        s += "<rect x=\"" + fixed(x + 2, 1) + "\" y=\"" + fixed(b.top + b.h - h, 1) + "\" width=\"" +
             fixed(b.w / 10.0 - 4, 1) + "\" height=\"" + fixed(h, 1) + "\" fill=\"#5c8dd6\"/>\n";
        if (bins[k] > 0)
            s += "<text x=\"" + fixed(x + b.w / 20.0, 1) + "\" y=\"" + fixed(b.top + b.h - h - 4, 1) +
                 "\" text-anchor=\"middle\">" + std::to_string(bins[k]) + "</text>\n";
        s += "<text x=\"" + fixed(x + b.w / 20.0, 1) + "\" y=\"" + fixed(b.top + b.h + 16, 1) +
             "\" text-anchor=\"middle\">" + std::to_string(k * 10) + "%</text>\n";
    }
    s += "<line x1=\"" + fixed(b.left, 1) + "\" y1=\"" + fixed(b.top + b.h, 1) + "\" x2=\"" +
         fixed(b.left + b.w, 1) + "\" y2=\"" + fixed(b.top + b.h, 1) + "\" stroke=\"#333\"/>\n<text x=\"" +
         fixed(b.left + b.w / 2, 1) + "\" y=\"254\" text-anchor=\"middle\">" +
         tr("share of the points (each bar a tenth; 100% in the last)") + "</text>\n";
    return s + "</svg>\n";
}

std::string failure_shares_svg(const std::vector<class_row>& rows, const std::vector<std::string>& ids) {
    const failures_picture size = failures_size(rows, ids);
    const double bar_width = 300, left = size.label_width + 10;
    std::string s =
        svg_start(size.width, size.height, tr("The share of the class that did not pass each check"));
    for (std::size_t k = 0; k < ids.size(); ++k) {
        int failed = 0, graded = 0;
        for (const class_row& r : rows)
            if (const check_result* c = find_check(r.report, ids[k]))
                ++graded, failed += c->outcome == verdict::pass ? 0 : 1;
        const double share = graded == 0 ? 0 : static_cast<double>(failed) / graded, y = 10 + 24.0 * k;
        s +=
            "<text x=\"" + fixed(left - 8, 1) + "\" y=\"" + fixed(y + 14, 1) + "\" text-anchor=\"end\">" +
            html(check_title(rows, ids[k])) + "</text>\n<rect x=\"" + fixed(left, 1) + "\" y=\"" +
            fixed(y, 1) + "\" width=\"" + fixed(bar_width, 1) +
            "\" height=\"18\" fill=\"#eee\"/>\n<rect x=\"" + fixed(left, 1) + "\" y=\"" + fixed(y, 1) +
            "\" width=\"" + fixed(bar_width * share, 1) +
            "\" height=\"18\" fill=\"#d65c5c\"/>\n"
            "<text x=\"" +
            fixed(left + bar_width + 8, 1) + "\" y=\"" + fixed(y + 14, 1) + "\">" +
            tr("{0} of {1} ({2}%)", {std::to_string(failed), std::to_string(graded), fixed(100 * share, 0)}) +
            "</text>\n";
    }
    return s + "</svg>\n";
}

// The similarity check's pairs (grade --class … --similarity): each pair with its shares, and the
// passages the two share side by side, the longest first, each under the lines it spans.
std::string similarity_section(const class_similarity& found, const std::vector<class_row>& rows) {
    std::map<std::string, std::string> names; // a row's key: the student's name where it is known
    for (const class_row& r : rows) names[r.key] = r.name.empty() ? r.key : r.name;
    auto shown = [&](const std::string& key) { return names.count(key) ? names[key] : key; };
    auto student = [&](const std::string& key) {
        return "<a href=\"" + url_part(key) + "/report.html\">" + html(shown(key)) + "</a>";
    };
    const similarity_settings& s = found.settings;
    std::string p =
        "<section id=\"similarity\">\n<h2>" + tr("Similar submissions") + "</h2>\n<p class=\"meta\">" +
        html(tr("Every pair of the {0} submissions compared with {1}: stages.cpp and skinning.vert "
                "apart, the skeleton's code left out of both. A pair is listed when one of them has at "
                "least {2} % of its own code in the other (passages of {3} tokens and more, at least "
                "{4} in all).",
                {std::to_string(found.submissions), found.tool, std::to_string(s.threshold),
                 std::to_string(s.run_tokens), std::to_string(s.min_tokens)})) +
        "</p>\n";
    if (found.pairs.empty())
        return p + "<p class=\"none\">" + html(tr("No pair shares that much.")) + "</p>\n</section>\n";
    for (const similar_pair& pair : found.pairs) {
        p += "<details open>\n<summary><span class=\"share\">" + std::to_string(pair.share()) + " %</span> " +
             student(pair.a) + " — " + student(pair.b) + ", " + html(pair.file) + ": " +
             html(tr("{0} % of the first's own code is in the second's, {1} % of the second's in the first's",
                     {std::to_string(pair.a_share), std::to_string(pair.b_share)})) +
             "</summary>\n";
        for (const shared_passage& passage : pair.passages) {
            auto lines = [](int first, int last) {
                return first == last ? tr("line {0}", {std::to_string(first)})
                                     : tr("lines {0}–{1}", {std::to_string(first), std::to_string(last)});
            };
            p += "<table class=\"passage\"><tr><th>" + html(shown(pair.a)) + ", " +
                 html(lines(passage.a_first, passage.a_last)) + "</th><th>" + html(shown(pair.b)) + ", " +
                 html(lines(passage.b_first, passage.b_last)) + " (" +
                 html(plural(passage.tokens, "{0} token|{0} tokens")) + ")</th></tr>\n<tr><td><pre>" +
                 html(passage.a_text) + "</pre></td><td><pre>" + html(passage.b_text) +
                 "</pre></td></tr></table>\n";
        }
        p += "</details>\n";
    }
    return p + "</section>\n";
}

std::string class_index_page(const std::vector<class_row>& rows, const std::vector<std::string>& ids,
                             const class_similarity* similarity) {
    std::string p = page_start(tr("Class results"), "class-page");
    int passed = 0;
    for (const class_row& r : rows) passed += class_status(r.report) == "passed" ? 1 : 0;
    const failures_picture failures = failures_size(rows, ids);
    p += "<h1>" + tr("Class results") + "</h1>\n<p class=\"meta\">" +
         tr("{0}, {1} with every check passed.",
            {plural(static_cast<long long>(rows.size()), "{0} submissions|{0} submissions"),
             std::to_string(passed)}) +
         " " + tr("Click a column's heading to sort by it.") +
         "</p>\n<p class=\"pictures\"><img src=\"histogram.svg\" width=\"460\" height=\"260\" alt=\"" +
         tr("the totals' histogram") + "\"><img src=\"failures.svg\" width=\"" +
         std::to_string(failures.width) + "\" height=\"" + std::to_string(failures.height) + "\" alt=\"" +
         tr("the share of the class that failed each check") + "\"></p>\n";
    const std::vector<check_column> columns = check_columns(rows, ids);
    // Everyone's total out of the same most (as a class graded with one config is): said once, above.
    const bool one_max = !rows.empty() && std::all_of(rows.begin(), rows.end(), [&](const class_row& r) {
        return r.report.max_points() == rows[0].report.max_points();
    });
    const bool any_hidden = std::any_of(columns.begin(), columns.end(),
                                        [](const check_column& c) { return !c.hidden_id.empty(); });
    // The legend: the verdicts' colours, as the cells show them.
    p += "<p class=\"legend\">" + tr("Each check's points, coloured by its verdict:");
    for (verdict v : {verdict::pass, verdict::fail, verdict::not_implemented, verdict::error})
        p += " <span class=\"pt " + verdict_class(v) + "\">" + html(verdict_words(v)) + "</span>";
    p += std::string(any_hidden ? " " + tr("The hidden check's points are framed with dashes, after the "
                                           "public check's.")
                                : "") +
         " " + tr("Under each student who did not pass: the first check to fix.") + "</p>\n";

    p += "<table id=\"class\">\n<thead><tr><th class=\"sortable\" data-column=\"student\">" + tr("Student") +
         "</th><th class=\"sortable num\" data-column=\"points\">" + tr("Points") +
         (one_max ? "<br><span class=\"pt max\">" +
                        html(display::format_points(rows[0].report.max_points())) + "</span>"
                  : "") +
         "</th>";
    for (const check_column& c : columns) {
        std::string max, max_words; // the most points of each part, as the cells show theirs
        for (const std::string* id : {&c.public_id, &c.hidden_id})
            if (const check_result* check = first_check(rows, *id)) {
                const std::string points = display::format_points(check->max_points);
                max += "<span class=\"pt max" + std::string(id == &c.hidden_id ? " hidden" : "") + "\">" +
                       html(points) + "</span>";
                max_words += (max_words.empty() ? "" : " + ") + points;
            }
        p += "<th class=\"sortable check\" data-column=\"" + html(c.base) + "\" title=\"" +
             html(c.title + (max_words.empty() ? "" : ": " + max_words)) + "\"><span class=\"title\">" +
             heading_lines(c.title) + "</span>" + (max.empty() ? "" : "<br>" + max) + "</th>";
    }
    p += "<th class=\"sortable\" data-column=\"status\">" + tr("Status") + "</th></tr></thead>\n";
    for (const class_row& r : rows) {
        const std::string status = class_status(r.report), diagnosis = first_diagnosis(r.report);
        const std::string shown = r.name.empty() ? r.key : r.name;
        const char* tone = status == "passed" ? "pass" : status == "error" ? "error" : "fail";
        p += "<tbody class=\"row-" + std::string(tone) + "\"><tr><td class=\"student\"" +
             (diagnosis.empty() ? "" : " rowspan=\"2\"") + " data-name=\"" + html(shown) + "\"><a href=\"" +
             url_part(r.key) + "/report.html\">" + html(shown) + "</a>" +
             (r.name.empty() || r.id.empty() ? "" : " <span class=\"id\">" + html(r.id) + "</span>") +
             (r.late ? " <span class=\"late\">" + tr("(late)") + "</span>" : std::string()) +
             "</td><td class=\"num\" data-sort=\"" + fixed(r.report.points(), 4) + "\">" +
             html(one_max ? display::format_points(r.report.points())
                          : display::format_score(r.report.points(), r.report.max_points())) +
             "</td>";
        for (const check_column& c : columns) {
            double sum = 0;
            bool any = false;
            std::string cell;
            for (const std::string* id : {&c.public_id, &c.hidden_id}) {
                if (id->empty()) continue;
                const check_result* check = find_check(r.report, *id);
                cell += points_mark(check, id == &c.hidden_id);
                if (check) sum += check->points, any = true;
            }
            // A check not run sorts below zero.
            p += "<td class=\"check\" data-sort=\"" + (any ? fixed(sum, 4) : std::string("-1")) + "\">" +
                 (any ? cell : "-") + "</td>";
        }
        p += "<td class=\"status " + std::string(tone) + "\" data-sort=\"" +
             (status == "error"    ? "0"
              : status == "failed" ? "1"
                                   : "2") +
             "\">" + html(status_words(status)) + "</td></tr>\n";
        if (!diagnosis.empty())
            p += "<tr class=\"diagnosis\"><td colspan=\"" + std::to_string(columns.size() + 2) +
                 "\"><div title=\"" + html(diagnosis) + "\">" + html(diagnosis) + "</div></td></tr>\n";
        p += "</tbody>\n";
    }
    p += "</table>\n";
    // Sorting: each student's rows (a <tbody>) move together; numbers by their data-sort value, names
    // and words by the page language's collation (Ё beside Е, "10" after "9"); a second click reverses.
    // Without scripts, the rows stay in the order given.
    p += "<script>\n(function () {\n"
         "  var table = document.getElementById('class');\n"
         "  var lang = document.documentElement.lang;\n"
         "  var words = new Intl.Collator(lang, {numeric: true, sensitivity: 'base'});\n"
         "  var headings = table.tHead.querySelectorAll('th');\n"
         "  headings.forEach(function (th, column) {\n"
         "    th.addEventListener('click', function () {\n"
         "      var up = th.dataset.order !== 'up';\n"
         "      headings.forEach(function (h) { delete h.dataset.order; });\n"
         "      th.dataset.order = up ? 'up' : 'down';\n"
         "      function key(body) {\n"
         "        var c = body.rows[0].cells[column];\n"
         "        if (c.dataset.sort !== undefined) return parseFloat(c.dataset.sort);\n"
         "        return c.dataset.name || c.textContent;\n"
         "      }\n"
         "      var bodies = Array.from(table.tBodies);\n"
         "      bodies.sort(function (a, b) {\n"
         "        var x = key(a), y = key(b);\n"
         "        return (typeof x === 'number' ? x - y : words.compare(x, y)) * (up ? 1 : -1);\n"
         "      });\n"
         "      bodies.forEach(function (body) { table.appendChild(body); });\n"
         "    });\n"
         "  });\n"
         "  headings[0].click(); // by name at first: the folders came in the order of their bytes\n"
         "})();\n</script>\n";
    if (similarity) p += similarity_section(*similarity, rows);
    return p + "</body>\n</html>\n";
}

void write_student_html(const grade_report& report, const std::filesystem::path& out_dir,
                        const std::string& class_index) {
    for (const check_result& c : report.checks)
        if (!c.curve.x.empty()) write_file(out_dir / "easing.svg", easing_plot_svg(c.curve));
    write_file(out_dir / "report.html", student_page(report, class_index));
}

void write_class_html(const std::vector<class_row>& rows, const std::vector<std::string>& ids,
                      const std::filesystem::path& out_dir, const class_similarity* similarity) {
    write_file(out_dir / "histogram.svg", totals_histogram_svg(rows));
    write_file(out_dir / "failures.svg", failure_shares_svg(rows, ids));
    write_file(out_dir / "index.html", class_index_page(rows, ids, similarity));
}

} // namespace grader
