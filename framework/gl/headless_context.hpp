#pragma once
// An OpenGL 3.3 core context with no window, through OSMesa (Mesa's llvmpipe, on the CPU).
// Drawing goes into a framebuffer object of the caller's (see render_target.hpp).

#include <vector>

// OSMesa's own header pulls in <GL/gl.h>, which clashes with gl.hpp: keep it in the .cpp.
struct osmesa_context;

namespace fw {

class headless_context {
  public:
    // Creates the context, makes it current and loads the GL functions. Throws std::runtime_error
    // when OSMesa cannot give a 3.3 core context.
    headless_context();
    ~headless_context();
    headless_context(const headless_context&) = delete;
    headless_context& operator=(const headless_context&) = delete;

  private:
    osmesa_context* context_ = nullptr;
    std::vector<unsigned char> buffer_; // OSMesa wants a default framebuffer; we draw into FBOs
};

} // namespace fw
