#include "gl/vertex_capture.hpp"

namespace fw {

static_assert(sizeof(captured_vertex) == 10 * sizeof(float), "matches the interleaved feedback buffer");

std::vector<captured_vertex> capture_vertices(const gpu_mesh& mesh) {
    std::vector<captured_vertex> result(static_cast<std::size_t>(mesh.vertex_count()));
    const auto bytes = static_cast<GLsizeiptr>(result.size() * sizeof(captured_vertex));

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

    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, result.data());
    glDeleteBuffers(1, &buffer);
    return result;
}

} // namespace fw
