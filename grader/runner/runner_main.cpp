// The child process of the grader: runs one task on the student's code (linked in as stages.cpp)
// and writes the reply to file descriptor 3. Usage (by the grader only):
//   student_runner TASK MODEL_DIR VERTEX_SHADER SOURCE_DIR < request
// The stage functions come from libstages.so: the grader puts the student's own first on
// LD_LIBRARY_PATH.

#include "base/memory_reuse.hpp"
#include "runner/protocol.hpp"
#include "runner/tasks.hpp"
#include "runner/wire.hpp"

#include <cstdio>
#include <exception>
#include <iostream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace {

void write_reply(grader::reply_status status, const std::string& payload) {
    fw::byte_writer out;
    out.u32(grader::reply_magic);
    out.u32(static_cast<std::uint32_t>(status));
    out.bytes(payload);
    const std::string& bytes = out.data();
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(grader::reply_fd, bytes.data() + written, bytes.size() - written);
        if (n <= 0) std::_Exit(120); // the grader went away: nothing left to tell
        written += static_cast<std::size_t>(n);
    }
    ::close(grader::reply_fd);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "student_runner: run by the grader only\n";
        return 2;
    }
    grader::reuse_freed_memory();
    grader::task_context context{argv[2], argv[3], argv[4]};
    const std::string request{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    try {
        const auto t = static_cast<grader::task>(std::stoul(argv[1]));
        write_reply(grader::reply_status::ok, grader::run_task(t, context, request));
    } catch (const grader::shader_failure& e) {
        write_reply(grader::reply_status::shader_error, e.what());
    } catch (const grader::runner_failure& e) {
        write_reply(grader::reply_status::runner_error, e.what());
    } catch (const grader::machine_failure& e) {
        write_reply(grader::reply_status::machine_error, e.what());
    } catch (const grader::wire_error& e) { // the request, read by the runner's own code
        write_reply(grader::reply_status::runner_error, std::string("bad request: ") + e.what());
    } catch (const std::exception& e) {
        write_reply(grader::reply_status::exception, std::string("exception: ") + e.what());
    } catch (...) {
        write_reply(grader::reply_status::exception, "exception of a type that is not std::exception");
    }
    // Flush what the student printed before a normal exit, like any program.
    std::fflush(nullptr);
    return 0;
}
