#include "grading/watch.hpp"

#include "base/fingerprint.hpp"
#include "base/grader_error.hpp"
#include "base/local_time.hpp"
#include "messages/translate.hpp"
#include "report/console.hpp"
#include "report/display_text.hpp"
#include "report/html_report.hpp"
#include "report/report_changes.hpp"
#include "report/report_files.hpp"
#include "sandbox/child_process.hpp"

#include <chrono>
#include <csignal>
#include <cstring>
#include <optional>
#include <set>

#include <fcntl.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

namespace grader {
namespace fs = std::filesystem;
namespace {

// The signal that ends the watch, and the pipe that wakes its loop: set in the handler, which may
// only call async-signal-safe functions (stop_children is one).
volatile std::sig_atomic_t stop_signal = 0;
int wake_fd = -1;

extern "C" void stop_watching(int signal) {
    stop_signal = signal;
    stop_children(); // a grading under way ends at once
    if (wake_fd >= 0) {
        const char byte = 1;
        [[maybe_unused]] const auto ignored = ::write(wake_fd, &byte, 1);
    }
}

void on_signals(void (*handler)(int)) {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction action {};
        action.sa_handler = handler;
        action.sa_flags = SA_RESETHAND; // a second Ctrl-C ends the grader at once
        sigemptyset(&action.sa_mask);
        sigaction(s, &action, nullptr);
    }
}

std::string clock_time() {
    return local_time("%H:%M:%S");
}

std::string fingerprint_of(const submission& work) {
    fingerprint f;
    f.add_file(work.stages_cpp).add_file(work.vertex_shader);
    if (!work.dq_shader.empty()) f.add_file(work.dq_shader);
    return f.hex();
}

// The folders to watch and the names in them that count.
struct watched {
    int fd = -1;
    std::set<std::string> names;
    ~watched() {
        if (fd >= 0) ::close(fd);
    }
};

void watch_folders(watched& w, const submission& work) {
    w.fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (w.fd < 0)
        throw grader_error(tr("--watch: cannot watch files here (inotify): {0}", {std::strerror(errno)}));
    for (const fs::path& file : {work.stages_cpp, work.vertex_shader}) {
        w.names.insert(file.filename().string());
        // A save that writes in place closes the file; one that writes another file renames it over
        // this one (or makes it anew after moving this one away).
        if (inotify_add_watch(w.fd, file.parent_path().c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE) < 0)
            throw grader_error(
                tr("--watch: cannot watch {0}: {1}", {file.parent_path().string(), std::strerror(errno)}));
    }
    w.names.insert(dq_shader_file); // stage 6's, beside skinning.vert, whether it is there yet or not
}

// Reads the events there are; true when one of them names a watched file.
bool drain(const watched& w) {
    bool saved = false;
    alignas(inotify_event) char buffer[16384];
    for (ssize_t n; (n = ::read(w.fd, buffer, sizeof buffer)) > 0;)
        for (char* at = buffer; at < buffer + n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(at);
            if (event->len > 0 && w.names.count(event->name)) saved = true;
            at += sizeof(inotify_event) + event->len;
        }
    return saved;
}

// Waits for a save of a watched file, then for the editor to be done (no event for a moment: a
// save through a rename is several). False when a signal came first.
bool wait_for_save(const watched& w, int wake) {
    bool saved = false;
    for (;;) {
        pollfd fds[2] = {{w.fd, POLLIN, 0}, {wake, POLLIN, 0}};
        const int ready = ::poll(fds, 2, saved ? 150 : -1);
        if (stop_signal) return false;
        if (ready < 0 && errno == EINTR) continue;
        if (ready == 0) return true; // quiet since the save
        if (fds[0].revents & POLLIN) saved = drain(w) || saved;
    }
}

} // namespace

int watch_and_grade(grade_request request, const std::function<submission()>& find_work,
                    const watch_settings& settings, std::ostream& out) {
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC | O_NONBLOCK) != 0)
        throw grader_error(tr("--watch: cannot make a pipe: {0}", {std::strerror(errno)}));
    wake_fd = pipe_fds[1];
    on_signals(stop_watching);

    watched w;
    watch_folders(w, request.work);
    const std::string files =
        request.work.stages_cpp.filename().string() + ", " + request.work.vertex_shader.filename().string();
    std::optional<grade_report> last;
    std::string last_files;
    for (bool first = true; !stop_signal; first = false) {
        if (!first) {
            if (!wait_for_save(w, pipe_fds[0])) break;
            try {
                request.work = find_work();
            } catch (const grader_error& e) {
                out << tr("Not graded ({0}): {1}", {clock_time(), e.what()}) << std::endl;
                continue; // an editor between moving a file away and writing it anew
            }
        }
        const std::string files_now = fingerprint_of(request.work);
        if (!first && files_now == last_files) continue; // saved as it was
        last_files = files_now;
        if (settings.terminal && !first) out << "\x1b[H\x1b[2J" << tr("Grading again…") << std::flush;
        grade_report report;
        try {
            report = grade(request);
        } catch (const grader_error& e) {
            if (stop_signal) break;
            out << tr("The grader could not grade ({0}): {1}", {clock_time(), e.what()}) << std::endl;
            continue;
        }
        if (stop_signal) break; // its children were killed: not the student's result
        write_reports(report, request.out_dir);
        if (settings.html) write_student_html(report, request.out_dir);
        const std::vector<std::string> changes =
            last ? report_changes(*last, report) : std::vector<std::string>{};
        if (settings.terminal) {
            out << "\x1b[H\x1b[2J";
            write_console(out, report, settings.colour);
            if (last) {
                out << "\n" << tr("Since the last grading ({0}):", {clock_time()}) << "\n";
                for (const std::string& line : changes) out << "  " << line << "\n";
            }
            out << "\n" << tr("Watching {0}: each save grades again (Ctrl-C to stop)", {files}) << std::endl;
        } else if (!last) {
            write_console(out, report, false);
            out << tr("Watching {0}: each save grades again (Ctrl-C to stop)", {files}) << std::endl;
        } else {
            out << tr("Graded again ({0}):", {clock_time()}) << "\n";
            for (const std::string& line : changes) out << "  " << line << "\n";
            out << std::flush;
        }
        last = std::move(report);
    }
    remove_own_scratch(request.cache_dir);
    on_signals(SIG_DFL);
    wake_fd = -1;
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    out << tr("Stopped watching.") << std::endl;
    return 128 + static_cast<int>(stop_signal);
}

} // namespace grader
