#include "report/prairielearn_results.hpp"

#include "base/replace_file.hpp"
#include "messages/translate.hpp"
#include "report/check_text.hpp"
#include "report/display_text.hpp"
#include "report/json_output.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

namespace grader {
namespace {

using json = nlohmann::ordered_json;

std::string time_text(float t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", static_cast<double>(t));
    return text;
}

// The set times' pictures of the images check, as many as fit in `budget`.
json pictures(const check_result& check, const std::filesystem::path& dir, std::size_t& budget,
              int& left_out) {
    json images = json::array();
    for (const frame_picture& f : check.frames)
        for (const auto& [path, label] :
             {std::pair{f.reference, tr("reference at t = {0}", {time_text(f.time)})},
              {f.student, tr("your program at t = {0}", {time_text(f.time)})},
              {f.diff, tr("difference at t = {0}", {time_text(f.time)})}}) {
            const std::string png = path.empty() ? std::string() : read_whole_file(dir / path);
            const std::string url = "data:image/png;base64," + base64(png);
            if (png.empty() || url.size() > budget) {
                ++left_out;
                continue;
            }
            budget -= url.size();
            images.push_back({{"label", display::valid_utf8(label)}, {"url", url}});
        }
    return images;
}

} // namespace

std::string base64(std::string_view bytes) {
    static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k)
            v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[v >> (18 - 6 * k) & 63] : '=';
    }
    return out;
}

std::string prairielearn_results(const grade_report& report, const std::filesystem::path& report_dir,
                                 std::size_t image_budget) {
    json j;
    j["gradable"] = true;
    const double max = report.max_points();
    // PrairieLearn takes a score from 0 to 1: a bonus stage's points above the maximum are in the
    // message and the tests, not in the score.
    j["score"] = max > 0 ? json_points(std::min(1.0, report.points() / max)) : json(0);
    std::string message =
        tr("{0} of {1} points", {display::format_points(report.points()), display::format_points(max)});
    j["tests"] = json::array();
    int left_out = 0;
    for (const check_result& c : report.checks) {
        json t;
        t["name"] = display::valid_utf8(c.title);
        t["points"] = json_points(c.points);
        t["max_points"] = json_points(c.max_points);
        t["message"] = display::valid_utf8(check_summary(c));
        t["output"] = display::valid_utf8(check_output(c, !c.hidden || report.hidden.details));
        if (!c.frames.empty()) t["images"] = pictures(c, report_dir, image_budget, left_out);
        j["tests"].push_back(std::move(t));
    }
    if (left_out > 0)
        message += "\n" + plural(left_out, "{0} picture left out: PrairieLearn takes at most 1 MiB of "
                                           "results|{0} pictures left out: PrairieLearn takes at most 1 "
                                           "MiB of results");
    j["message"] = display::valid_utf8(message);
    return json_text(j, 2);
}

std::string prairielearn_not_gradable(const std::string& problem) {
    json j;
    j["gradable"] = false;
    const std::string text = display::valid_utf8(problem);
    j["message"] = text;
    j["format_errors"] = json::array({text});
    return json_text(j, 2);
}

} // namespace grader
