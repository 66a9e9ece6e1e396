// grader_image_service NAME: the image service (image_service.hpp), started by the grader.
// Serves one request at a time: a comparison takes a few milliseconds, and one at a time lets
// each request set the umask its images are written with.

#include "images/frame_compare.hpp"
#include "images/image_service.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <poll.h>
#include <string>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>
#include <vector>

namespace {

using namespace grader::image_service;

// What a request asks for, once it has been read whole and found sane.
struct job {
    request_header header;
    std::string paths[3];
    std::vector<unsigned char> student, reference;
};

bool sane(const request_header& h) {
    if (h.magic != request_magic || h.width < 1 || h.height < 1 || h.width > largest_side ||
        h.height > largest_side || h.neighbourhood < 0 || h.neighbourhood > 64 ||
        !(h.channel_tolerance >= 0.f) || h.umask > 0777)
        return false;
    for (std::uint32_t length : h.path_lengths)
        if (length == 0 || length > longest_path) return false;
    return true;
}

bool read_job(int fd, job& j) {
    if (!receive_all(fd, &j.header, sizeof j.header) || !sane(j.header)) return false;
    for (int k = 0; k < 3; ++k) {
        j.paths[k].resize(j.header.path_lengths[k]);
        if (!receive_all(fd, j.paths[k].data(), j.paths[k].size())) return false;
        if (j.paths[k].front() != '/' || j.paths[k].find('\0') != std::string::npos) return false;
    }
    const std::size_t frame = static_cast<std::size_t>(j.header.width) * j.header.height * 4;
    j.student.resize(frame), j.reference.resize(frame);
    return receive_all(fd, j.student.data(), frame) && receive_all(fd, j.reference.data(), frame);
}

// Only for the service's own user: it writes files where the request says.
bool from_own_user(int fd) {
    ucred peer{};
    socklen_t length = sizeof peer;
    return getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &peer, &length) == 0 && peer.uid == geteuid();
}

void serve(int fd) {
    if (!from_own_user(fd)) return;
    const timeval patience{10, 0}; // a grader that stops halfway must not hold up the others
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &patience, sizeof patience);
    setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &patience, sizeof patience);
    job j;
    if (!read_job(fd, j)) return;
    umask(static_cast<mode_t>(j.header.umask));
    grader_frame_comparison result{};
    char error[512] = "";
    reply_header reply{};
    reply.status =
        grader_compare_frame(j.student.data(), j.reference.data(), j.header.width, j.header.height,
                             j.header.neighbourhood, j.header.channel_tolerance, j.paths[0].c_str(),
                             j.paths[1].c_str(), j.paths[2].c_str(), &result, error, sizeof error);
    reply.failing = result.failing;
    reply.fraction = result.fraction;
    reply.error_length = reply.status == 0 ? 0 : static_cast<std::uint32_t>(std::strlen(error));
    if (send_all(fd, &reply, sizeof reply)) send_all(fd, error, reply.error_length);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2 || argv[1][0] == '\0' || std::strlen(argv[1]) >= sizeof(sockaddr_un::sun_path) - 1) {
        std::fprintf(stderr, "grader_image_service: started by the grader only\n");
        return 2;
    }
    std::signal(SIGPIPE, SIG_IGN);
    std::signal(SIGHUP, SIG_IGN);
    std::signal(SIGINT, SIG_IGN);
    if (chdir("/") != 0) return 1; // holds no folder of a build or a checkout
    const int listener = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    socklen_t length = 0;
    const sockaddr_un address = abstract_address(argv[1], length);
    // Taken: another service of this build and user runs already.
    if (listener < 0 || bind(listener, reinterpret_cast<const sockaddr*>(&address), length) != 0) return 0;
    if (listen(listener, 64) != 0) return 1;
    for (;;) {
        pollfd waiting{listener, POLLIN, 0};
        const int ready = poll(&waiting, 1, idle_seconds * 1000);
        if (ready == 0) return 0; // idle: a grader that comes later starts another
        if (ready < 0) continue;
        const int connection = accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
        if (connection < 0) continue;
        serve(connection);
        close(connection);
    }
}
