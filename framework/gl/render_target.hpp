#pragma once
// An offscreen framebuffer with 4x multisampling, resolved for reading back: the headless
// programs, the grader and the tests all read their images from one of these.

#include "gl/gl.hpp"

#include <cstdint>
#include <vector>

namespace fw {

// RGBA8 pixels, top row first (as image files store them).
struct image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

// OpenGL reads rows bottom first; image files store them top first.
void flip_rows(image& img);

class render_target {
  public:
    render_target(int width, int height, int samples = 4);
    ~render_target();
    render_target(const render_target&) = delete;
    render_target& operator=(const render_target&) = delete;

    void bind();  // draw into it, with the viewport set to its size
    image read(); // resolves the samples and reads the pixels back

    int width() const { return width_; }
    int height() const { return height_; }

  private:
    int width_, height_;
    GLuint multisample_fbo_ = 0, resolve_fbo_ = 0;
    GLuint renderbuffers_[3] = {0, 0, 0}; // multisampled colour, multisampled depth, resolved colour
};

} // namespace fw
