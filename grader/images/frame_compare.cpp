#include "images/frame_compare.hpp"

#include "base/replace_file.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <string>

namespace {

OIIO::ImageBuf to_buffer(const unsigned char* rgba, int width, int height) {
    OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8));
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, rgba);
    return buffer;
}

// Aside and renamed into place, like the reports: the format is named, as the temporary's name
// does not end in .png.
void write(const OIIO::ImageBuf& image, const char* file) {
    grader::replace_file(file, [&](const std::filesystem::path& temporary) {
        if (!image.write(temporary.string(), OIIO::TypeUnknown, "png"))
            throw std::runtime_error(std::string(file) + ": cannot write the image: " + image.geterror());
    });
}

} // namespace

extern "C" int grader_compare_frame(const unsigned char* student_rgba, const unsigned char* reference_rgba,
                                    int width, int height, int neighbourhood, float channel_tolerance,
                                    const char* student_png, const char* reference_png, const char* diff_png,
                                    grader_frame_comparison* result, char* error, int error_capacity) {
    try {
        const OIIO::ImageBuf student = to_buffer(student_rgba, width, height);
        const OIIO::ImageBuf reference = to_buffer(reference_rgba, width, height);
        // A pixel matches when it lies within the range of the reference's pixels around it
        // (erode / dilate): equivalent maths rasterises edges a pixel apart.
        const int window = 2 * neighbourhood + 1;
        const OIIO::ImageBuf high = OIIO::ImageBufAlgo::dilate(reference, window, window);
        const OIIO::ImageBuf low = OIIO::ImageBufAlgo::erode(reference, window, window);
        const OIIO::ImageBuf nearest = OIIO::ImageBufAlgo::max(OIIO::ImageBufAlgo::min(student, high), low);
        const auto stats =
            OIIO::ImageBufAlgo::compare(student, nearest, channel_tolerance, channel_tolerance);
        result->failing = static_cast<long>(stats.nfail);
        result->fraction = static_cast<double>(stats.nfail) / (static_cast<double>(width) * height);

        const float gain[4] = {4.f, 4.f, 4.f, 0.f}, opaque[4] = {0.f, 0.f, 0.f, 1.f};
        const OIIO::ImageBuf diff =
            OIIO::ImageBufAlgo::mad(OIIO::ImageBufAlgo::absdiff(student, reference), OIIO::cspan<float>(gain),
                                    OIIO::cspan<float>(opaque));
        write(student, student_png);
        write(reference, reference_png);
        write(diff, diff_png);
        return 0;
    } catch (const std::exception& e) {
        std::snprintf(error, static_cast<std::size_t>(error_capacity), "%s", e.what());
        return -1;
    }
}
