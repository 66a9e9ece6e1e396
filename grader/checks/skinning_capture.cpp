#include "checks/skinning_capture.hpp"

#include "messages/translate.hpp"
#include "runner/wire.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace grader {

test_matrices test_camera() {
    return {glm::rotate(glm::translate(glm::mat4(1.f), {0.3f, -0.2f, 0.5f}), glm::radians(-90.f),
                        glm::vec3(1, 0, 0)),
            glm::lookAt(glm::vec3(0.8f, 1.5f, 3.2f), glm::vec3(0.3f, 0.7f, 0.5f), glm::vec3(0, 1, 0)),
            glm::perspective(glm::radians(60.f), 1.25f, 0.1f, 20.f)};
}

void put_test_matrices(fw::byte_writer& request, const test_matrices& m) {
    for (const glm::mat4& matrix : {m.model, m.view, m.projection}) put_mat4(request, matrix);
}

skinned rest_pose_of(const vertex& v, const test_matrices& m) {
    const glm::vec4 placed = m.model * glm::vec4(v.position, 1.f);
    return {glm::vec3(placed), glm::normalize(glm::mat3(m.model) * v.normal), m.projection * m.view * placed};
}

std::string skinning_request(const test_matrices& m, const std::vector<std::uint32_t>& vertices,
                             const std::vector<std::vector<bone_pose>>& sets) {
    fw::byte_writer request;
    put_test_matrices(request, m);
    request.u32(static_cast<std::uint32_t>(vertices.size()));
    for (const std::uint32_t i : vertices) request.u32(i);
    request.u32(static_cast<std::uint32_t>(sets.size()));
    for (const auto& g : sets) put_bone_poses(request, g);
    return request.data();
}

captured read_frames(const std::string& payload, std::size_t sets, std::size_t vertices) {
    wire_reader in(payload);
    if (in.u32() != sets || in.u32() != vertices) throw wire_error(tr("wrong counts in the reply"));
    captured result{std::vector<frame>(sets, frame(vertices))};
    result.drawn = in.u32() != 0;
    for (frame& f : result.frames)
        for (skinned& v : f) {
            v.position = in.vec3(), v.normal = in.vec3(), v.clip = in.vec4();
            // The fragment shader normalises what it gets: a shader that leaves that to it is right.
            if (const float length = glm::length(v.normal); length > 0.f) v.normal /= length;
        }
    in.expect_end();
    return result;
}

std::optional<captured> capture_student_shader(const task_source& shader, const std::string& request,
                                               std::size_t sets, std::size_t vertices, check_result& result) {
    const task_reply reply = shader.run(task::skinning, request);
    if (!reply.ok) {
        if (reply.status == reply_status::shader_error) {
            result.outcome = verdict::fail;
            result.diagnosis = tr("the shader does not compile or link");
            result.details = log_lines(reply.problem, 8);
        } else {
            errored(result, reply);
        }
        return std::nullopt;
    }
    try {
        return read_frames(reply.payload, sets, vertices);
    } catch (const wire_error& e) {
        errored(result, reply, tr("sent a malformed reply: {0}", {e.what()}));
        return std::nullopt;
    }
}

} // namespace grader
