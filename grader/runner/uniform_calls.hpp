#pragma once
// Stage 2's witness. While the student's find_bone_uniforms and upload_bone_uniforms run, the
// runner puts its own functions in place of glGetUniformLocation and the glUniform* setters (the
// project calls OpenGL through pointers, gl/gl.hpp). Each passes the call on to OpenGL and notes
// what it was asked: every name looked up, and the calls OpenGL refused. The grader can then name
// what the student wrote ("bone_rotation0", "bone_rotation[i]") instead of guessing it from the
// locations, and say why a value never arrived (glUniform3f on a vec4).

#include "gl/gl.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fw {
class byte_writer;
}

namespace grader {

struct looked_up_name {
    std::string name; // as asked, cut at 100 bytes
    GLint location = -1;
    std::uint32_t times = 0;
};

struct refused_call {
    std::string function; // "glUniform3f"
    GLint location = -1;
    GLsizei count = 1;
    GLenum error = GL_NO_ERROR; // what glGetError said after it
};

struct uniform_calls {
    std::vector<looked_up_name> names; // in the order first asked, at most 400 different ones
    std::uint32_t refused_count = 0;   // all the refused calls
    std::vector<refused_call> refused; // the first 8 of them
};

// Runs `student_code` with the watching functions in place (the real ones again after it, even
// when it throws), and returns what they saw.
uniform_calls watch_uniform_calls(const std::function<void()>& student_code);

// On the wire, after stage 2's reply (checks/stage2_bone_uniforms.cpp reads it).
void put_uniform_calls(fw::byte_writer& out, const uniform_calls& calls);

} // namespace grader
