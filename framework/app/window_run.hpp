#pragma once
// The interactive window (GLFW, OpenGL 3.3 core).

#include "app/options.hpp"
#include "model/model.hpp"

#include <string>

namespace fw {

// Opens the window and runs until Esc, or for --frames frames. Returns the process exit code.
int run_window(const model& m, const app_options& options, const std::string& title);

} // namespace fw
