// grade --watch, as a student runs it beside an editor: the grader started on a folder, the files
// saved the ways editors save them (vim's new file, VS Code's write in place, CLion's rename of a
// temporary file), and what it prints read as it prints it; then Ctrl-C, after which none of its
// processes and none of its scratch folders may be left.

#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test_support::read_file;

const fs::path source = SKINNING_SOURCE_DIR;

// The grader started with `args` (through the shell), its output read as it comes.
class running_grader {
  public:
    explicit running_grader(const std::string& command) {
        int fds[2];
        if (pipe(fds) != 0) throw std::runtime_error("pipe");
        pid_ = fork();
        if (pid_ == 0) {
            setpgid(0, 0);
            dup2(fds[1], 1);
            dup2(fds[1], 2);
            close(fds[0]);
            close(fds[1]);
            execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        out_ = fds[0];
        fcntl(out_, F_SETFL, O_NONBLOCK);
    }
    ~running_grader() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
        close(out_);
    }
    pid_t pid() const { return pid_; }
    // Reads until `text` has appeared `count` times in all the output, or `limit` has passed.
    bool wait_for(const std::string& text, int count = 1, std::chrono::seconds limit = 120s) {
        const auto end = std::chrono::steady_clock::now() + limit;
        while (occurrences(text) < count) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
            if (left.count() <= 0 || read_some(static_cast<int>(std::min<long long>(left.count(), 200))) == 0)
                break;
        }
        return occurrences(text) >= count;
    }
    int occurrences(const std::string& text) const {
        int n = 0;
        for (std::size_t at = 0; (at = output_.find(text, at)) != std::string::npos; at += text.size()) ++n;
        return n;
    }
    // Waits for it to end: its exit code, or 128 + the signal that ended it.
    int wait_exit(std::chrono::seconds limit) {
        const auto end = std::chrono::steady_clock::now() + limit;
        int status = 0;
        while (waitpid(pid_, &status, WNOHANG) == 0) {
            if (std::chrono::steady_clock::now() > end) return -1;
            read_some(20);
        }
        exited_ = true;
        while (read_some(100) == 1) {
        } // what is left in the pipe
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    const std::string& output() const { return output_; }

  private:
    // Waits up to `ms` for output and keeps what came: 1 when some came, 0 when the pipe is
    // closed, -1 when nothing came.
    int read_some(int ms) {
        pollfd p{out_, POLLIN, 0};
        if (poll(&p, 1, ms) <= 0) return -1;
        char chunk[4096];
        const ssize_t n = read(out_, chunk, sizeof chunk);
        if (n > 0) output_.append(chunk, static_cast<std::size_t>(n));
        return n > 0 ? 1 : n == 0 ? 0 : -1;
    }
    pid_t pid_ = -1;
    int out_ = -1;
    bool exited_ = false;
    std::string output_;
};

// A process as /proc shows it: its parent and when it started (a pid can be taken again).
struct process_entry {
    pid_t parent = 0;
    unsigned long long started = 0;
    char state = '?'; // 'Z': ended, not yet reaped (an orphan waits for init: not running)
};
std::optional<process_entry> process(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) return std::nullopt;
    std::istringstream fields(text.substr(close + 2));
    std::string field;
    process_entry e;
    for (int k = 3; fields >> field; ++k) {
        if (k == 3) e.state = field[0];
        if (k == 4) e.parent = std::stoi(field);
        if (k == 22) e.started = std::stoull(field);
    }
    return e;
}

// Every process below `root` now, with its start time.
std::map<pid_t, unsigned long long> descendants(pid_t root) {
    std::map<pid_t, process_entry> all;
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        if (auto p = process(std::stoi(name))) all[std::stoi(name)] = *p;
    }
    std::map<pid_t, unsigned long long> below;
    for (bool grew = true; grew;) {
        grew = false;
        for (const auto& [pid, e] : all)
            if ((e.parent == root || below.count(e.parent)) && !below.count(pid))
                below[pid] = e.started, grew = true;
    }
    return below;
}

// Saved as vim saves: the old file moved away, a new one written.
void save_as_vim(const fs::path& file, const std::string& text) {
    fs::rename(file, file.string() + "~");
    std::ofstream(file, std::ios::binary) << text;
    fs::remove(file.string() + "~");
}
// As VS Code saves: the same file truncated and written.
void save_in_place(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}
// As CLion's safe write: a temporary file beside it, renamed over it.
void save_by_rename(const fs::path& file, const std::string& text) {
    const fs::path temporary = file.parent_path() / (file.filename().string() + "___jb_tmp___");
    std::ofstream(temporary, std::ios::binary) << text;
    fs::rename(temporary, file);
}

std::vector<std::string> own_scratch(pid_t pid) {
    std::vector<std::string> left;
    for (const auto& entry : fs::directory_iterator(GRADER_CACHE_DIR)) {
        const std::string name = entry.path().filename().string();
        if (name.find("-" + std::to_string(pid) + "-") != std::string::npos) left.push_back(name);
    }
    return left;
}

TEST(Watch, EachSaveIsGradedAgainWithWhatChangedAndCtrlCLeavesNothing) {
    const test_support::temp_folder dir("skinning-watch");
    const fs::path work = dir.path / "work";
    fs::create_directories(work);
    const std::string right = read_file(source / "reference/stages.cpp"),
                      skeleton = read_file(source / "student/stages.cpp"),
                      shader = read_file(source / "reference/skinning.vert");
    std::ofstream(work / "stages.cpp") << right;
    std::ofstream(work / "skinning.vert") << shader;
    running_grader g(test_support::quoted(GRADE_PROGRAM) + " --watch --no-hidden --no-colour " +
                     test_support::quoted(work.string()) + " --out " +
                     test_support::quoted((dir.path / "out").string()));
    ASSERT_TRUE(g.wait_for("Watching stages.cpp, skinning.vert: each save grades again (Ctrl-C to stop)"))
        << g.output();
    EXPECT_NE(g.output().find("Total: 100/100"), std::string::npos) << g.output();
    EXPECT_TRUE(fs::exists(dir.path / "out/report.json"));

    // vim: the skeleton's stages (every stage function not implemented).
    save_as_vim(work / "stages.cpp", skeleton);
    ASSERT_TRUE(g.wait_for("Total: 100/100 → ", 1)) << g.output();
    EXPECT_NE(g.output().find("Stage 1. Static pose: no longer passes (0/20): not implemented yet"),
              std::string::npos)
        << g.output();
    // VS Code: the same text again changes nothing, so it is not graded again; then the answer back.
    save_in_place(work / "stages.cpp", skeleton);
    std::this_thread::sleep_for(500ms);
    save_in_place(work / "stages.cpp", right);
    ASSERT_TRUE(g.wait_for("→ 100/100", 1)) << g.output();
    EXPECT_EQ(g.occurrences("Graded again"), 2) << g.output();
    EXPECT_NE(g.output().find("Stage 1. Static pose: passes now (20/20)"), std::string::npos) << g.output();
    // CLion: the shader, a comment added.
    save_by_rename(work / "skinning.vert", shader + "\n// a comment only\n");
    ASSERT_TRUE(g.wait_for("No change: 100/100", 1)) << "a comment changes no verdict:\n" << g.output();

    // Ctrl-C while a grading runs: the grader, its compiler, its runners all end; no scratch left.
    save_as_vim(work / "stages.cpp", skeleton + "\n// once more\n");
    std::map<pid_t, unsigned long long> children;
    for (int k = 0; k < 400 && children.empty(); ++k) {
        std::this_thread::sleep_for(10ms);
        children = descendants(g.pid());
    }
    ASSERT_FALSE(children.empty()) << "no grading started after the save:\n" << g.output();
    kill(g.pid(), SIGINT);
    EXPECT_EQ(g.wait_exit(30s), 128 + SIGINT) << g.output();
    EXPECT_NE(g.output().find("Stopped watching."), std::string::npos) << g.output();
    std::this_thread::sleep_for(1s);
    for (const auto& [pid, started] : children) {
        const auto still = process(pid);
        if (!still || still->started != started || still->state == 'Z') continue;
        // The image service is every grading's, not this one's: it stays for the next (grader/README.md).
        const std::string program = read_file("/proc/" + std::to_string(pid) + "/cmdline");
        if (program.find("grader_image_service") != std::string::npos) continue;
        ADD_FAILURE() << "process " << pid << " outlived the grader: " << program;
    }
    EXPECT_EQ(own_scratch(g.pid()), std::vector<std::string>{});
}

TEST(Watch, OnATerminalTheReportIsRedrawnWithTheChanges) {
    const test_support::temp_folder dir("skinning-watch-tty");
    const fs::path work = dir.path / "work";
    fs::create_directories(work);
    std::ofstream(work / "stages.cpp") << read_file(source / "reference/stages.cpp");
    std::ofstream(work / "skinning.vert") << read_file(source / "reference/skinning.vert");
    // script(1) gives the grader a terminal; its output is what the terminal was sent.
    running_grader g("script -qfec " +
                     test_support::quoted(test_support::quoted(GRADE_PROGRAM) + " --watch --no-hidden " +
                                          test_support::quoted(work.string()) + " --out " +
                                          test_support::quoted((dir.path / "out").string())) +
                     " /dev/null");
    ASSERT_TRUE(g.wait_for("(Ctrl-C to stop)")) << g.output();
    save_in_place(work / "stages.cpp", read_file(source / "student/stages.cpp"));
    ASSERT_TRUE(g.wait_for("(Ctrl-C to stop)", 2)) << g.output();
    const std::string after = g.output().substr(g.output().rfind("\x1b[H\x1b[2J"));
    EXPECT_NE(after.find("Since the last grading"), std::string::npos) << g.output();
    EXPECT_NE(after.find("no longer passes"), std::string::npos) << after;
    EXPECT_NE(after.find("Stage 1. Static pose"), std::string::npos) << "the whole report, redrawn:\n"
                                                                     << after;
    const auto below = descendants(g.pid());
    for (const auto& [pid, started] : below) kill(pid, SIGTERM); // the terminal closed
    EXPECT_GE(g.wait_exit(30s), 0) << g.output();
}

TEST(Watch, IsRefusedWithAClassOrAPlatformsResults) {
    for (const char* wrong :
         {" --watch --class .", " --watch --score-line", " --watch --write-golden x.golden"}) {
        const auto r = test_support::run_program(test_support::quoted(GRADE_PROGRAM) + wrong);
        EXPECT_EQ(r.exit_code, 2) << wrong << "\n" << r.output;
        EXPECT_NE(r.output.find("--watch grades one submission"), std::string::npos) << r.output;
    }
}

} // namespace
