#pragma once
// Shader programs from files, with compile errors that name the file and its line.

#include "gl/gl.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fw {

// A shader that does not compile or a program that does not link. what() reads like a compiler's:
// "shaders/skinning.vert:37:5: error: ...", one line per message of the driver.
struct shader_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Rewrites the driver's log (Mesa writes "0:37(5): error: ...") to "file:37:5: error: ...".
std::string format_shader_log(const std::string& log, const std::string& file);

// Compiles one stage from GLSL source; `file` is only used in messages. Throws shader_error.
GLuint compile_shader(GLenum type, const std::string& source, const std::string& file);

// Reads a text file; throws std::runtime_error naming it when it cannot be read.
std::string read_text_file(const std::filesystem::path& file);

// Links the shaders into a program (and deletes them). `feedback_varyings`, when not empty, are
// captured by transform feedback (interleaved), as the grader does. Throws shader_error.
GLuint link_program(const std::vector<GLuint>& shaders, const std::string& name,
                    const std::vector<const char*>& feedback_varyings = {});

// Compiles a vertex and a fragment shader from files and links them.
GLuint load_program(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file);

} // namespace fw
