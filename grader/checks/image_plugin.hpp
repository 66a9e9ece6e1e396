#pragma once
// Loads the image comparison plugin (images/frame_compare.hpp) on a thread of its own.

#include "images/frame_compare.hpp"

namespace grader {

// Starts loading; call early (main does), so that the load overlaps the other checks.
void preload_image_plugin();

// The comparison function, once loaded (waits for the load). Throws grader_error when the plugin
// cannot be loaded.
grader_compare_frame_fn compare_frame_function();

} // namespace grader
