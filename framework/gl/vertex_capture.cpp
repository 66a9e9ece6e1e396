#include "gl/vertex_capture.hpp"

#include <cstring>

namespace fw {

static_assert(sizeof(captured_vertex) == 10 * sizeof(float), "matches the interleaved feedback buffer");

std::vector<captured_vertex> capture_vertices(const gpu_mesh& mesh, bool with_clip) {
    std::vector<captured_vertex> result(static_cast<std::size_t>(mesh.vertex_count()));
    // Without gl_Position each vertex's record is its first 6 floats.
    const std::size_t record = with_clip ? sizeof(captured_vertex) : 6 * sizeof(float);
    std::vector<char> captured(result.size() * record);
    const auto bytes = static_cast<GLsizeiptr>(captured.size());

    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffer);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);

    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    mesh.draw_points();
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);

    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, captured.data());
    glDeleteBuffers(1, &buffer);
    for (std::size_t i = 0; i < result.size(); ++i) {
        std::memcpy(&result[i], &captured[i * record], record);
        if (!with_clip) result[i].clip = glm::vec4(0.f);
    }
    return result;
}

} // namespace fw
