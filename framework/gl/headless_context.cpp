#include "gl/headless_context.hpp"

#include "gl/gl.hpp"
// After gl.hpp: <GL/gl.h> (included by osmesa.h) must not come before <GL/glcorearb.h>.
#include <GL/osmesa.h>

#include <stdexcept>

namespace fw {

headless_context::headless_context() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    buffer_.resize(4);
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        OSMesaDestroyContext(context_);
        throw std::runtime_error("OSMesa: cannot make the context current");
    }
    load_gl_functions([](const char* name) { return reinterpret_cast<gl_proc>(OSMesaGetProcAddress(name)); });
}

headless_context::~headless_context() {
    OSMesaDestroyContext(context_);
}

} // namespace fw
