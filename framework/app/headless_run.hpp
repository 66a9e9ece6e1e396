#pragma once
// Rendering without a display: through OSMesa into PNG files.

#include "app/options.hpp"
#include "model/model.hpp"

#include <filesystem>
#include <vector>

namespace fw {

// Renders what --render / --render-poses ask for and returns the files written, in order.
std::vector<std::filesystem::path> run_headless(const model& m, const app_options& options);

// The file name for one time: t_1.500.png.
std::string frame_file_name(float time);

} // namespace fw
