#include "gl/image_file.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>

namespace fw {

void write_image(const std::filesystem::path& file, const image& img) {
    const OIIO::ImageSpec spec(img.width, img.height, 4, OIIO::TypeDesc::UINT8);
    // ImageBuf wraps our pixels without copying them; const_cast because the wrap API is not const.
    OIIO::ImageBuf buffer(spec, const_cast<std::uint8_t*>(img.rgba.data()));
    if (!buffer.write(file.string()))
        throw std::runtime_error(file.string() + ": cannot write the image: " + buffer.geterror());
}

image read_image(const std::filesystem::path& file) {
    OIIO::ImageBuf buffer(file.string());
    if (!buffer.read(0, 0, true, OIIO::TypeDesc::UINT8))
        throw std::runtime_error(file.string() + ": cannot read the image: " + buffer.geterror());
    const OIIO::ImageSpec& spec = buffer.spec();
    image result{spec.width, spec.height,
                 std::vector<std::uint8_t>(static_cast<std::size_t>(spec.width) * spec.height * 4)};
    // Grey or RGB files get their missing channels filled (grey repeated, alpha = 1).
    OIIO::ImageBuf rgba = buffer;
    if (spec.nchannels != 4) {
        const int g = spec.nchannels >= 3 ? 1 : 0, b = spec.nchannels >= 3 ? 2 : 0;
        rgba = OIIO::ImageBufAlgo::channels(buffer, 4, {0, g, b, -1}, {0.f, 0.f, 0.f, 1.f});
    }
    rgba.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8,
                    result.rgba.data());
    return result;
}

} // namespace fw
