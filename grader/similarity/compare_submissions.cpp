#include "similarity/compare_submissions.hpp"

#include "base/grader_error.hpp"
#include "base/replace_file.hpp"
#include "base/scratch_name.hpp"
#include "messages/translate.hpp"
#include "similarity/sim_output.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <utility>

namespace grader {
namespace fs = std::filesystem;
namespace {

// A file larger than this is no student's stage code: it is left out of the comparison.
constexpr std::uintmax_t largest_file = 1u << 20;
// The base's passages are looked for down to this length: the given signatures are short.
constexpr int base_run_tokens = 12;
// What a pair's entry keeps of its passages, so that class.json stays small for a large class.
constexpr std::size_t most_passages = 20;

struct file_kind {
    const char* name;      // as the students know it
    const char* tester;    // sim_c++ for C++, sim_c for GLSL (C's syntax)
    const char* extension; // of the copies
};
const file_kind kinds[] = {{"stages.cpp", "sim_c++", ".cpp"}, {"skinning.vert", "sim_c", ".vert"}};

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::string joined(const std::vector<std::string>& lines, int first, int last) {
    std::string text;
    for (int n = std::max(first, 1); n <= last && n <= static_cast<int>(lines.size()); ++n)
        text += lines[static_cast<std::size_t>(n - 1)] + "\n";
    return text;
}

// Runs the tester in `scratch` on files there, its output into `output` there, and reads it.
std::string run_tester(const fs::path& tester, std::vector<std::string> args, const fs::path& scratch,
                       const char* output, const sandbox& box) {
    args.insert(args.begin(), {tester.string(), "-o", output});
    process_limits limits;
    limits.wall_seconds = 300;
    limits.cpu_seconds = 120;
    limits.memory_bytes = 2048u << 20;
    const child_outcome run = run_child(args, "", scratch, limits, {}, box.confine(scratch, {}));
    if (!run.started || run.timed_out || run.cpu_limit || run.exit_code != 0)
        throw grader_error(
            tr("the similarity tester {0} failed (exit code {1}{2}): {3}",
               {tester.string(), std::to_string(run.exit_code),
                run.signal ? ", signal " + std::to_string(run.signal) : std::string(), run.output}));
    return read_whole_file(scratch / output);
}

// Index of "t12.cpp" (or "s12.cpp"): 12; -1 for another name.
int index_of(const std::string& file) {
    if (file.size() < 2 || (file[0] != 't' && file[0] != 's')) return -1;
    const std::size_t dot = file.find('.');
    try {
        return std::stoi(file.substr(1, dot - 1));
    } catch (const std::exception&) {
        return -1;
    }
}

struct pair_found {
    int a_share = 0, b_share = 0, tokens = 0;
    std::vector<sim_run> runs; // a is the lower index
};

void compare_kind(const file_kind& kind, const std::vector<compared_submission>& submissions,
                  const similarity_settings& settings, const fs::path& scratch, const sandbox& box,
                  class_similarity& result) {
    const fs::path tester = find_on_path(kind.tester);
    const bool stages = std::string(kind.name) == "stages.cpp";
    std::vector<std::size_t> whose; // whose[i]: the submission of copy i
    std::vector<std::vector<std::string>> lines;
    std::vector<std::string> copies;
    for (std::size_t s = 0; s < submissions.size(); ++s) {
        const fs::path& file = stages ? submissions[s].stages_cpp : submissions[s].vertex_shader;
        std::error_code error;
        if (file.empty() || !fs::is_regular_file(file, error) || fs::file_size(file, error) > largest_file)
            continue;
        const std::string name = "s" + std::to_string(whose.size()) + kind.extension;
        const std::string text = read_whole_file(file);
        write_file(scratch / name, text);
        whose.push_back(s);
        lines.push_back(lines_of(text));
        copies.push_back(name);
    }
    if (whose.size() < 2) return;

    // The skeleton's code out: each line of a copy inside a passage the base also has.
    std::vector<std::set<int>> given(whose.size());
    const std::string base = stages ? settings.base_stages_cpp : settings.base_vertex_shader;
    std::error_code error;
    if (!base.empty() && fs::is_regular_file(base, error)) {
        const std::string base_name = std::string("base") + kind.extension;
        write_file(scratch / base_name, read_whole_file(base));
        std::vector<std::string> args{"-n", "-S", "-e", "-r", std::to_string(base_run_tokens)};
        args.insert(args.end(), copies.begin(), copies.end());
        args.insert(args.end(), {"/", base_name});
        for (const sim_run& run : parse_sim_runs(run_tester(tester, args, scratch, "base-runs.txt", box))) {
            const bool a_is_copy = run.b_file == base_name;
            const int i = index_of(a_is_copy ? run.a_file : run.b_file);
            if (i < 0 || i >= static_cast<int>(given.size())) continue;
            for (int n = a_is_copy ? run.a_first : run.b_first; n <= (a_is_copy ? run.a_last : run.b_last);
                 ++n)
                given[static_cast<std::size_t>(i)].insert(n);
        }
    }
    std::vector<std::string> own; // the copies with the given lines blank (numbered as before)
    for (std::size_t i = 0; i < whose.size(); ++i) {
        std::string text;
        for (std::size_t n = 0; n < lines[i].size(); ++n)
            text += (given[i].count(static_cast<int>(n + 1)) ? "" : lines[i][n]) + "\n";
        own.push_back("t" + std::to_string(i) + kind.extension);
        write_file(scratch / own.back(), text);
    }

    const std::string run_length = std::to_string(settings.run_tokens);
    std::vector<std::string> args{"-p", "-a", "-e", "-s", "-t", "1", "-r", run_length};
    args.insert(args.end(), own.begin(), own.end());
    std::map<std::pair<int, int>, pair_found> pairs;
    for (const sim_share& s : parse_sim_shares(run_tester(tester, args, scratch, "shares.txt", box))) {
        const int i = index_of(s.file), j = index_of(s.of_file);
        if (i < 0 || j < 0 || i == j) continue;
        pair_found& p = pairs[{std::min(i, j), std::max(i, j)}];
        (i < j ? p.a_share : p.b_share) = s.percent;
    }
    args = {"-n", "-e", "-s", "-r", run_length};
    args.insert(args.end(), own.begin(), own.end());
    for (sim_run run : parse_sim_runs(run_tester(tester, args, scratch, "runs.txt", box))) {
        int i = index_of(run.a_file), j = index_of(run.b_file);
        if (i < 0 || j < 0 || i == j) continue;
        if (i > j) {
            std::swap(i, j);
            std::swap(run.a_first, run.b_first);
            std::swap(run.a_last, run.b_last);
        }
        pair_found& p = pairs[{i, j}];
        p.tokens += run.tokens;
        p.runs.push_back(run);
    }

    for (auto& [indices, p] : pairs) {
        if (std::max(p.a_share, p.b_share) < settings.threshold || p.tokens < settings.min_tokens) continue;
        const auto [i, j] = indices;
        similar_pair pair;
        pair.a = submissions[whose[static_cast<std::size_t>(i)]].key;
        pair.b = submissions[whose[static_cast<std::size_t>(j)]].key;
        pair.file = kind.name;
        pair.a_share = p.a_share;
        pair.b_share = p.b_share;
        std::sort(p.runs.begin(), p.runs.end(), [](const sim_run& x, const sim_run& y) {
            return x.tokens != y.tokens ? x.tokens > y.tokens : x.a_first < y.a_first;
        });
        for (const sim_run& run : p.runs) {
            if (pair.passages.size() == most_passages) break;
            pair.passages.push_back({run.a_first, run.a_last, run.b_first, run.b_last, run.tokens,
                                     joined(lines[static_cast<std::size_t>(i)], run.a_first, run.a_last),
                                     joined(lines[static_cast<std::size_t>(j)], run.b_first, run.b_last)});
        }
        result.pairs.push_back(std::move(pair));
    }
}

} // namespace

std::string similarity_tool_problem() {
    std::vector<std::string> missing;
    for (const file_kind& kind : kinds)
        if (find_on_path(kind.tester).empty()) missing.push_back(kind.tester);
    if (missing.empty()) return {};
    return tr("--similarity needs the similarity tester's {0} on PATH (Debian's and Ubuntu's package "
              "similarity-tester: apt install similarity-tester)",
              {missing.size() == 2 ? missing[0] + ", " + missing[1] : missing[0]});
}

class_similarity compare_submissions(const std::vector<compared_submission>& submissions,
                                     const similarity_settings& settings, const fs::path& scratch_parent,
                                     const sandbox& box) {
    if (const std::string problem = similarity_tool_problem(); !problem.empty()) throw grader_error(problem);
    class_similarity result;
    result.tool = "similarity-tester (sim_c++, sim_c)";
    result.settings = settings;
    for (const compared_submission& s : submissions)
        result.submissions += !s.stages_cpp.empty() || !s.vertex_shader.empty() ? 1 : 0;
    for (const file_kind& kind : kinds) {
        // A folder just made for the tester, handed to its child and removed after.
        const fs::path scratch = scratch_parent / scratch_name("work");
        std::error_code error;
        fs::remove_all(scratch, error);
        fs::create_directories(scratch);
        try {
            compare_kind(kind, submissions, settings, scratch, box, result);
        } catch (...) {
            fs::remove_all(scratch, error);
            throw;
        }
        fs::remove_all(scratch, error);
    }
    std::stable_sort(result.pairs.begin(), result.pairs.end(),
                     [](const similar_pair& x, const similar_pair& y) { return x.share() > y.share(); });
    return result;
}

} // namespace grader
