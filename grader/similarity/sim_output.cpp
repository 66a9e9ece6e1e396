#include "similarity/sim_output.hpp"

#include <regex>
#include <string>

namespace grader {
namespace {

// Each line of `text`, without its end.
template <typename Each> void for_each_line(std::string_view text, Each each) {
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        each(std::string(text.substr(0, end)));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
}

} // namespace

std::vector<sim_run> parse_sim_runs(std::string_view text) {
    // A single line is "line 7-7" in sim 3, "line 7" in some older versions.
    static const std::regex run(
        R"(^(\S+): line (\d+)(?:-(\d+))?\s*\|(\S+): line (\d+)(?:-(\d+))?\s*\[(\d+)\]\s*$)");
    std::vector<sim_run> runs;
    for_each_line(text, [&](const std::string& line) {
        std::smatch m;
        if (!std::regex_match(line, m, run)) return;
        sim_run r;
        r.a_file = m[1];
        r.a_first = std::stoi(m[2]);
        r.a_last = m[3].matched ? std::stoi(m[3]) : r.a_first;
        r.b_file = m[4];
        r.b_first = std::stoi(m[5]);
        r.b_last = m[6].matched ? std::stoi(m[6]) : r.b_first;
        r.tokens = std::stoi(m[7]);
        runs.push_back(r);
    });
    return runs;
}

std::vector<sim_share> parse_sim_shares(std::string_view text) {
    static const std::regex share(R"(^(\S+) consists for (\d+) % of (\S+) material\s*$)");
    std::vector<sim_share> shares;
    for_each_line(text, [&](const std::string& line) {
        std::smatch m;
        if (std::regex_match(line, m, share)) shares.push_back({m[1], m[3], std::stoi(m[2])});
    });
    return shares;
}

} // namespace grader
