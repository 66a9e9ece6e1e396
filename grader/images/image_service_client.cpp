#include "images/image_service_client.hpp"

#include "base/fingerprint.hpp"
#include "images/image_service.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <spawn.h>
#include <string>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace grader {
namespace {

using namespace image_service;
using clock = std::chrono::steady_clock;

struct service_state {
    std::string name;           // in the abstract namespace
    clock::time_point patience; // until when a service this grader started may still come up
    pid_t started = 0;          // that service, while it may still come up
    mode_t umask = 022;
    std::atomic<bool> given_up{false}; // it failed once: not waited for again in this process
};

service_state& state() {
    static service_state s;
    return s;
}

// Only a process that runs the service's executable is trusted with the frames and the answer.
bool runs_the_service(int fd) {
    ucred peer{};
    socklen_t length = sizeof peer;
    if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &peer, &length) != 0 || peer.uid != geteuid()) return false;
    std::error_code error;
    const auto exe = std::filesystem::read_symlink("/proc/" + std::to_string(peer.pid) + "/exe", error);
    return !error && std::filesystem::equivalent(exe, GRADER_IMAGE_SERVICE, error) && !error;
}

int connect_to_service() {
    const std::string& name = state().name;
    const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    socklen_t length = 0;
    const sockaddr_un address = abstract_address(name, length);
    if (connect(fd, reinterpret_cast<const sockaddr*>(&address), length) == 0 && runs_the_service(fd)) {
        const timeval patience{5, 0}; // per call; a comparison takes milliseconds, a hung service is given up
        setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &patience, sizeof patience);
        setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &patience, sizeof patience);
        return fd;
    }
    close(fd);
    return -1;
}

// In a session of its own, on /dev/null, with none of this grader's descriptors and only the
// sanitizers' settings of its environment: it outlives this grading and serves others.
pid_t spawn_service() {
    posix_spawn_file_actions_t files;
    posix_spawnattr_t attributes;
    posix_spawn_file_actions_init(&files);
    for (int fd : {0, 1, 2}) posix_spawn_file_actions_addopen(&files, fd, "/dev/null", O_RDWR, 0);
    posix_spawn_file_actions_addclosefrom_np(&files, 3);
    posix_spawnattr_init(&attributes);
    sigset_t none, all;
    sigemptyset(&none), sigfillset(&all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setflags(&attributes,
                             POSIX_SPAWN_SETSID | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    std::vector<std::string> kept;
    for (char** e = environ; *e; ++e)
        for (const char* prefix : {"ASAN_OPTIONS=", "UBSAN_OPTIONS=", "LSAN_OPTIONS="})
            if (std::strncmp(*e, prefix, std::strlen(prefix)) == 0) kept.emplace_back(*e);
    std::vector<char*> env;
    for (std::string& e : kept) env.push_back(e.data());
    env.push_back(nullptr);
    std::string program = GRADER_IMAGE_SERVICE, name = state().name;
    char* argv[] = {program.data(), name.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], &files, &attributes, argv, env.data()) != 0) pid = 0;
    posix_spawn_file_actions_destroy(&files);
    posix_spawnattr_destroy(&attributes);
    return pid;
}

void say(const char* how) {
    static std::once_flag said;
    if (std::getenv("GRADER_TIMING"))
        std::call_once(said, [&] { std::fprintf(stderr, "images: %s\n", how); });
}

} // namespace

// The user and the executable: a rebuilt grader never talks to the service of an older build.
std::string image_service_name() {
    return "skinning-grader-images-" + std::to_string(geteuid()) + "-" +
           fingerprint().add_file(GRADER_IMAGE_SERVICE).hex();
}

bool image_service_wanted() {
    const char* setting = std::getenv("GRADER_IMAGE_SERVICE");
    return !setting || std::strcmp(setting, "off") != 0;
}

bool start_image_service() {
    service_state& s = state();
    s.umask = umask(0); // read it while this process has one thread: umask() can only swap it
    umask(s.umask);
    s.name = image_service_name();
    if (s.name.size() + 2 > sizeof(sockaddr_un::sun_path)) return false;
    if (const int fd = connect_to_service(); fd >= 0) {
        close(fd);
        return true;
    }
    // It loads OpenImageIO while the checks run; the images check comes last.
    s.patience = clock::now() + std::chrono::seconds(10);
    s.started = spawn_service();
    return s.started > 0;
}

int compare_frame_by_service(const unsigned char* student_rgba, const unsigned char* reference_rgba,
                             int width, int height, int neighbourhood, float channel_tolerance,
                             const char* student_png, const char* reference_png, const char* diff_png,
                             grader_frame_comparison* result, char* error, int error_capacity,
                             grader_compare_frame_fn (*fallback)()) {
    // Waits for a service this grader started, unless it ended (its name was taken, or it could
    // not load OpenImageIO).
    int fd = state().given_up ? -1 : connect_to_service();
    while (fd < 0 && !state().given_up && clock::now() < state().patience &&
           !(state().started > 0 && waitpid(state().started, nullptr, WNOHANG) == state().started)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        fd = connect_to_service();
    }
    if (fd >= 0) {
        // The service runs in a folder of its own: a relative path (the default --out grade-report)
        // would name a file there.
        const std::string absolute[3] = {std::filesystem::absolute(student_png).string(),
                                         std::filesystem::absolute(reference_png).string(),
                                         std::filesystem::absolute(diff_png).string()};
        const char* paths[3] = {absolute[0].c_str(), absolute[1].c_str(), absolute[2].c_str()};
        request_header request{request_magic,
                               width,
                               height,
                               neighbourhood,
                               channel_tolerance,
                               static_cast<std::uint32_t>(state().umask),
                               {}};
        for (int k = 0; k < 3; ++k)
            request.path_lengths[k] = static_cast<std::uint32_t>(std::strlen(paths[k]));
        const std::size_t frame = static_cast<std::size_t>(width) * height * 4;
        bool sent = send_all(fd, &request, sizeof request);
        for (int k = 0; k < 3 && sent; ++k) sent = send_all(fd, paths[k], request.path_lengths[k]);
        sent = sent && send_all(fd, student_rgba, frame) && send_all(fd, reference_rgba, frame);
        reply_header reply{};
        std::string message;
        if (sent && receive_all(fd, &reply, sizeof reply) && reply.error_length < 4096) {
            message.resize(reply.error_length);
            if (receive_all(fd, message.data(), message.size())) {
                close(fd);
                say("compared by the image service");
                result->failing = static_cast<long>(reply.failing);
                result->fraction = reply.fraction;
                std::snprintf(error, static_cast<std::size_t>(error_capacity), "%s", message.c_str());
                return reply.status == 0 ? 0 : -1;
            }
        }
        close(fd);
    }
    state().given_up = true; // gone, hung or never came: the rest in this process
    say("compared in this process (the image service did not answer)");
    return fallback()(student_rgba, reference_rgba, width, height, neighbourhood, channel_tolerance,
                      student_png, reference_png, diff_png, result, error, error_capacity);
}

} // namespace grader
