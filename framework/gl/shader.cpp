#include "gl/shader.hpp"

#include <fstream>
#include <regex>
#include <sstream>

namespace fw {

std::string format_shader_log(const std::string& log, const std::string& file) {
    // Mesa: "0:37(5): error: ..."; other drivers: "ERROR: 0:37: ..." or "0(37) : error ...".
    static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex other(R"(^\s*(?:ERROR|WARNING)?:?\s*\d+[:(](\d+)\)?\s*:\s*(.*)$)");
    std::istringstream lines(log);
    std::string line, result;
    std::smatch m;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        if (std::regex_match(line, m, mesa))
            result += file + ":" + m[1].str() + ":" + m[2].str() + ": " + m[3].str();
        else if (std::regex_match(line, m, other))
            result += file + ":" + m[1].str() + ": " + m[2].str();
        else
            result += file + ": " + line;
        result += '\n';
    }
    return result;
}

namespace {

// The status and log of a shader or of a program: the two have twin query functions.
template <class GetStatus, class GetLog>
std::string failure_log(GLuint object, GLenum status_name, GetStatus get_status, GetLog get_log) {
    GLint ok = GL_FALSE;
    get_status(object, status_name, &ok);
    if (ok == GL_TRUE) return {};
    GLint length = 0;
    get_status(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    get_log(object, length, nullptr, log.data());
    log.resize(std::char_traits<char>::length(log.c_str()));
    return log.empty() ? "(the driver gave no log)" : log;
}

} // namespace

GLuint compile_shader(GLenum type, const std::string& source, const std::string& file) {
    const GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    const std::string log = failure_log(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog);
    if (!log.empty()) {
        glDeleteShader(shader);
        throw shader_error(format_shader_log(log, file) + file + ": shader does not compile");
    }
    return shader;
}

std::string read_text_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file.string() + ": cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

GLuint link_program(const std::vector<GLuint>& shaders, const std::string& name,
                    const std::vector<const char*>& feedback_varyings) {
    const GLuint program = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program, s);
    if (!feedback_varyings.empty())
        glTransformFeedbackVaryings(program, static_cast<GLsizei>(feedback_varyings.size()),
                                    feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS);
    glLinkProgram(program);
    for (GLuint s : shaders) glDeleteShader(s);
    const std::string log = failure_log(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog);
    if (!log.empty()) {
        glDeleteProgram(program);
        throw shader_error(name + ": program does not link:\n" + log);
    }
    return program;
}

GLuint load_program(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file) {
    const GLuint vs = compile_shader(GL_VERTEX_SHADER, read_text_file(vertex_file), vertex_file.string());
    GLuint fs = 0;
    try {
        fs = compile_shader(GL_FRAGMENT_SHADER, read_text_file(fragment_file), fragment_file.string());
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    return link_program({vs, fs}, vertex_file.string() + " + " + fragment_file.string());
}

} // namespace fw
