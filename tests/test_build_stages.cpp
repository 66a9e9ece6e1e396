// Compiling a submission: with stages.hpp precompiled where the source begins as the skeleton does,
// which must make the very same library as reading the header, keep the compiler's messages in
// the student's terms, and still refuse what a submission may not include.

#include "sandbox/sandbox.hpp"
#include "submission/build_stages.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using test_support::read_file;

TEST(PrecompiledHeader, OnlyWhenTheSourceBeginsWithTheSkeletonsInclude) {
    using grader::starts_with_stages_include;
    EXPECT_TRUE(starts_with_stages_include("#include \"stages.hpp\"\n"));
    EXPECT_TRUE(starts_with_stages_include(
        "// Stage 1...\n/* a\n block */\n\n  #  include   \"stages.hpp\"\nint x;"));
    EXPECT_FALSE(starts_with_stages_include("#define GLM_FORCE_SWIZZLE\n#include \"stages.hpp\"\n"));
    EXPECT_FALSE(starts_with_stages_include("#include <cmath>\n#include \"stages.hpp\"\n"));
    EXPECT_FALSE(starts_with_stages_include("#include \"stages.hpp.bak\"\n"));
    EXPECT_FALSE(starts_with_stages_include("int x;\n#include \"stages.hpp\"\n"));
    EXPECT_FALSE(starts_with_stages_include("/* never closed #include \"stages.hpp\""));
    EXPECT_FALSE(starts_with_stages_include(""));
}

class Build : public testing::Test {
  protected:
    // A folder of the test's own, made 0755 as a build's grader-cache is: the compiler runs as
    // another user when the grader is root.
    void SetUp() override { fs::permissions(dir_.path, fs::perms(0755)); }
    grader::stages_build build(const std::string& name, const std::string& source,
                               const grader::sandbox& box = box_) {
        const fs::path file = dir_.path / name / "stages.cpp";
        fs::create_directories(file.parent_path());
        std::ofstream(file) << source;
        return grader::build_stages(file, recipe_, dir_.path / "cache", limits_, box);
    }
    test_support::temp_folder dir_{"skinning-build"};
    grader::build_recipe recipe_ = grader::load_recipe(GRADER_RECIPE);
    grader::process_limits limits_{.wall_seconds = 120, .cpu_seconds = 120, .memory_bytes = 0};
    static inline const grader::sandbox box_{grader::sandbox_settings{}};
    // Without bubblewrap the compiler sees the whole machine: the dependency check must refuse.
    static inline const grader::sandbox open_box_{grader::sandbox_settings{.bubblewrap = false}};
};

TEST_F(Build, ThePrecompiledHeaderMakesTheSameLibrary) {
    const std::string reference = read_file(fs::path(SKINNING_SOURCE_DIR) / "reference/stages.cpp");
    ASSERT_TRUE(grader::starts_with_stages_include(reference));
    const grader::stages_build with = build("with", reference);
    ASSERT_TRUE(with.ok) << with.log;
    bool made = false;
    for (const auto& e : fs::directory_iterator(dir_.path / "cache"))
        made = made || fs::exists(e.path() / "stages_pch.hpp.gch");
    EXPECT_TRUE(made) << "no precompiled header in the cache";
    const grader::stages_build without = build("without", "#define NOT_PRECOMPILED 1\n" + reference);
    ASSERT_TRUE(without.ok) << without.log;
    EXPECT_EQ(read_file(with.library_dir / "libstages.so"), read_file(without.library_dir / "libstages.so"));
}

TEST_F(Build, MessagesAndRefusalsAreAsWithoutIt) {
    const grader::stages_build broken = build("broken", "#include \"stages.hpp\"\n\nint broken = ;\n");
    EXPECT_FALSE(broken.ok);
    EXPECT_NE(broken.log.find("stages.cpp:3:14: error"), std::string::npos) << broken.log;
    const fs::path reference = fs::path(SKINNING_SOURCE_DIR) / "reference/stages.cpp";
    // As root without bubblewrap the compiler opens the framework as the child's user: not from a
    // folder that user cannot enter, where the grader refuses before grading (test_sandbox).
    if (const std::string closed = open_box_.unreachable({SKINNING_SOURCE_DIR}); !closed.empty())
        GTEST_SKIP() << closed;
    const grader::stages_build foreign =
        build("foreign", "#include \"stages.hpp\"\n#include \"" + reference.string() + "\"\n", open_box_);
    EXPECT_FALSE(foreign.ok);
    EXPECT_NE(foreign.log.find("which is neither the framework's nor the system's"), std::string::npos)
        << foreign.log;
}

} // namespace
