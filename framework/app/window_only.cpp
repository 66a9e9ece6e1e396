// Built instead of app/headless_run.cpp and gl/image_file.cpp when the project is configured with
// SKINNING_WINDOW_ONLY (no OSMesa, no OpenImageIO), so that main.cpp and window_run.cpp link
// unchanged. parse_options already refuses --render, --render-poses and --screenshot in such a
// build; these say the same should anything else ever get here.

#include "app/headless_run.hpp"
#include "gl/image_file.hpp"

#include <stdexcept>

namespace fw {
namespace {

[[noreturn]] void not_in_this_build(const std::string& what) {
    throw std::runtime_error(what + ": not in this build (configured with SKINNING_WINDOW_ONLY)");
}

} // namespace

std::vector<std::filesystem::path> run_headless(const model&, const app_options&) {
    not_in_this_build("headless rendering");
}

void write_image(const std::filesystem::path& file, const image&) {
    not_in_this_build("writing the image " + file.string());
}

} // namespace fw
