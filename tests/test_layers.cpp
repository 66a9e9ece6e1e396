// The folders of framework/ and grader/ are layers: a file may include its own folder's headers and
// those of the layers below it, never one above. This test reads every source and holds that rule,
// so that what drives a grading (grading/) stays above the checks and the report writers it uses,
// and the framework knows nothing of the grader.

#include <gtest/gtest.h>

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Bottom first. framework/stages.hpp and grader/main.cpp sit at the top of their trees.
// third_party: others' headers the framework carries for systems that lack them (the Khronos GL
// headers), which include nothing of ours.
const std::vector<std::string> framework_layers = {"third_party", "math", "model", "gl", "app"};
const std::vector<std::string> grader_layers = {
    "messages",   // every sentence a student reads
    "base",       // files, fingerprints, the grader's error
    "runner",     // the child process and its wire protocol
    "sandbox",    // confining a child
    "submission", // finding and building a student's files
    "core",       // the config, what a grading finds, running tasks
    "images",     // comparing frames
    "checks",     // the six checks
    "golden",     // the reference's answers for public mode
    "instructor_only", // the mistake models' code: the stages' answers, left out of the student kit
    "intake",     // what a class folder holds
    "similarity", // which submissions of a class look copied
    "report",     // the report writers
    "grading",    // one submission, its hidden checks, a class: the top
};

struct include_line {
    fs::path file;
    int line;
    std::string target; // as written: "core/config.hpp"
};

std::vector<include_line> includes_of(const fs::path& file) {
    static const std::regex quoted(R"(^\s*#\s*include\s*"([^"]+)\")");
    std::vector<include_line> found;
    std::ifstream in(file);
    std::string text;
    for (int line = 1; std::getline(in, text); ++line)
        if (std::smatch m; std::regex_search(text, m, quoted)) found.push_back({file, line, m[1]});
    return found;
}

// The layer a path inside `tree` lies in ("" for a file at the tree's top), and its rank: the
// framework's layers below every grader layer.
struct layer_rank {
    std::string name;
    int rank = -1; // -1: not a layer (a file at the top of a tree, or a folder not listed)
};

layer_rank rank_of(const std::string& folder) {
    if (auto f = std::find(framework_layers.begin(), framework_layers.end(), folder);
        f != framework_layers.end())
        return {folder, static_cast<int>(f - framework_layers.begin())};
    if (auto g = std::find(grader_layers.begin(), grader_layers.end(), folder); g != grader_layers.end())
        return {folder, static_cast<int>(framework_layers.size() + (g - grader_layers.begin()))};
    return {folder, -1};
}

std::vector<fs::path> sources_under(const fs::path& tree) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(tree))
        if (entry.is_regular_file() &&
            (entry.path().extension() == ".cpp" || entry.path().extension() == ".hpp"))
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Every include in `tree` that points up, as "file:line: includes target (layer above)".
std::vector<std::string> upward_includes(const fs::path& tree) {
    std::vector<std::string> wrong;
    for (const fs::path& file : sources_under(tree)) {
        const fs::path inside = fs::relative(file, tree);
        if (std::distance(inside.begin(), inside.end()) < 2) continue; // the tree's top may use any layer
        const layer_rank from = rank_of(inside.begin()->string());
        for (const include_line& inc : includes_of(file)) {
            const auto slash = inc.target.find('/');
            if (slash == std::string::npos) continue; // beside the file, or the framework's stages.hpp
            const layer_rank to = rank_of(inc.target.substr(0, slash));
            if (to.rank < 0) continue;
            if (from.rank < 0 || to.rank > from.rank)
                wrong.push_back(inside.string() + ":" + std::to_string(inc.line) + ": " + from.name +
                                " includes " + inc.target + ", of the layer " + to.name + " above it");
        }
    }
    return wrong;
}

const fs::path source_dir = SKINNING_SOURCE_DIR;

TEST(Layers, EveryFolderOfTheGraderAndTheFrameworkIsALayer) {
    for (const fs::path& tree : {source_dir / "framework", source_dir / "grader"}) {
        for (const auto& entry : fs::directory_iterator(tree)) {
            const std::string folder = entry.path().filename().string();
            if (!entry.is_directory() || folder == "config" || folder == "shaders") continue; // no code
            EXPECT_GE(rank_of(folder).rank, 0)
                << folder << " is a folder of " << tree.filename()
                << " that tests/test_layers.cpp does not place among the layers";
        }
    }
}

TEST(Layers, EveryIncludePointsDown) {
    std::vector<std::string> wrong = upward_includes(source_dir / "framework");
    for (std::string& w : upward_includes(source_dir / "grader")) wrong.push_back(std::move(w));
    std::string listed;
    for (const std::string& w : wrong) listed += "\n  " + w;
    EXPECT_TRUE(wrong.empty()) << wrong.size() << " includes point up:" << listed;
}

// The rule above must see an upward include: written into a scratch tree, one is found.
TEST(Layers, AnIncludeThatPointsUpIsFound) {
    std::string name = (fs::temp_directory_path() / "test_layers_XXXXXX").string();
    ASSERT_NE(mkdtemp(name.data()), nullptr);
    const fs::path tree = name;
    fs::create_directories(tree / "core");
    std::ofstream(tree / "core" / "config.cpp")
        << "#include \"core/config.hpp\"\n#include \"report/console.hpp\"\n";
    const std::vector<std::string> wrong = upward_includes(tree);
    fs::remove_all(tree);
    ASSERT_EQ(wrong.size(), 1u);
    EXPECT_NE(wrong[0].find("core/config.cpp:2: core includes report/console.hpp"), std::string::npos)
        << wrong[0];
}

} // namespace
