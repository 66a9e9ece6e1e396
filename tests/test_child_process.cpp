// The grader's child processes, on real programs: a child that never reads its input must not
// take the grader down, and what a child prints is kept only up to the cap.

#include "sandbox/child_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

TEST(ChildProcess, ChildThatIgnoresItsInputDoesNotKillTheGrader) {
    // /bin/true exits at once: writing 16 MiB into its closed stdin used to raise SIGPIPE here.
    const std::string input(16u << 20, 'x');
    const auto outcome = grader::run_child({"/bin/true"}, input, std::filesystem::temp_directory_path(), {});
    EXPECT_TRUE(outcome.started);
    EXPECT_EQ(outcome.exit_code, 0);
    EXPECT_EQ(outcome.signal, 0);
}

TEST(ChildProcess, OutputIsCappedButCounted) {
    grader::process_limits limits;
    limits.output_bytes = 1000;
    const auto outcome = grader::run_child({"/bin/sh", "-c", "head -c 100000 /dev/zero"}, "",
                                           std::filesystem::temp_directory_path(), limits);
    EXPECT_EQ(outcome.exit_code, 0);
    EXPECT_EQ(outcome.output.size(), 1000u);
    EXPECT_EQ(outcome.output_total, 100000u);
}

TEST(ChildProcess, WallClockTimeoutKillsTheChild) {
    grader::process_limits limits;
    limits.wall_seconds = 0.5;
    const auto outcome =
        grader::run_child({"/bin/sleep", "30"}, "", std::filesystem::temp_directory_path(), limits);
    EXPECT_TRUE(outcome.timed_out);
    EXPECT_LT(outcome.seconds, 5.0);
}

} // namespace
