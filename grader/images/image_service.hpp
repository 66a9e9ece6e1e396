#pragma once
// The image service: a process that keeps OpenImageIO loaded between gradings and runs the image
// comparison (frame_compare.hpp) for the graders of one user. Loading OpenImageIO as Debian builds
// it (about 260 libraries) costs 0.4 s of CPU, a third of what grading an already built submission
// costs in all; with the service, only the first grading after a while pays it.
//
// The first grader that finds no service starts one (grader_image_service, in a session of its
// own, with its standard streams on /dev/null) and waits for it. The service answers on an
// abstract Unix socket named after its user and its own executable, so another build or user never
// reaches it, and it ends after `idle_seconds` without a request. It serves only its own user
// (SO_PEERCRED), and a grader talks only to a process running the service's executable; children
// confined by bubblewrap have a network namespace of their own and cannot reach it at all.
//
// A request: request_header, the three PNG paths, then the student's and the reference's RGBA8
// frames. The reply: reply_header, then the error text. Both sides are this build: no versioning.

#include <cstddef>
#include <cstdint>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>

namespace grader::image_service {

constexpr int idle_seconds = 300;
constexpr std::uint32_t request_magic = 0x31474d49; // "IMG1"
constexpr int largest_side = 8192;
constexpr std::uint32_t longest_path = 4096;

struct request_header {
    std::uint32_t magic;
    std::int32_t width, height, neighbourhood;
    float channel_tolerance;
    std::uint32_t umask; // the grader's: the images get the modes they get without the service
    std::uint32_t path_lengths[3];
};

struct reply_header {
    std::int32_t status; // 0, or -1 with the error text that follows
    std::int64_t failing;
    double fraction;
    std::uint32_t error_length;
};

// The address of `name` in the abstract namespace (sun_path[0] is NUL), and its length for bind
// and connect.
sockaddr_un abstract_address(const std::string& name, socklen_t& length);

// Whole transfers on a blocking socket; false when the other side went away or timed out.
bool send_all(int fd, const void* data, std::size_t size);
bool receive_all(int fd, void* data, std::size_t size);

} // namespace grader::image_service
