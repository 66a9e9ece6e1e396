#include "gl/gpu_mesh.hpp"

#include <cstddef>

namespace fw {

// The vertex struct is uploaded as it is, so its layout must be the file's 28-byte record.
static_assert(sizeof(vertex) == 28 && offsetof(vertex, normal) == 12 && offsetof(vertex, bone_id) == 24 &&
              offsetof(vertex, bone_weight) == 26);

static const void* byte_offset(std::size_t offset) {
    return reinterpret_cast<const void*>(offset);
}

gpu_mesh::gpu_mesh(const mesh& m)
    : vertex_count_(static_cast<GLsizei>(m.vertices.size())),
      index_count_(static_cast<GLsizei>(m.indices.size())) {
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);

    glGenBuffers(1, &vertex_buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(vertex)),
                 m.vertices.data(), GL_STATIC_DRAW);

    glGenBuffers(1, &index_buffer_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
                 m.indices.data(), GL_STATIC_DRAW);

    const GLsizei stride = sizeof(vertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, byte_offset(offsetof(vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, byte_offset(offsetof(vertex, normal)));
    glEnableVertexAttribArray(2); // integer attribute: the shader gets the bone ids as ivec2
    glVertexAttribIPointer(2, 2, GL_UNSIGNED_BYTE, stride, byte_offset(offsetof(vertex, bone_id)));
    glEnableVertexAttribArray(3); // normalised: bytes 0..255 arrive as weights 0..1
    glVertexAttribPointer(3, 2, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          byte_offset(offsetof(vertex, bone_weight)));

    glBindVertexArray(0);
}

gpu_mesh::~gpu_mesh() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &vertex_buffer_);
    glDeleteBuffers(1, &index_buffer_);
}

void gpu_mesh::draw() const {
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void gpu_mesh::draw_points() const {
    glBindVertexArray(vao_);
    glDrawArrays(GL_POINTS, 0, vertex_count_);
    glBindVertexArray(0);
}

} // namespace fw
