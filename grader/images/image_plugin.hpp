#pragma once
// Where the images check gets its comparison (images/frame_compare.hpp): from the image service
// (images/image_service.hpp) when it runs or can be started, else from the plugin, loaded in this
// process on a thread of its own.

#include "images/frame_compare.hpp"

namespace grader {

// Starts what the comparison needs; call early (main does), so that OpenImageIO loads while the
// other checks run.
void prepare_image_comparison();

// The comparison function (waits for the plugin's load where it is loaded here). Throws
// grader_error when the plugin is needed and cannot be loaded.
grader_compare_frame_fn image_comparison();

} // namespace grader
