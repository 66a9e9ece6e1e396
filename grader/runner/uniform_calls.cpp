#include "runner/uniform_calls.hpp"

#include "runner/wire.hpp"

#include <algorithm>

namespace grader {
namespace {

constexpr std::size_t max_names = 400, max_refused = 8, max_name_length = 100;

uniform_calls* seen = nullptr;

// The functions the student's calls reach, saved while the watching ones stand in for them.
struct real_functions {
    PFNGLGETUNIFORMLOCATIONPROC get_location;
    PFNGLUNIFORM1FPROC uniform1f;
    PFNGLUNIFORM1IPROC uniform1i;
    PFNGLUNIFORM3FPROC uniform3f;
    PFNGLUNIFORM4FPROC uniform4f;
    PFNGLUNIFORM1FVPROC uniform1fv;
    PFNGLUNIFORM3FVPROC uniform3fv;
    PFNGLUNIFORM4FVPROC uniform4fv;
    PFNGLUNIFORMMATRIX4FVPROC uniform_matrix4fv;
} real;

// After each setter: whether OpenGL refused it (the error is read, so the student's own glGetError
// would not see it: the grader's run has no use for it).
void after(const char* function, GLint location, GLsizei count) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) return;
    ++seen->refused_count;
    if (seen->refused.size() < max_refused) seen->refused.push_back({function, location, count, error});
}

GLint APIENTRY get_location(GLuint program, const GLchar* name) {
    const GLint location = real.get_location(program, name);
    const std::string asked = name ? std::string(name).substr(0, max_name_length) : "(null)";
    const auto known = std::find_if(seen->names.begin(), seen->names.end(),
                                    [&](const looked_up_name& n) { return n.name == asked; });
    if (known != seen->names.end())
        ++known->times;
    else if (seen->names.size() < max_names)
        seen->names.push_back({asked, location, 1});
    return location;
}

void APIENTRY uniform1f(GLint l, GLfloat x) {
    real.uniform1f(l, x), after("glUniform1f", l, 1);
}
void APIENTRY uniform1i(GLint l, GLint x) {
    real.uniform1i(l, x), after("glUniform1i", l, 1);
}
void APIENTRY uniform3f(GLint l, GLfloat x, GLfloat y, GLfloat z) {
    real.uniform3f(l, x, y, z), after("glUniform3f", l, 1);
}
void APIENTRY uniform4f(GLint l, GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
    real.uniform4f(l, x, y, z, w), after("glUniform4f", l, 1);
}
void APIENTRY uniform1fv(GLint l, GLsizei n, const GLfloat* v) {
    real.uniform1fv(l, n, v), after("glUniform1fv", l, n);
}
void APIENTRY uniform3fv(GLint l, GLsizei n, const GLfloat* v) {
    real.uniform3fv(l, n, v), after("glUniform3fv", l, n);
}
void APIENTRY uniform4fv(GLint l, GLsizei n, const GLfloat* v) {
    real.uniform4fv(l, n, v), after("glUniform4fv", l, n);
}
void APIENTRY uniform_matrix4fv(GLint l, GLsizei n, GLboolean transpose, const GLfloat* v) {
    real.uniform_matrix4fv(l, n, transpose, v), after("glUniformMatrix4fv", l, n);
}

void put_in_place() {
    real = {glGetUniformLocation, glUniform1f,  glUniform1i,  glUniform3f,       glUniform4f,
            glUniform1fv,         glUniform3fv, glUniform4fv, glUniformMatrix4fv};
    fwgl::glGetUniformLocation = get_location;
    fwgl::glUniform1f = uniform1f, fwgl::glUniform1i = uniform1i, fwgl::glUniform3f = uniform3f;
    fwgl::glUniform4f = uniform4f, fwgl::glUniform1fv = uniform1fv, fwgl::glUniform3fv = uniform3fv;
    fwgl::glUniform4fv = uniform4fv, fwgl::glUniformMatrix4fv = uniform_matrix4fv;
}

void put_back() {
    fwgl::glGetUniformLocation = real.get_location;
    fwgl::glUniform1f = real.uniform1f, fwgl::glUniform1i = real.uniform1i,
    fwgl::glUniform3f = real.uniform3f;
    fwgl::glUniform4f = real.uniform4f, fwgl::glUniform1fv = real.uniform1fv;
    fwgl::glUniform3fv = real.uniform3fv, fwgl::glUniform4fv = real.uniform4fv;
    fwgl::glUniformMatrix4fv = real.uniform_matrix4fv;
}

} // namespace

uniform_calls watch_uniform_calls(const std::function<void()>& student_code) {
    uniform_calls calls;
    while (glGetError() != GL_NO_ERROR) {
    } // what came before is not the student's
    seen = &calls;
    put_in_place();
    struct restore {
        ~restore() {
            put_back();
            seen = nullptr;
        }
    } at_the_end;
    student_code();
    return calls;
}

void put_uniform_calls(fw::byte_writer& out, const uniform_calls& calls) {
    out.u32(static_cast<std::uint32_t>(calls.names.size()));
    for (const looked_up_name& n : calls.names) put_text(out, n.name), out.i32(n.location), out.u32(n.times);
    out.u32(calls.refused_count);
    out.u32(static_cast<std::uint32_t>(calls.refused.size()));
    for (const refused_call& c : calls.refused)
        put_text(out, c.function), out.i32(c.location), out.i32(c.count), out.u32(c.error);
}

} // namespace grader
