#pragma once
// The grader's side of the image service (images/image_service.hpp).

#include "images/frame_compare.hpp"

#include <string>

namespace grader {

// The service's socket name (abstract namespace): this user's, for this build's service.
std::string image_service_name();

// Whether the service is to be used: not with GRADER_IMAGE_SERVICE=off.
bool image_service_wanted();

// Looks for the service and starts it when there is none. Call early: it loads OpenImageIO while
// the checks run. Returns false when it cannot be started at all.
bool start_image_service();

// The comparison done by the service; when the service does not answer (it could not start, or
// ended halfway), done in this process by `fallback` instead, with the same result.
int compare_frame_by_service(const unsigned char* student_rgba, const unsigned char* reference_rgba,
                             int width, int height, int neighbourhood, float channel_tolerance,
                             const char* student_png, const char* reference_png, const char* diff_png,
                             grader_frame_comparison* result, char* error, int error_capacity,
                             grader_compare_frame_fn (*fallback)());

} // namespace grader
