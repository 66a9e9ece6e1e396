#pragma once
// The image comparison of the images check, with a C interface: run by the image service
// (image_service.hpp), or by the grader itself from a plugin (libgrader_images.so). Why not linked
// into the grader: OpenImageIO, as Debian builds it, brings about 260 libraries that take 0.4 s to
// load; the service loads them once for many gradings, and the plugin on a second thread while
// the other checks run.

extern "C" {

struct grader_frame_comparison {
    long failing;    // pixels outside the neighbourhood's range by more than the tolerance
    double fraction; // failing / all pixels
};

// Compares two RGBA8 frames (top row first) and writes the student's, the reference's and the
// difference image (|student - reference| x 4) as PNG files, each written aside and renamed into
// place (core/replace_file.hpp). Returns 0, or -1 with a message in `error` (at most
// error_capacity bytes, NUL-terminated).
int grader_compare_frame(const unsigned char* student_rgba, const unsigned char* reference_rgba, int width,
                         int height, int neighbourhood, float channel_tolerance, const char* student_png,
                         const char* reference_png, const char* diff_png, grader_frame_comparison* result,
                         char* error, int error_capacity);

using grader_compare_frame_fn = decltype(&grader_compare_frame);
}
