#pragma once
// OpenGL 3.3 core for the whole project. Include this instead of <GL/gl.h>.
//
// Why not link the GL functions directly: the same program draws into a GLFW window (GLX) and
// headless into memory (OSMesa), and the two come from different libraries. So every GL function
// is a pointer fetched from whichever context is current, like glad does; the names stay the plain
// OpenGL ones (glUniform4f, glGetUniformLocation, ...).

#include <GL/glcorearb.h>

// The pointers live in their own namespace, so they never clash with the functions that libGL or
// libOSMesa export under the same names; the using-directive keeps the plain names for callers.
namespace fwgl {
#define X(name, type) extern type name;
#include "gl/gl_functions.inc"
#undef X
} // namespace fwgl
using namespace fwgl;

namespace fw {

using gl_proc = void (*)();
using gl_proc_loader = gl_proc (*)(const char* name);

// Fetches every function through `load` (glfwGetProcAddress, or OSMesa's). Call after making a
// context current. Throws std::runtime_error naming the first function the driver does not have.
void load_gl_functions(gl_proc_loader load);

} // namespace fw
