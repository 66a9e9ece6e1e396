#include "core/task_runner.hpp"

#include "base/fingerprint.hpp"
#include "base/replace_file.hpp"
#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <fstream>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace grader {

task_runner::task_runner(const build_recipe& recipe, std::filesystem::path library_dir,
                         std::filesystem::path vertex_shader, std::filesystem::path model_dir,
                         std::filesystem::path work_dir, process_limits limits, const sandbox& box)
    : recipe_(recipe), library_dir_(std::move(library_dir)), vertex_shader_(std::move(vertex_shader)),
      model_dir_(std::move(model_dir)), work_dir_(std::move(work_dir)), limits_(limits), sandbox_(box) {
    std::filesystem::create_directories(work_dir_);
}

std::string describe_signal(int signal) {
    switch (signal) {
    case SIGSEGV:
        return tr("crashed with a segmentation fault (SIGSEGV): a bad pointer or index, or a stack overflow");
    case SIGABRT:
        return tr("aborted (SIGABRT): abort(), std::terminate, a failed assert or an uncaught exception");
    case SIGFPE:
        return tr("crashed with an arithmetic error (SIGFPE), such as an integer division by zero");
    case SIGBUS:
        return tr("crashed with a bus error (SIGBUS)");
    case SIGILL:
        return tr("crashed on an illegal instruction (SIGILL)");
    case SIGXCPU:
        return tr("killed: CPU time limit");
    case SIGXFSZ:
        return tr("killed: file size limit");
    case SIGKILL:
        return tr("killed (SIGKILL)");
    default: // the system's own name of the signal, in English
        return tr("killed by signal {0} ({1})", {std::to_string(signal), strsignal(signal)});
    }
}

namespace {

// Where the child's dynamic linker finds libstages.so first.
std::string library_path(const std::filesystem::path& dir) {
    const char* existing = std::getenv("LD_LIBRARY_PATH");
    return dir.string() + (existing && *existing ? ":" + std::string(existing) : "");
}

// In sanitizer builds: a crash must end the child with its signal, as it does in a normal build,
// not with AddressSanitizer's report and exit code 1; and a student's leak is not an error.
// AddressSanitizer reserves terabytes of address space, so there the memory limit is its own
// limit on resident memory instead of RLIMIT_AS.
std::string sanitizer_options(const process_limits& limits) {
    const char* existing = std::getenv("ASAN_OPTIONS");
    return std::string(existing && *existing ? std::string(existing) + ":" : "") +
           "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_abort=0:detect_leaks=0:hard_rss_limit_mb=" +
           std::to_string(limits.memory_bytes >> 20);
}

std::string memory_limit_text(const process_limits& limits) {
    return tr("ran out of memory (limit {0} MiB)", {std::to_string(limits.memory_bytes >> 20)});
}

// An empty folder for one child, made before it starts and removed after it ends.
struct fresh_folder {
    std::filesystem::path path;
    explicit fresh_folder(const std::filesystem::path& parent) {
        std::string pattern = (parent / "child-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw std::runtime_error(tr("{0}: cannot make a folder", {parent.string()}));
        path = pattern;
    }
    ~fresh_folder() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
};

// Why a child that exited on its own sent no reply. The only place where what it printed is read:
// the dynamic linker's and AddressSanitizer's words, to name the cause.
std::string no_reply_problem(const child_outcome& outcome, const process_limits& limits) {
    const std::string undefined = "undefined symbol: ";
    if (const auto at = outcome.output.find(undefined); at != std::string::npos) {
        const auto end = outcome.output.find_first_of("\n(", at);
        return tr("a function is missing: {0}",
                  {outcome.output.substr(at + undefined.size(), end - at - undefined.size())});
    }
    if (outcome.output.find("hard rss limit exhausted") != std::string::npos)
        return memory_limit_text(limits);
    return tr("ended (exit code {0}) before the stage finished: exit() or _exit() called?",
              {std::to_string(outcome.exit_code)});
}

// What the framework (run in the child) says about a student's answer, in the report language; any
// other exception's message as it is.
std::string framework_text(const std::string& what) {
    if (auto t =
            tr_instance("choose_poses gave pose {0}, but the poses are 0 to {1} (current {2}, next {3}): "
                        "wrap around with % pose_count",
                        what))
        return *t;
    return what;
}

// The runner's words for an exception (runner_main.cpp), which knows no report language: its
// fixed part in the report language, the exception's own message as it is.
std::string exception_text(const std::string& payload) {
    const std::string prefix = "exception: ";
    if (payload.rfind(prefix, 0) == 0)
        return tr("exception: {0}", {framework_text(payload.substr(prefix.size()))});
    if (payload == "exception of a type that is not std::exception")
        return tr("exception of a type that is not std::exception");
    return payload;
}

double round_to_tenths(double s) {
    return std::round(s * 10.0) / 10.0;
}

std::string seconds_text(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", s);
    return text;
}

} // namespace

void task_runner::cache_replies(std::filesystem::path dir, std::string salt) {
    cache_dir_ = std::move(dir);
    cache_salt_ = std::move(salt);
    std::filesystem::create_directories(cache_dir_);
    // The reference's answers, for the grader's eyes only: student code runs as another user.
    std::filesystem::permissions(cache_dir_, std::filesystem::perms::owner_all);
}

void task_runner::keep_compiled_shaders(const std::filesystem::path& cache_dir) {
    // What the child's code may write there stays with the same code and shader (shader_cache.hpp).
    shaders_.emplace(cache_dir / "shader-cache" /
                     fingerprint().add(library_dir_.string()).add_file(vertex_shader_).hex());
}

task_reply task_runner::run(task t, const std::string& request) const {
    // Only the small replies: the frames and the skinned vertices are megabytes, asked once.
    if (t != task::choose && t != task::ease && t != task::interpolate) return run_cached(t, request);
    std::promise<task_reply> answer;
    std::shared_future<task_reply> known;
    {
        const std::lock_guard lock(asked_mutex_);
        const auto [at, first] =
            asked_.try_emplace(std::to_string(static_cast<unsigned>(t)) + ':' + request, answer.get_future());
        if (!first) known = at->second;
    }
    if (known.valid()) return known.get();
    try {
        task_reply reply = run_cached(t, request);
        answer.set_value(reply);
        return reply;
    } catch (...) {
        answer.set_exception(std::current_exception());
        throw;
    }
}

task_reply task_runner::run_cached(task t, const std::string& request) const {
    if (cache_dir_.empty()) return run_child_task(t, request);
    const std::filesystem::path entry =
        cache_dir_ /
        (fingerprint().add(cache_salt_).add(std::to_string(static_cast<unsigned>(t))).add(request).hex() +
         ".reply");
    if (std::ifstream in{entry, std::ios::binary | std::ios::ate}) {
        task_reply cached;
        cached.ok = true;
        cached.status = reply_status::ok;
        // In one read: stage 3's replies are megabytes.
        cached.payload.resize(static_cast<std::size_t>(in.tellg()));
        in.seekg(0);
        if (in.read(cached.payload.data(), static_cast<std::streamsize>(cached.payload.size())))
            return cached;
    }
    task_reply reply = run_child_task(t, request);
    if (reply.ok) {
        try {
            write_file(entry, reply.payload); // written aside, then renamed: never half a reply
        } catch (const grader_error&) {
            // Not kept: the next run asks the reference again.
        }
    }
    return reply;
}

child_outcome task_runner::run_child_once(task t, const std::string& request) const {
    const std::vector<std::string> argv{recipe_.runner.string(), std::to_string(static_cast<unsigned>(t)),
                                        model_dir_.string(), vertex_shader_.string(),
                                        recipe_.source_dir.string()};
    const fresh_folder folder(work_dir_);
    // All the runner reads: itself, the stages, the model, the shaders (the student's may lie
    // anywhere; the others are in the project).
    const confinement jail = sandbox_.confine(folder.path, {recipe_.runner, library_dir_, model_dir_,
                                                            vertex_shader_, recipe_.source_dir / "shaders",
                                                            recipe_.source_dir / "grader/shaders"});
    // LD_BIND_NOW: a missing function shows at start-up, not halfway through a stage.
    std::vector<std::string> environment{"LD_LIBRARY_PATH=" + library_path(library_dir_), "LD_BIND_NOW=1",
                                         "ASAN_OPTIONS=" + sanitizer_options(limits_)};
    const bool uses_gl = t == task::uniforms || t == task::skinning || t == task::frames;
    std::filesystem::path lent;
    if (shaders_ && uses_gl) {
        lent = shaders_->lend(folder.path, jail.user_id);
        environment.push_back("MESA_SHADER_CACHE_DIR=" + lent.string());
    }
    child_outcome outcome = run_child(argv, request, folder.path, limits_, environment, jail);
    if (!lent.empty()) shaders_->keep_new(lent);
    if (std::getenv("GRADER_TIMING"))
        std::fprintf(stderr, "task %u (%s): %.3f s, %.3f s of CPU\n", static_cast<unsigned>(t),
                     library_dir_.filename().c_str(), outcome.seconds, outcome.cpu_seconds);
    return outcome;
}

namespace {

// A child stopped by the wall clock that used under half its CPU time did not run endlessly: it
// waited, for a processor (the machine was busy) or for something else (a sleep, a blocking call).
bool waited(const child_outcome& outcome, const process_limits& limits) {
    return outcome.timed_out && outcome.cpu_seconds < 0.5 * limits.cpu_seconds;
}

// Whether it stood ready to run for most of its time, but no processor was free.
bool machine_was_busy(const child_outcome& outcome) {
    return outcome.waiting_seconds >= 0.5 * outcome.seconds;
}

} // namespace

task_reply task_runner::run_child_task(task t, const std::string& request) const {
    child_outcome outcome = run_child_once(t, request);
    // Once more before it is reported: what the machine did, or a wait that may not come again,
    // must not decide the verdict alone.
    if (waited(outcome, limits_)) outcome = run_child_once(t, request);
    task_reply reply;
    reply.output = outcome.output;
    if (!outcome.started) {
        reply.problem = tr("could not start: {0}", {outcome.output});
        reply.blame = fault::machine;
        return reply;
    }
    if (outcome.cpu_limit) {
        reply.problem =
            tr("timed out after {0} s of CPU time (an endless loop?)", {seconds_text(limits_.cpu_seconds)});
        return reply;
    }
    if (waited(outcome, limits_) && machine_was_busy(outcome)) {
        reply.problem =
            tr("not finished after {0} s, twice: the machine was too busy (it waited {1} s for a "
               "processor and ran {2} s)",
               {seconds_text(limits_.wall_seconds), seconds_text(round_to_tenths(outcome.waiting_seconds)),
                seconds_text(round_to_tenths(outcome.cpu_seconds))});
        reply.blame = fault::machine;
        return reply;
    }
    if (waited(outcome, limits_)) {
        reply.problem =
            tr("waited {0} s without finishing, twice, having run only {1} s: a sleep, or a call "
               "that blocks?",
               {seconds_text(limits_.wall_seconds), seconds_text(round_to_tenths(outcome.cpu_seconds))});
        return reply;
    }
    if (outcome.timed_out) {
        reply.problem = tr("timed out after {0} s (an endless loop?)", {seconds_text(limits_.wall_seconds)});
        return reply;
    }
    if (outcome.printed_too_much) {
        reply.problem =
            tr("killed: printed more than {0} MiB", {std::to_string(limits_.output_total_bytes >> 20)});
        return reply;
    }
    if (outcome.reply_too_long) {
        reply.problem = tr("sent a reply longer than the grader accepts");
        return reply;
    }
    if (outcome.signal != 0) {
        reply.problem = describe_signal(outcome.signal);
        return reply;
    }
    try {
        wire_reader in(outcome.reply);
        if (outcome.reply.empty() || in.u32() != reply_magic) {
            reply.problem = no_reply_problem(outcome, limits_);
            return reply;
        }
        reply.status = static_cast<reply_status>(in.u32());
        // Moved rather than copied out of the reply: stage 3's is megabytes.
        reply.payload = std::move(outcome.reply);
        reply.payload.erase(0, 8);
    } catch (const wire_error&) {
        reply.problem = tr("sent a reply cut short");
        return reply;
    }
    reply.ok = reply.status == reply_status::ok;
    if (reply.status == reply_status::runner_error) reply.blame = fault::grader;
    if (reply.status == reply_status::machine_error) reply.blame = fault::machine;
    // The runner reports an allocation that the memory limit refused as the exception it is.
    if (reply.status == reply_status::exception) {
        const bool refused_memory = reply.payload.find("bad_alloc") != std::string::npos;
        reply.payload = exception_text(reply.payload);
        if (refused_memory) reply.payload = memory_limit_text(limits_) + ": " + reply.payload;
    }
    if (!reply.ok) reply.problem = reply.payload, reply.payload.clear();
    return reply;
}

} // namespace grader
