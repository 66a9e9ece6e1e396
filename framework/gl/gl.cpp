#include "gl/gl.hpp"

#include <stdexcept>
#include <string>

namespace fwgl {
#define X(name, type) type name = nullptr;
#include "gl/gl_functions.inc"
#undef X
} // namespace fwgl

namespace fw {

void load_gl_functions(gl_proc_loader load) {
#define X(name, type)                                                                                        \
    fwgl::name = reinterpret_cast<type>(load(#name));                                                        \
    if (!fwgl::name) throw std::runtime_error("OpenGL function " #name " is not available");
#include "gl/gl_functions.inc"
#undef X
}

} // namespace fw
