// The sandbox around student code, on real programs (/bin/sh and friends) confined as the grader
// confines the runner: what such a child can see, write, reach and be.

#include "sandbox/sandbox.hpp"
#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
const fs::path source_dir = SKINNING_SOURCE_DIR;

struct folder : test_support::temp_folder {
    folder() : temp_folder("skinning-sandbox") {}
};

const grader::sandbox& box() {
    static const grader::sandbox the_box(grader::sandbox_settings{});
    return the_box;
}

// Runs a shell command confined in `work`, seeing `visible` besides the system.
grader::child_outcome confined(const std::string& command, const fs::path& work,
                               const std::vector<fs::path>& visible = {}) {
    grader::process_limits limits;
    limits.wall_seconds = 20;
    return grader::run_child({"/bin/sh", "-c", command}, "", work, limits, {}, box().confine(work, visible));
}

#define REQUIRE_BUBBLEWRAP()                                                                                 \
    if (!box().uses_bubblewrap())                                                                            \
    GTEST_SKIP() << "bubblewrap is not in force here: " << box().protections().back()

// The probe of bubblewrap runs in a folder of its own, not in the temporary folder it is made in.
TEST(Sandbox, GradingLeavesTheTemporaryFolderToItsOwner) {
    if (geteuid() != 0) GTEST_SKIP() << "children change user only when the grader is root";
    const folder shared;
    fs::permissions(shared.path, fs::perms::all | fs::perms::sticky_bit);
    fs::create_directories(shared.path / "submission");
    for (const char* file : {"stages.cpp", "skinning.vert"})
        fs::copy_file(source_dir / "reference" / file, shared.path / "submission" / file);
    const auto r = test_support::run_program(
        "TMPDIR=" + test_support::quoted(shared.path.string()) + " " + test_support::quoted(GRADE_PROGRAM) +
        " --no-hidden " + test_support::quoted((shared.path / "submission").string()) + " --out " +
        test_support::quoted((shared.path / "report").string()));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("cannot start"), std::string::npos) << r.output;
    struct stat after {};
    ASSERT_EQ(stat(shared.path.c_str(), &after), 0);
    EXPECT_EQ(after.st_uid, 0u) << "the temporary folder was handed to uid " << after.st_uid;
}

TEST(Sandbox, ReportsWhatIsInForce) {
    const auto lines = box().protections();
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[2].find("an unprivileged user") == 0, geteuid() == 0) << lines[2];
    EXPECT_EQ(lines[3].rfind("bubblewrap:", 0) == 0, box().uses_bubblewrap()) << lines[3];
}

TEST(Sandbox, ChildRunsAsAnotherUserWhenTheGraderIsRoot) {
    if (geteuid() != 0) GTEST_SKIP() << "the grader is not root here";
    const folder work;
    const auto outcome = confined("id -u", work.path);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    const int uid = std::stoi(outcome.output);
    EXPECT_GE(uid, 61000);
    EXPECT_LT(uid, 61100);
}

TEST(Sandbox, ChildSeesNothingOfTheProjectButWhatItIsGiven) {
    REQUIRE_BUBBLEWRAP();
    const folder work;
    EXPECT_NE(confined("cat " + (source_dir / "reference/stages.cpp").string(), work.path).exit_code, 0);
    EXPECT_NE(confined("ls " + source_dir.string() + "/grader", work.path).exit_code, 0);
    const auto given =
        confined("cat " + (source_dir / "README.md").string(), work.path, {source_dir / "README.md"});
    EXPECT_EQ(given.exit_code, 0) << given.output;
    // Given read-only.
    EXPECT_NE(
        confined("echo x >> " + (source_dir / "README.md").string(), work.path, {source_dir / "README.md"})
            .exit_code,
        0);
}

TEST(Sandbox, ChildWritesOnlyItsOwnFolder) {
    const folder work, elsewhere;
    fs::permissions(elsewhere.path, fs::perms(0777)); // even a folder anybody may write to
    const auto own = confined("echo mine > own.txt", work.path);
    EXPECT_EQ(own.exit_code, 0) << own.output;
    EXPECT_TRUE(fs::exists(work.path / "own.txt"));
    if (!box().uses_bubblewrap()) GTEST_SKIP() << "without bubblewrap a world-writable folder is writable";
    confined("echo theirs > " + (elsewhere.path / "theirs.txt").string(), work.path);
    EXPECT_FALSE(fs::exists(elsewhere.path / "theirs.txt"));
}

TEST(Sandbox, ChildHasNoNetworkOfOurs) {
    REQUIRE_BUBBLEWRAP();
    const folder work;
    const auto outcome = confined("readlink /proc/self/ns/net", work.path);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    EXPECT_NE(outcome.output, fs::read_symlink("/proc/self/ns/net").string() + "\n");
    // Not even the loopback device is up inside.
    EXPECT_EQ(confined("grep -q ' lo:' /proc/net/dev && ! grep -q ' eth' /proc/net/dev", work.path).exit_code,
              0);
}

// The shell gives up when fork fails (the process limit) or is killed at the wall clock: either
// way nothing it started may outlive it.
TEST(Sandbox, AForkLoopLeavesNothingBehind) {
    const folder work;
    grader::process_limits limits;
    limits.wall_seconds = 2;
    // A sleep this test alone starts (60.PID seconds): another run of it beside this one is not counted.
    const std::string sleep = "60." + std::to_string(::getpid());
    const auto outcome =
        grader::run_child({"/bin/sh", "-c", "while :; do sh -c 'sleep " + sleep + "' & done"}, "", work.path,
                          limits, {}, box().confine(work.path, {}));
    EXPECT_LT(outcome.seconds, 10.0);
    // Nothing of it is left running once the kills have been delivered, which may take a moment
    // on a loaded machine.
    std::string left;
    for (int i = 0; i < 50; ++i) {
        left = grader::run_child({"/bin/sh", "-c", "pgrep -f 'slee[p] " + sleep + "' || true"}, "", work.path,
                                 {})
                   .output;
        if (left.empty()) break;
        usleep(100000);
    }
    EXPECT_EQ(left, "") << "left running: " << left;
}

} // namespace
