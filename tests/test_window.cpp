// The windowed programs under a virtual X server (Xvfb): they open a GL 3.3 core window, draw a
// few frames, save the last one and exit cleanly. And the window's time, which needs no display.

#include "app/window_run.hpp"
#include "gl/image_file.hpp"
#include "support/image_checks.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;
using test_support::quoted;

void expect_window_shows_figure(const std::string& program, const std::string& name,
                                const std::string& options = "") {
    const fs::path shot =
        fs::temp_directory_path() / (name + "-window-" + std::to_string(::getpid()) + ".png");
    // -a picks a free display number, so tests running side by side do not collide.
    // No leak check here: Mesa's GLX driver leaks a little and is unloaded before LeakSanitizer
    // looks, so its leaks cannot be told from ours; the headless tests keep the leak check.
    const auto r = test_support::run_program(
        "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" xvfb-run -a -s '-screen 0 1280x1024x24' " +
        quoted(program) + " --frames 20 --skeleton " + options + " --screenshot " + quoted(shot.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rendered 20 frames"), std::string::npos) << r.output;
    const fw::image img = fw::read_image(shot);
    EXPECT_EQ(img.width, 1024);
    EXPECT_EQ(img.height, 768);
    EXPECT_GT(test_support::figure_coverage(img).pixels, 1024 * 768 / 40) << "no figure in " << shot;
    fs::remove(shot);
}

TEST(Window, ReferenceOpensDrawsAndExits) {
    expect_window_shows_figure(REFERENCE_PROGRAM, "reference");
}

// Stage 6's skinning from the start (the D key switches to it while the window runs).
TEST(Window, ReferenceDrawsWithDualQuaternions) {
    expect_window_shows_figure(REFERENCE_PROGRAM, "reference-dq", "--skinning dq");
}

TEST(Window, StudentSkeletonOpensDrawsAndExits) {
    expect_window_shows_figure(STUDENT_PROGRAM, "student");
}

// A student's floor(time) % 6 indexes out of range at a negative time: `,` stops at 0.
TEST(WindowTime, StepsBackToZeroAndNoFurther) {
    EXPECT_EQ(fw::advance_time(0.0, -0.1), 0.0);
    EXPECT_EQ(fw::advance_time(0.05, -0.1), 0.0);
    EXPECT_EQ(fw::advance_time(0.0, -1e9), 0.0);
    EXPECT_DOUBLE_EQ(fw::advance_time(0.25, -0.1), 0.15);
}

TEST(WindowTime, StepsForwardAndRunsWithTheClock) {
    EXPECT_DOUBLE_EQ(fw::advance_time(0.0, 0.1), 0.1);
    EXPECT_DOUBLE_EQ(fw::advance_time(5.95, 0.1), 6.05);
    EXPECT_DOUBLE_EQ(fw::advance_time(1.0, 1.0 / 60), 1.0 + 1.0 / 60);
    EXPECT_EQ(fw::advance_time(3.0, 0.0), 3.0);
}

} // namespace
