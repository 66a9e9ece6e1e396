#pragma once
// Image files through OpenImageIO.

#include "gl/render_target.hpp"

#include <filesystem>

namespace fw {

// Writes a PNG (or any format OpenImageIO knows by the extension). Throws std::runtime_error
// naming the file and OpenImageIO's reason.
void write_image(const std::filesystem::path& file, const image& img);

// Reads an image as RGBA8. Throws std::runtime_error naming the file.
image read_image(const std::filesystem::path& file);

} // namespace fw
