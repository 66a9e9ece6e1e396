#pragma once
// What the render tests look for in an image: where it differs from the plain background.

#include "gl/render_target.hpp"

#include <cstdlib>

namespace test_support {

struct coverage {
    long pixels = 0;                                              // pixels that are not background
    int min_x = 1 << 30, min_y = 1 << 30, max_x = -1, max_y = -1; // their bounding box
};

// Background is the top-left pixel's colour; a pixel counts when a channel differs by more than 8.
inline coverage figure_coverage(const fw::image& img) {
    coverage c;
    const std::uint8_t* bg = img.rgba.data();
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
            bool differs = false;
            for (int k = 0; k < 3; ++k) differs |= std::abs(p[k] - bg[k]) > 8;
            if (!differs) continue;
            ++c.pixels;
            c.min_x = std::min(c.min_x, x), c.max_x = std::max(c.max_x, x);
            c.min_y = std::min(c.min_y, y), c.max_y = std::max(c.max_y, y);
        }
    return c;
}

} // namespace test_support
