#pragma once
// What the similarity check of a class found (grade --class … --similarity): for each file the
// students write (stages.cpp, skinning.vert), the pairs of submissions that share more of it than
// the threshold, once the skeleton's own code is taken out of both, with the passages they share.
// Plain data: made by compare_submissions.hpp, written by the class reports.

#include <string>
#include <vector>

namespace grader {

// One stretch of code that two submissions share, as lines of each (1-based, inclusive) and the
// text of those lines, so that the reports show both without reading the submissions again.
struct shared_passage {
    int a_first = 0, a_last = 0;
    int b_first = 0, b_last = 0;
    int tokens = 0; // how long it is in the similarity tester's units (C/C++ tokens)
    std::string a_text, b_text;
};

// Two submissions, by the class rows' keys, and how much of one file they share: a_share is the
// percentage of a's own code (the skeleton's left out) found in b, b_share the other way.
struct similar_pair {
    std::string a, b;
    std::string file; // "stages.cpp" or "skinning.vert"
    int a_share = 0, b_share = 0;
    std::vector<shared_passage> passages; // longest first
    int share() const { return a_share > b_share ? a_share : b_share; }
};

struct similarity_settings {
    int threshold = 80;  // a pair is listed when either share is at least this percentage
    int min_tokens = 40; // and their shared passages are at least this long: a few lines match by chance
    int run_tokens = 24; // the shortest passage counted (the tester's own default)
    // The skeleton's files, whose code every student was given: taken out before comparing.
    std::string base_stages_cpp, base_vertex_shader;
};

struct class_similarity {
    std::string tool; // the tester and its version, as it names itself
    similarity_settings settings;
    std::size_t submissions = 0;     // how many had files to compare
    std::vector<similar_pair> pairs; // the share's order, largest first
};

} // namespace grader
