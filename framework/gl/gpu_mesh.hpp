#pragma once
// The skinned mesh in GPU buffers, with the vertex layout the skinning shaders expect:
// location 0 in_position (vec3), 1 in_normal (vec3), 2 in_bone_id (ivec2), 3 in_bone_weight (vec2).

#include "gl/gl.hpp"
#include "model/model.hpp"

namespace fw {

class gpu_mesh {
  public:
    explicit gpu_mesh(const mesh& m);
    ~gpu_mesh();
    gpu_mesh(const gpu_mesh&) = delete;
    gpu_mesh& operator=(const gpu_mesh&) = delete;

    void draw() const;        // triangles
    void draw_points() const; // one point per vertex, for transform feedback
    GLsizei vertex_count() const { return vertex_count_; }

  private:
    GLuint vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
    GLsizei vertex_count_ = 0, index_count_ = 0;
};

} // namespace fw
