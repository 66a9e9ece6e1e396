#pragma once
// The interactive window (GLFW, OpenGL 3.3 core).

#include "app/options.hpp"
#include "model/model.hpp"

#include <algorithm>
#include <string>

namespace fw {

// Opens the window and runs until Esc, or for --frames frames. Returns the process exit code.
int run_window(const model& m, const app_options& options, const std::string& title);

// The animation time moved on by `by` (the clock, or the `,` and `.` keys' steps of 0.1), never
// below 0: the practice never needs a negative time, so a student's choose_poses need not handle
// one (a plain floor(time) % 6 would index out of range). Every change of the window's time goes
// through here. Inline, so that a test can call it without a display and without stage functions.
inline double advance_time(double time, double by) {
    return std::max(0.0, time + by);
}

} // namespace fw
