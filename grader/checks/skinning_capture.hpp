#pragma once
// What stages 3 and 6 share: a skinning shader run on the model's vertices with the grader's own
// bone uniforms and matrices (the runner's skinning task), its request and its captured reply.

#include "checks/context.hpp"
#include "math/bone_pose.hpp"
#include "model/byte_writer.hpp"
#include "model/model.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grader {

// A vertex's outputs: the world position, the normal (made unit length) and gl_Position.
struct skinned {
    glm::vec3 position, normal;
    glm::vec4 clip; // gl_Position
};
using frame = std::vector<skinned>;

struct test_matrices {
    glm::mat4 model, view, projection;
};

// Not the app's matrices: a translation and a turn that no skinning mistake can hide behind, and
// a camera with a view and a perspective that is not the identity, so that a matrix left out of
// gl_Position, or put in the wrong order, shows.
test_matrices test_camera();

// The three matrices, as the skinning requests (and the mistake models' of them) begin: model,
// view, projection.
void put_test_matrices(fw::byte_writer& request, const test_matrices& m);

// What the untouched skeleton's shader outputs for `v`: the rest pose, moved by `model`.
skinned rest_pose_of(const vertex& v, const test_matrices& m);

// The skinning task's request: the matrices, the vertices asked, then each set of bone transforms.
std::string skinning_request(const test_matrices& m, const std::vector<std::uint32_t>& vertices,
                             const std::vector<std::vector<bone_pose>>& sets);

struct captured {
    std::vector<frame> frames;
    bool drawn = true; // whether the shader writes gl_Position at all
};

// The skinning task's reply; throws wire_error when it does not hold `sets` frames of `vertices`.
captured read_frames(const std::string& payload, std::size_t sets, std::size_t vertices);

// The student's shader (`shader`, a runner of it alone) on the skinning request: its frames, or
// nothing, with `result` made the check's outcome: failed for a shader that does not compile or
// link (with the driver's messages), as errored() says for a crash, a limit or a malformed reply.
std::optional<captured> capture_student_shader(const task_source& shader, const std::string& request,
                                               std::size_t sets, std::size_t vertices, check_result& result);

} // namespace grader
