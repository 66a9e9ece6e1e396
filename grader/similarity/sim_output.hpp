#pragma once
// Reading what the similarity tester (Dick Grune's sim_c++ and sim_c, Debian's similarity-tester)
// prints: its runs (-n) and its percentages (-p). Pure functions over its text; file names are the
// ones it was given, which compare_submissions.cpp makes without spaces.

#include <string>
#include <string_view>
#include <vector>

namespace grader {

// "a.cpp: line 9-30 |b.cpp: line 12-33 [200]": a stretch of a that b also holds.
struct sim_run {
    std::string a_file;
    int a_first = 0, a_last = 0;
    std::string b_file;
    int b_first = 0, b_last = 0;
    int tokens = 0;
};

// "a.cpp consists for 85 % of b.cpp material": 85 % of a's tokens are found in b.
struct sim_share {
    std::string file, of_file;
    int percent = 0;
};

// The runs of `-n` output; the lines that are not runs (the files' list) are skipped.
std::vector<sim_run> parse_sim_runs(std::string_view text);

// The percentages of `-p` output.
std::vector<sim_share> parse_sim_shares(std::string_view text);

} // namespace grader
