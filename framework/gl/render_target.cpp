#include "gl/render_target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fw {

void flip_rows(image& img) {
    const std::size_t row = static_cast<std::size_t>(img.width) * 4;
    for (int y = 0; y < img.height / 2; ++y)
        std::swap_ranges(img.rgba.begin() + y * row, img.rgba.begin() + (y + 1) * row,
                         img.rgba.begin() + (img.height - 1 - y) * row);
}

render_target::render_target(int width, int height, int samples) : width_(width), height_(height) {
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(samples, static_cast<int>(max_samples));

    glGenRenderbuffers(3, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);

    glGenFramebuffers(1, &multisample_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, multisample_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    const GLenum multisample_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[2]);
    const GLenum resolve_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    if (multisample_status != GL_FRAMEBUFFER_COMPLETE || resolve_status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("offscreen framebuffer " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is not complete");
}

render_target::~render_target() {
    glDeleteFramebuffers(1, &multisample_fbo_);
    glDeleteFramebuffers(1, &resolve_fbo_);
    glDeleteRenderbuffers(3, renderbuffers_);
}

void render_target::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, multisample_fbo_);
    glViewport(0, 0, width_, height_);
}

image render_target::read() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multisample_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);

    image result{width_, height_, std::vector<std::uint8_t>(static_cast<std::size_t>(width_) * height_ * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, result.rgba.data());

    flip_rows(result);
    return result;
}

} // namespace fw
