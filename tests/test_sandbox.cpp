// The sandbox around student code, on real programs (/bin/sh and friends) confined as the grader
// confines the runner: what such a child can see, write, reach and be.

#include "sandbox/sandbox.hpp"
#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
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

#define REQUIRE_ROOT()                                                                                       \
    if (geteuid() != 0) GTEST_SKIP() << "the children change user only when the grader is root"

// Root's home is 0700, so is every mktemp -d folder: a child of another user gets what it is given
// there all the same (bubblewrap binds it as root), and a working folder there too.
TEST(Sandbox, ChildReachesWhatItIsGivenInAFolderClosedToOthers) {
    REQUIRE_ROOT();
    REQUIRE_BUBBLEWRAP();
    const folder closed; // 0700, root's
    fs::create_directories(closed.path / "inner/work");
    std::ofstream(closed.path / "inner/given.txt") << "given\n";
    const fs::path work = closed.path / "inner/work";
    const auto outcome =
        confined("cat " + (closed.path / "inner/given.txt").string() + " && echo mine > own.txt", work,
                 {closed.path / "inner/given.txt"});
    EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
    EXPECT_EQ(outcome.output, "given\n");
    EXPECT_TRUE(fs::exists(work / "own.txt"));
    // The folders above it are made for the child: it passes through them, and sees nothing else.
    const auto above =
        confined("ls -A " + closed.path.string() + " && ls -A " + (closed.path / "inner").string(), work,
                 {closed.path / "inner/given.txt"});
    EXPECT_EQ(above.exit_code, 0) << above.output;
    EXPECT_EQ(above.output, "inner\ngiven.txt\nwork\n");
}

// Bubblewrap makes its folders as root: none that the child may write to may be root's but the
// devices and a /tmp like every /tmp (sticky), or the child could leave there what root later trusts.
TEST(Sandbox, NothingTheChildMayWriteIsRoots) {
    REQUIRE_ROOT();
    REQUIRE_BUBBLEWRAP();
    const folder work;
    const auto outcome = confined(
        // /dev apart: its devices are bound over plain files, which is what find sees of them.
        "find / \\( -path /proc -o -path /sys -o -path /dev \\) -prune -o -writable -user 0 ! -type l -print "
        "2>/dev/null; find /dev -writable -user 0 -type d; stat -c %a /tmp /dev/shm; id -u; stat -c %u .",
        work.path);
    ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
    std::istringstream lines(outcome.output);
    std::string writable, writable_in_dev, tmp_mode, shm_mode, uid, owner;
    for (std::string* line : {&writable, &writable_in_dev, &tmp_mode, &shm_mode, &uid, &owner})
        std::getline(lines, *line);
    EXPECT_EQ(writable, "/tmp") << outcome.output;
    EXPECT_EQ(writable_in_dev, "/dev/shm") << outcome.output;
    EXPECT_EQ(tmp_mode, "1777") << outcome.output;
    EXPECT_EQ(shm_mode, "1777") << outcome.output;
    EXPECT_EQ(owner, uid) << "the working folder is not the child's";
    EXPECT_NE(uid, "0");
}

// Without bubblewrap the child opens what it needs with its own user's rights: before grading the
// sandbox names the folder in its way, and what to change.
TEST(Sandbox, NamesTheFolderTheChildsUserCannotPass) {
    REQUIRE_ROOT();
    const grader::sandbox open_box(grader::sandbox_settings{.bubblewrap = false});
    const folder closed, open;
    fs::permissions(open.path, fs::perms(0755));
    for (const folder* f : {&closed, &open}) {
        fs::create_directories(f->path / "inner");
        std::ofstream(f->path / "inner/file.txt") << "x\n";
    }
    const std::string problem =
        open_box.unreachable({open.path / "inner/file.txt", closed.path / "inner/file.txt"});
    EXPECT_NE(problem.find("cannot reach " + (closed.path / "inner/file.txt").string() + ": " +
                           closed.path.string() + " (owner uid 0, mode 0700)"),
              std::string::npos)
        << problem;
    EXPECT_NE(problem.find("chmod o+x " + closed.path.string()), std::string::npos) << problem;
    EXPECT_NE(problem.find("turn bubblewrap on"), std::string::npos) << problem;
    EXPECT_EQ(open_box.unreachable({open.path / "inner/file.txt", open.path / "missing"}), "");
    // A file that others may not read is named itself.
    fs::permissions(open.path / "inner/file.txt", fs::perms(0600));
    EXPECT_NE(open_box.unreachable({open.path / "inner/file.txt"}).find("chmod o+r"), std::string::npos);
    // Bubblewrap started as root binds it for the child: nothing to say.
    if (box().uses_bubblewrap() && confined("id -u", closed.path).exit_code == 0) {
        EXPECT_EQ(box().unreachable({closed.path / "inner/file.txt"}), "");
    }
}

// What an earlier child of the same user left running outside its process group ends when the
// next child of that user starts; nothing of root's does (kill(-1) as root would end them all).
TEST(Sandbox, LeftoversOfTheChildsUserEndButNothingOfRoots) {
    REQUIRE_ROOT();
    const folder work;
    const grader::confinement jail = box().confine(work.path, {});
    grader::confinement direct = jail; // the same user, outside bubblewrap, whose process tree would end it
    direct.wrapper.clear();
    direct.wrapper_becomes_user = false;
    const pid_t roots = fork();
    if (roots == 0) {
        execl("/bin/sleep", "sleep", "31", static_cast<char*>(nullptr));
        _exit(127);
    }
    ASSERT_GT(roots, 0);
    grader::process_limits limits;
    limits.wall_seconds = 20;
    // Waits until the leftover is in a session of its own, past the kill of its group.
    grader::run_child({"/bin/sh", "-c",
                       "setsid sh -c ': > started; exec sleep 32' </dev/null >/dev/null 2>&1 3>&- & "
                       "while [ ! -e started ]; do sleep 0.01; done"},
                      "", work.path, limits, {}, direct);
    const std::string uid = std::to_string(jail.user_id);
    auto left = [&] {
        return grader::run_child({"/bin/sh", "-c", "pgrep -u " + uid + " -f 'slee[p] 32' || true"}, "", "/",
                                 {})
            .output;
    };
    EXPECT_NE(left(), "") << "the leftover did not start: nothing to test";
    const auto next = grader::run_child({"/bin/true"}, "", work.path, limits, {}, jail);
    EXPECT_EQ(next.exit_code, 0) << next.output;
    std::string still;
    for (int i = 0; i < 50 && !(still = left()).empty(); ++i) usleep(100000);
    EXPECT_EQ(still, "") << "left running as uid " << uid;
    int status = 0;
    EXPECT_EQ(waitpid(roots, &status, WNOHANG), 0) << "root's process was killed";
    kill(roots, SIGKILL);
    waitpid(roots, &status, 0);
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
