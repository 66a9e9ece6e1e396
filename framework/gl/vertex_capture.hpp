#pragma once
// Reads back what a skinning vertex shader computes for every vertex, through transform feedback:
// its world-space `position` and `normal` outputs, and `gl_Position`, what is drawn (a shader may
// compute it apart from `position`). The tests compare these with skinning on the
// CPU; the grader compares a student's shader with the reference's.

#include "gl/gpu_mesh.hpp"

#include <vector>

namespace fw {

struct captured_vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 clip; // gl_Position
};

// The varyings a program must be linked with (link_program's feedback_varyings) to be captured.
inline const std::vector<const char*> capture_varyings = {"position", "normal", "gl_Position"};
// The same for a shader that never writes gl_Position (which then cannot be captured).
inline const std::vector<const char*> capture_varyings_without_clip = {"position", "normal"};

// Runs `program` (in use, uniforms set) over every vertex of `mesh` with rasterisation off.
// `with_clip`: whether it was linked with capture_varyings (else `clip` is left zero).
std::vector<captured_vertex> capture_vertices(const gpu_mesh& mesh, bool with_clip = true);

} // namespace fw
