// The similarity check of a class (similarity/): what the tester prints, read back; and the whole
// comparison, with the real sim_c++ and sim_c, on a disguised copy, on independent solutions of the
// same stages and on untouched skeletons, with and without the skeleton's code taken out.

#include "report/class_tables.hpp"
#include "report/html_report.hpp"
#include "sandbox/sandbox.hpp"
#include "similarity/compare_submissions.hpp"
#include "similarity/sim_output.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using grader::class_similarity;
using grader::compared_submission;

const fs::path source = SKINNING_SOURCE_DIR;

// sim 3.0.2's own lines, as it printed them for two files (-n, then -p).
TEST(SimOutput, RunsAndSharesAreReadAsTheTesterPrintsThem) {
    const auto runs =
        grader::parse_sim_runs("File t0.cpp: 542 tokens, 69 lines\n"
                               "File t1.cpp: 542 tokens, 69 lines\n"
                               "Total input: 2 files (2 new, 0 old), 1084 tokens\n\n"
                               "t0.cpp: line 9-69                       |t1.cpp: line 12-72 [542]\n\n"
                               "t1.cpp: line 38-38       |t0.cpp: line 39-39                  [25]\n");
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].a_file, "t0.cpp");
    EXPECT_EQ(runs[0].a_first, 9);
    EXPECT_EQ(runs[0].a_last, 69);
    EXPECT_EQ(runs[0].b_file, "t1.cpp");
    EXPECT_EQ(runs[0].b_first, 12);
    EXPECT_EQ(runs[0].b_last, 72);
    EXPECT_EQ(runs[0].tokens, 542);
    EXPECT_EQ(runs[1].a_first, 38);
    EXPECT_EQ(runs[1].tokens, 25);
    const auto shares = grader::parse_sim_shares("t0.cpp consists for 100 % of t1.cpp material\n"
                                                 "t1.cpp consists for 7 % of t0.cpp material\n"
                                                 "not a share\n");
    ASSERT_EQ(shares.size(), 2u);
    EXPECT_EQ(shares[0].file, "t0.cpp");
    EXPECT_EQ(shares[0].of_file, "t1.cpp");
    EXPECT_EQ(shares[0].percent, 100);
    EXPECT_EQ(shares[1].percent, 7);
    EXPECT_TRUE(grader::parse_sim_runs("").empty());
    EXPECT_TRUE(grader::parse_sim_shares("garbage [12]\n|x").empty());
}

compared_submission files_of(const std::string& key, const fs::path& folder) {
    return {key, folder / "stages.cpp", folder / "skinning.vert"};
}

const grader::similar_pair* find_pair(const class_similarity& found, const std::string& a,
                                      const std::string& b, const std::string& file) {
    for (const auto& p : found.pairs)
        if (p.file == file && ((p.a == a && p.b == b) || (p.a == b && p.b == a))) return &p;
    return nullptr;
}

class Similarity : public testing::Test {
  protected:
    void SetUp() override {
        if (!grader::similarity_tool_problem().empty()) GTEST_SKIP() << grader::similarity_tool_problem();
        const fs::path apart = source / "tests/submissions/written_apart";
        // An untouched skeleton twice, as two students who did nothing hand it in.
        const fs::path skeleton = dir.path / "skeleton";
        fs::create_directories(skeleton);
        fs::copy_file(source / "student/stages.cpp", skeleton / "stages.cpp");
        fs::copy_file(source / "shaders/skinning.vert", skeleton / "skinning.vert");
        submissions = {files_of("alice", apart / "ok_mat4"),
                       files_of("Борис", source / "tests/submissions/similarity/copied_ok_mat4"),
                       files_of("clara", apart / "ok_own_slerp"),
                       files_of("dan", skeleton),
                       files_of("eve", skeleton),
                       compared_submission{"fay", {}, {}}};
        settings.base_stages_cpp = (source / "student/stages.cpp").string();
        settings.base_vertex_shader = (source / "shaders/skinning.vert").string();
    }
    class_similarity compare() const {
        return grader::compare_submissions(submissions, settings, dir.path, grader::sandbox({}));
    }
    test_support::temp_folder dir{"skinning-similarity"};
    std::vector<compared_submission> submissions;
    grader::similarity_settings settings;
};

TEST_F(Similarity, FindsTheDisguisedCopyAndNotTheIndependentSolutions) {
    const class_similarity found = compare();
    EXPECT_EQ(found.submissions, 5u); // fay handed in nothing
    // The copy: renamed, reordered, its comments changed; both files.
    for (const char* file : {"stages.cpp", "skinning.vert"}) {
        const auto* copy = find_pair(found, "alice", "Борис", file);
        ASSERT_NE(copy, nullptr) << file;
        EXPECT_GE(copy->share(), 95) << file;
        ASSERT_FALSE(copy->passages.empty());
        const auto& longest = copy->passages.front();
        EXPECT_GE(longest.tokens, copy->passages.back().tokens);
        EXPECT_LE(longest.a_first, longest.a_last);
        EXPECT_FALSE(longest.a_text.empty());
        EXPECT_FALSE(longest.b_text.empty());
    }
    // alice is a, as the first of the class: her stage 1 is where Борис's is.
    const auto* copy = find_pair(found, "alice", "Борис", "stages.cpp");
    ASSERT_EQ(copy->a, "alice");
    bool stage1 = false;
    for (const auto& p : copy->passages)
        stage1 |= p.a_text.find("compose_pose") != std::string::npos &&
                  p.b_text.find("compose_pose") != std::string::npos;
    EXPECT_TRUE(stage1) << "no passage pairs the two compose_pose";
    // Two solutions written apart, and the skeleton with itself once its code is taken out: not listed.
    for (const auto& p : found.pairs) {
        EXPECT_TRUE((p.a == "alice" && p.b == "Борис") || (p.a == "Борис" && p.b == "alice"))
            << p.a << " and " << p.b << " listed for " << p.file << " at " << p.share() << " %";
    }
    EXPECT_EQ(found.pairs.size(), 2u);
}

TEST_F(Similarity, TheSkeletonsCodeCountsWhenNotTakenOut) {
    // Without a base, the two untouched skeletons are the same file: listed, as the given code is
    // what they share. (So the base is what keeps them out above.)
    settings.base_stages_cpp.clear();
    settings.base_vertex_shader.clear();
    const class_similarity found = compare();
    const auto* skeletons = find_pair(found, "dan", "eve", "skinning.vert");
    ASSERT_NE(skeletons, nullptr);
    EXPECT_EQ(skeletons->share(), 100);
    EXPECT_EQ(find_pair(found, "alice", "clara", "stages.cpp"), nullptr);
}

TEST_F(Similarity, TheThresholdDecides) {
    // As low as it goes: the few lines that any two solutions of the same stages share are listed.
    settings.threshold = 1;
    settings.min_tokens = 1;
    const class_similarity found = compare();
    const auto* apart = find_pair(found, "alice", "clara", "stages.cpp");
    ASSERT_NE(apart, nullptr);
    EXPECT_LT(apart->share(), 20) << "two solutions written apart";
    EXPECT_GT(found.pairs.size(), 2u);
    for (std::size_t i = 1; i < found.pairs.size(); ++i)
        EXPECT_GE(found.pairs[i - 1].share(), found.pairs[i].share()) << "not largest first";
}

// The reports of a pair: class.json's numbers and lines, the page's passages escaped as text.
TEST(SimilarityReports, TheClassPageAndClassJsonHoldThePairs) {
    class_similarity found;
    found.tool = "similarity-tester (sim_c++, sim_c)";
    found.submissions = 2;
    grader::similar_pair pair;
    pair.a = "alice";
    pair.b = "<b>ob";
    pair.file = "stages.cpp";
    pair.a_share = 97;
    pair.b_share = 90;
    pair.passages.push_back(
        {3, 9, 5, 11, 120, "for (int i = 0; i < n; ++i) {}\n", "for (int k = 0; k < m; ++k) {}\n"});
    found.pairs.push_back(pair);
    std::vector<grader::class_row> rows(2);
    rows[0].key = "alice";
    rows[0].name = "Алиса";
    rows[1].key = "<b>ob";
    const auto json = nlohmann::json::parse(grader::class_json(rows, &found));
    const auto& p = json["similarity"]["pairs"][0];
    EXPECT_EQ(p["share"], 97);
    EXPECT_EQ(p["b"], "<b>ob");
    EXPECT_EQ(p["passages"][0]["a_lines"], (nlohmann::json{3, 9}));
    EXPECT_EQ(p["passages"][0]["b_lines"], (nlohmann::json{5, 11}));
    EXPECT_EQ(json["similarity"]["threshold"], 80);
    EXPECT_FALSE(nlohmann::json::parse(grader::class_json(rows)).contains("similarity"));
    const std::string page = grader::class_index_page(rows, {"stage1"}, &found);
    EXPECT_NE(page.find("<section id=\"similarity\">"), std::string::npos);
    EXPECT_NE(page.find("Алиса"), std::string::npos) << "a student is shown by name";
    EXPECT_NE(page.find("i &lt; n"), std::string::npos) << "code is text, not markup";
    EXPECT_EQ(page.find("<b>ob"), std::string::npos) << "a folder's name is text, not markup";
    EXPECT_NE(page.find("lines 3–9"), std::string::npos);
    EXPECT_NE(page.find("120 tokens"), std::string::npos);
    EXPECT_EQ(grader::class_index_page(rows, {"stage1"}).find("id=\"similarity\""), std::string::npos);
}

} // namespace
