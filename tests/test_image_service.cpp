// The image service (grader/images/image_service.hpp): gradings after the first have their images
// compared by it, with the same files as in the grader's own process; a process that took the
// service's name gets no frames, and the grading still completes; other users are not served.

#include "core/config.hpp"
#include "images/image_service.hpp"
#include "images/image_service_client.hpp"
#include "support/files.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {

// Student, reference and difference for each of the default image times.
int images_per_grading() {
    return 3 * static_cast<int>(grader::grader_config{}.image_times.size());
}

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test_support::quoted;

using test_support::read_file;

using grader::image_service::abstract_address;

std::string service_name() {
    return grader::image_service_name();
}

// The running services of this build, by their command line.
std::vector<pid_t> running_services() {
    std::vector<pid_t> found;
    const std::string wanted = fs::path(IMAGE_SERVICE_PROGRAM).string() + '\0' + service_name() + '\0';
    std::error_code error;
    for (const auto& p : fs::directory_iterator("/proc", error)) {
        const std::string name = p.path().filename().string();
        if (name.find_first_not_of("0123456789") == std::string::npos &&
            read_file(p.path() / "cmdline") == wanted)
            found.push_back(std::stoi(name));
    }
    return found;
}

struct grading {
    fs::path dir;
    explicit grading(const std::string& name)
        : dir(fs::temp_directory_path() /
              ("skinning-image-service-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir / "submission");
        for (const char* file : {"stages.cpp", "skinning.vert"})
            fs::copy_file(fs::path(SKINNING_SOURCE_DIR) / "reference" / file, dir / "submission" / file);
    }
    // GRADER_TIMING says how the images were compared.
    test_support::program_result run(const std::string& out, const std::string& environment = "") const {
        return test_support::run_program("env GRADER_TIMING=1 " + environment + " " + quoted(GRADE_PROGRAM) +
                                         " --no-hidden " + quoted((dir / "submission").string()) + " --out " +
                                         quoted((dir / out).string()) + " --no-colour");
    }
};

TEST(ImageService, ComparesTheImagesOfLaterGradingsAlike) {
    const grading g("alike");
    const auto first = g.run("first");
    ASSERT_EQ(first.exit_code, 0) << first.output;
    const auto second = g.run("second");
    ASSERT_EQ(second.exit_code, 0) << second.output;
    EXPECT_NE(second.output.find("images: compared by the image service\n"), std::string::npos)
        << second.output;
    EXPECT_FALSE(running_services().empty());

    const auto alone = g.run("alone", "GRADER_IMAGE_SERVICE=off");
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    EXPECT_NE(alone.output.find("images: compared in this process\n"), std::string::npos) << alone.output;
    EXPECT_EQ(alone.output.find("image service"), std::string::npos) << alone.output;
    int images = 0;
    for (const auto& entry : fs::directory_iterator(g.dir / "alone/images")) {
        const fs::path name = entry.path().filename();
        EXPECT_EQ(read_file(entry.path()), read_file(g.dir / "second/images" / name)) << name;
        ++images;
    }
    EXPECT_EQ(images, images_per_grading());
    EXPECT_EQ(read_file(g.dir / "alone/report.json"), read_file(g.dir / "second/report.json"));
    if (!HasFailure()) fs::remove_all(g.dir);
}

// The default --out (grade-report) is relative to where the student runs grade; the service runs
// elsewhere, and must still write the images there.
TEST(ImageService, ComparesForAGradingWhoseOutIsRelative) {
    const grading g("relative");
    const auto first = g.run("first");
    ASSERT_EQ(first.exit_code, 0) << first.output;
    const auto relative = test_support::run_program("cd " + quoted(g.dir.string()) +
                                                    " && env GRADER_TIMING=1 " + quoted(GRADE_PROGRAM) +
                                                    " --no-hidden submission --out relative --no-colour");
    ASSERT_EQ(relative.exit_code, 0) << relative.output;
    EXPECT_NE(relative.output.find("images: compared by the image service\n"), std::string::npos)
        << relative.output;
    int images = 0;
    for (const auto& entry : fs::directory_iterator(g.dir / "first/images")) {
        const fs::path name = entry.path().filename();
        EXPECT_EQ(read_file(g.dir / "relative/images" / name), read_file(entry.path())) << name;
        ++images;
    }
    EXPECT_EQ(images, images_per_grading());
    if (!HasFailure()) fs::remove_all(g.dir);
}

TEST(ImageService, AProcessThatTookItsNameGetsNoFrames) {
    const grading g("impostor");
    for (pid_t pid : running_services()) kill(pid, SIGKILL);
    // The impostor: this test, listening under the service's name (free once the service is gone).
    const int impostor = socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0);
    socklen_t length = 0;
    const sockaddr_un address = abstract_address(service_name(), length);
    bool bound = false;
    for (auto until = std::chrono::steady_clock::now() + 5s;
         !bound && std::chrono::steady_clock::now() < until; std::this_thread::sleep_for(10ms))
        bound = bind(impostor, reinterpret_cast<const sockaddr*>(&address), length) == 0;
    ASSERT_TRUE(bound) << std::strerror(errno);
    ASSERT_EQ(listen(impostor, 64), 0);

    const auto r = g.run("report");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("images: compared in this process (the image service did not answer)\n"),
              std::string::npos)
        << r.output;
    int images = 0;
    for (const auto& entry : fs::directory_iterator(g.dir / "report/images"))
        images += entry.path().extension() == ".png";
    EXPECT_EQ(images, images_per_grading());
    // Whoever connected to the impostor sent it nothing.
    int connections = 0;
    for (int c; (c = accept(impostor, nullptr, nullptr)) >= 0; close(c)) {
        ++connections;
        char byte;
        EXPECT_EQ(recv(c, &byte, 1, MSG_DONTWAIT), 0) << "the impostor was sent a request";
    }
    EXPECT_GT(connections, 0) << "the grader never tried the service's name";
    close(impostor);
    if (!HasFailure()) fs::remove_all(g.dir);
}

TEST(ImageService, AHungServiceIsGivenUpOnce) {
    const grading g("hung");
    ASSERT_EQ(g.run("first").exit_code, 0); // the service runs after a grading
    const std::vector<pid_t> services = running_services();
    ASSERT_FALSE(services.empty());
    for (pid_t pid : services) kill(pid, SIGSTOP);
    const auto start = std::chrono::steady_clock::now();
    const auto r = g.run("report");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (pid_t pid : services) kill(pid, SIGKILL);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("images: compared in this process (the image service did not answer)\n"),
              std::string::npos)
        << r.output;
    // At most two waits of 5 s (a send and a receive) for the first frame, not for each of the four.
    EXPECT_LT(seconds, 30.0);
    EXPECT_EQ(read_file(g.dir / "report/images/diff_t_0.300.png"),
              read_file(g.dir / "first/images/diff_t_0.300.png"));
    if (!HasFailure()) fs::remove_all(g.dir);
}

TEST(ImageService, ServesOnlyItsOwnUser) {
    if (geteuid() != 0) GTEST_SKIP() << "needs root, to ask as another user";
    const grading g("users");
    ASSERT_EQ(g.run("report").exit_code, 0); // the service runs after a grading
    ASSERT_FALSE(running_services().empty());
    const fs::path target = g.dir / "shared/asked.png";
    fs::create_directories(target.parent_path());
    fs::permissions(g.dir, fs::perms::all);
    fs::permissions(target.parent_path(), fs::perms::all);

    const std::string name = service_name(); // root's
    const pid_t child = fork();
    if (child == 0) { // nobody asks the service to write a file
        if (setresgid(65534, 65534, 65534) != 0 || setresuid(65534, 65534, 65534) != 0) _exit(3);
        const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
        socklen_t length = 0;
        const sockaddr_un address = abstract_address(name, length);
        if (connect(fd, reinterpret_cast<const sockaddr*>(&address), length) != 0) _exit(4);
        const std::string path = target.string();
        grader::image_service::request_header request{
            grader::image_service::request_magic, 2, 2, 0, 0.1f, 022, {}};
        for (auto& l : request.path_lengths) l = static_cast<std::uint32_t>(path.size());
        const std::string pixels(2 * 2 * 4 * 2, '\x7f');
        bool sent = grader::image_service::send_all(fd, &request, sizeof request);
        for (int k = 0; k < 3; ++k)
            sent = sent && grader::image_service::send_all(fd, path.data(), path.size());
        sent = sent && grader::image_service::send_all(fd, pixels.data(), pixels.size());
        grader::image_service::reply_header reply{};
        _exit(grader::image_service::receive_all(fd, &reply, sizeof reply) ? 1 : 0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "status " << status << ": the service answered";
    EXPECT_FALSE(fs::exists(target)) << "the service wrote a file for another user";
    if (!HasFailure()) fs::remove_all(g.dir);
}

} // namespace
