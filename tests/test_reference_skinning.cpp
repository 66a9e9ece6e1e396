// The reference's GL side, on real OpenGL (Mesa llvmpipe through OSMesa): stage 2's uniforms read
// back from the driver, stage 3's shader against skinning the same vertices on the CPU, and stage
// 6's dual quaternions by what they must keep: a rigid bone's transform, a twist's volume, the sign.

#include "gl/headless_context.hpp"
#include "gl/shader.hpp"
#include "gl/vertex_capture.hpp"
#include "stages.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

namespace {

const std::filesystem::path source_dir = SKINNING_SOURCE_DIR;

class ReferenceGl : public testing::Test {
  protected:
    static void SetUpTestSuite() { context = std::make_unique<fw::headless_context>(); }
    static void TearDownTestSuite() { context.reset(); }

    static GLuint capture_program(const char* shader = "reference/skinning.vert") {
        const std::filesystem::path file = source_dir / shader;
        const GLuint vs = fw::compile_shader(GL_VERTEX_SHADER, fw::read_text_file(file), file.string());
        return fw::link_program({vs}, file.string(), fw::capture_varyings);
    }

    static inline std::unique_ptr<fw::headless_context> context;
};

// A small deterministic generator: the test data must be the same on every run and machine.
struct lcg {
    std::uint32_t state;
    float next() { // in [-1, 1)
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) / static_cast<float>(1u << 23) - 1.f;
    }
    glm::vec3 vec3() { return {next(), next(), next()}; }
};

std::vector<bone_pose> some_bone_poses(int count, lcg& random) {
    std::vector<bone_pose> poses(static_cast<std::size_t>(count));
    for (bone_pose& p : poses) {
        p.rotation = glm::normalize(glm::quat(random.next(), random.next(), random.next(), random.next()));
        p.scale = 1.f + 0.4f * random.next();
        p.translation = random.vec3();
    }
    return poses;
}

TEST_F(ReferenceGl, Stage2UploadsEveryBoneInWxyzOrder) {
    const GLuint program = capture_program();
    glUseProgram(program);
    const bone_uniform_locations locations = find_bone_uniforms(program);
    for (int i = 0; i < max_bones; ++i) {
        ASSERT_GE(locations.rotation[i], 0) << "bone_rotation[" << i << "]";
        ASSERT_GE(locations.translation[i], 0) << "bone_translation[" << i << "]";
        ASSERT_GE(locations.scale[i], 0) << "bone_scale[" << i << "]";
    }
    lcg random{7};
    const auto poses = some_bone_poses(max_bones, random);
    upload_bone_uniforms(locations, poses);
    for (int i = 0; i < max_bones; ++i) {
        float r[4], t[3], s = 0.f;
        glGetUniformfv(program, locations.rotation[i], r);
        glGetUniformfv(program, locations.translation[i], t);
        glGetUniformfv(program, locations.scale[i], &s);
        const bone_pose& p = poses[static_cast<std::size_t>(i)];
        EXPECT_EQ(r[0], p.rotation.w) << "bone " << i;
        EXPECT_EQ(r[1], p.rotation.x) << "bone " << i;
        EXPECT_EQ(r[3], p.rotation.z) << "bone " << i;
        EXPECT_EQ(t[1], p.translation.y) << "bone " << i;
        EXPECT_EQ(s, p.scale) << "bone " << i;
    }
    glDeleteProgram(program);
}

TEST_F(ReferenceGl, Stage3ShaderMatchesSkinningOnTheCpu) {
    constexpr int bone_count = 12;
    lcg random{2024};
    mesh m;
    for (int i = 0; i < 500; ++i) {
        vertex v;
        v.position = random.vec3();
        v.normal = glm::normalize(random.vec3() + glm::vec3(0.f, 0.f, 2.f));
        const auto first = static_cast<std::uint8_t>(i % bone_count);
        const auto weight = static_cast<std::uint8_t>(i * 37 % 256);
        v.bone_id = {first, static_cast<std::uint8_t>((first + 5) % bone_count)};
        v.bone_weight = {weight, static_cast<std::uint8_t>(255 - weight)};
        m.vertices.push_back(v);
    }
    const auto poses = some_bone_poses(bone_count, random);
    const glm::mat4 model =
        glm::rotate(glm::translate(glm::mat4(1.f), {0.5f, -1.f, 2.f}), 0.7f, glm::vec3(1, 0, 0));
    const glm::mat4 view = glm::lookAt(glm::vec3(1.f, 2.f, 6.f), glm::vec3(0.f), glm::vec3(0, 1, 0)),
                    projection = glm::perspective(1.f, 1.5f, 0.1f, 20.f);

    const fw::gpu_mesh gpu(m);
    const GLuint program = capture_program();
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, glm::value_ptr(projection));
    upload_bone_uniforms(find_bone_uniforms(program), poses);
    const auto captured = fw::capture_vertices(gpu);
    glDeleteProgram(program);

    ASSERT_EQ(captured.size(), m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const vertex& v = m.vertices[i];
        const float w0 = v.bone_weight[0] / 255.f, w1 = v.bone_weight[1] / 255.f;
        const bone_pose &a = poses[v.bone_id[0]], &b = poses[v.bone_id[1]];
        const glm::vec3 p = w0 * apply(a, v.position) + w1 * apply(b, v.position);
        const glm::vec3 n = w0 * apply_to_direction(a, v.normal) + w1 * apply_to_direction(b, v.normal);
        const glm::vec3 expected_position = glm::vec3(model * glm::vec4(p, 1.f));
        const glm::vec3 expected_normal = glm::normalize(glm::mat3(model) * n);
        ASSERT_LT(glm::length(captured[i].position - expected_position), 1e-4f) << "vertex " << i;
        ASSERT_LT(glm::length(captured[i].normal - expected_normal), 1e-4f) << "vertex " << i;
        const glm::vec4 expected_clip = projection * view * glm::vec4(expected_position, 1.f);
        ASSERT_LT(glm::length(captured[i].clip - expected_clip), 1e-4f) << "gl_Position of vertex " << i;
    }
}

// The world positions and normals the reference's skinning_dq.vert gives `m` with `poses` (model,
// view and projection the identity).
std::vector<fw::captured_vertex> dual_quaternion_skinned(const mesh& m, const std::vector<bone_pose>& poses,
                                                         GLuint program) {
    const fw::gpu_mesh gpu(m);
    glUseProgram(program);
    const glm::mat4 identity(1.f);
    for (const char* name : {"model", "view", "projection"})
        glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(identity));
    upload_bone_uniforms(find_bone_uniforms(program), poses);
    return fw::capture_vertices(gpu);
}

TEST_F(ReferenceGl, Stage6DualQuaternionsKeepARigidBoneATwistsVolumeAndIgnoreTheSign) {
    const GLuint program = capture_program("reference/skinning_dq.vert");
    lcg random{2026};
    constexpr int bone_count = 8;
    // A vertex held by one bone, or by two bones with the same transform, moves as that bone does.
    auto poses = some_bone_poses(bone_count, random);
    poses[7] = poses[6];
    mesh rigid;
    for (int i = 0; i < 200; ++i) {
        vertex v;
        v.position = random.vec3();
        v.normal = glm::normalize(random.vec3() + glm::vec3(0.f, 0.f, 2.f));
        const auto weight = static_cast<std::uint8_t>(i * 37 % 256);
        v.bone_id = i % 2 ? std::array<std::uint8_t, 2>{6, 7}
                          : std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(i % 6), 0};
        v.bone_weight = i % 2 ? std::array<std::uint8_t, 2>{weight, static_cast<std::uint8_t>(255 - weight)}
                              : std::array<std::uint8_t, 2>{255, 0};
        rigid.vertices.push_back(v);
    }
    const auto moved = dual_quaternion_skinned(rigid, poses, program);
    for (std::size_t i = 0; i < rigid.vertices.size(); ++i) {
        const vertex& v = rigid.vertices[i];
        const bone_pose& b = poses[v.bone_id[0]];
        ASSERT_LT(glm::length(moved[i].position - apply(b, v.position)), 1e-4f) << "vertex " << i;
        ASSERT_LT(glm::length(moved[i].normal - glm::normalize(apply_to_direction(b, v.normal))), 1e-4f)
            << "vertex " << i;
    }

    // A twist about the x axis: bone 0 still, bone 1 turned by 160 degrees. Between them the linear
    // blend pulls the points towards the axis; dual quaternions keep every point's distance from it
    // and its x. With bone 1's quaternion negated (the same rotation), nothing changes.
    const std::vector<bone_pose> twist{
        bone_pose{},
        bone_pose{glm::angleAxis(glm::radians(160.f), glm::vec3(1.f, 0.f, 0.f)), 1.f, glm::vec3(0.f)}};
    std::vector<bone_pose> negated = twist;
    negated[1].rotation = -negated[1].rotation;
    mesh tube;
    for (int i = 0; i <= 16; ++i) {
        const float a = 0.4f * static_cast<float>(i);
        const auto weight = static_cast<std::uint8_t>(i * 255 / 16);
        tube.vertices.push_back(
            {glm::vec3(0.1f * static_cast<float>(i), 0.3f * std::cos(a), 0.3f * std::sin(a)),
             glm::vec3(0.f, std::cos(a), std::sin(a)),
             {0, 1},
             {static_cast<std::uint8_t>(255 - weight), weight}});
    }
    const auto twisted = dual_quaternion_skinned(tube, twist, program);
    const auto twisted_negated = dual_quaternion_skinned(tube, negated, program);
    for (std::size_t i = 0; i < tube.vertices.size(); ++i) {
        const glm::vec3 p = twisted[i].position;
        EXPECT_NEAR(p.x, tube.vertices[i].position.x, 1e-5f) << "vertex " << i;
        EXPECT_NEAR(glm::length(glm::vec2(p.y, p.z)), 0.3f, 1e-5f) << "vertex " << i;
        EXPECT_NEAR(glm::dot(twisted[i].normal, glm::normalize(glm::vec3(0.f, p.y, p.z))), 1.f, 1e-4f)
            << "vertex " << i << ": the normal still points away from the axis";
        EXPECT_LT(glm::length(twisted_negated[i].position - p), 1e-5f) << "vertex " << i;
        EXPECT_LT(glm::length(twisted_negated[i].normal - twisted[i].normal), 1e-5f) << "vertex " << i;
    }
    glDeleteProgram(program);
}

TEST_F(ReferenceGl, ShaderErrorsNameTheFileAndLine) {
    const std::string broken = "#version 330 core\nvoid main()\n{\n    gl_Position = vec4(oops);\n}\n";
    try {
        fw::compile_shader(GL_VERTEX_SHADER, broken, "shaders/skinning.vert");
        FAIL() << "a broken shader compiled";
    } catch (const fw::shader_error& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/skinning.vert:4:"), std::string::npos) << e.what();
    }
}

} // namespace
