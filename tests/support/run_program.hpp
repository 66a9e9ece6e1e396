#pragma once
// Runs a command line through the shell for tests: its exit code and everything it printed.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace test_support {

struct program_result {
    int exit_code = -1; // -1 when it did not exit normally (killed by a signal)
    std::string output; // stdout and stderr together
};

inline program_result run_program(const std::string& command) {
    program_result result;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return result;
    std::array<char, 4096> chunk;
    while (const std::size_t n = std::fread(chunk.data(), 1, chunk.size(), pipe))
        result.output.append(chunk.data(), n);
    const int status = pclose(pipe);
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    return result;
}

// Quotes one argument for the shell.
inline std::string quoted(const std::string& text) {
    std::string q = "'";
    for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace test_support
