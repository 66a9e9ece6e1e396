#include "app/scene_renderer.hpp"

#include "app/skeleton_lines.hpp"
#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace fw {

static void set_matrices(GLuint program, const glm::mat4& model, const glm::mat4& view,
                         const glm::mat4& projection) {
    glUniformMatrix4fv(glGetUniformLocation(program, "model"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, glm::value_ptr(projection));
}

scene_renderer::scene_renderer(const model& m, const skinning_shaders& shaders, bool dual_quaternions,
                               const std::filesystem::path& shader_dir)
    : model_(m), mesh_(m.skin), shaders_(shaders), shader_dir_(shader_dir) {
    use_dual_quaternions(dual_quaternions);
    line_program_ = load_program(shader_dir / "lines.vert", shader_dir / "lines.frag");

    glGenVertexArrays(1, &line_vao_);
    glBindVertexArray(line_vao_);
    glGenBuffers(1, &line_buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(line_vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(line_vertex),
                          reinterpret_cast<const void*>(offsetof(line_vertex, color)));
    glBindVertexArray(0);
}

void scene_renderer::use_dual_quaternions(bool on) {
    skin_program& skin = skins_[on ? 1 : 0];
    if (!skin.program) {
        skin.program =
            load_program(on ? shaders_.dual_quaternion : shaders_.linear_blend, shader_dir_ / "shading.frag");
        skin.bone_uniforms = find_bone_uniforms(skin.program);
    }
    current_ = on ? 1 : 0;
}

scene_renderer::~scene_renderer() {
    for (const skin_program& skin : skins_)
        if (skin.program) glDeleteProgram(skin.program);
    glDeleteProgram(line_program_);
    glDeleteVertexArrays(1, &line_vao_);
    glDeleteBuffers(1, &line_buffer_);
}

void scene_renderer::draw(const std::vector<bone_pose>& bone_poses, const orbit_camera& camera, int width,
                          int height, const draw_options& options) {
    const glm::mat4 view = camera.view();
    const glm::mat4 projection = camera.projection(static_cast<float>(width) / static_cast<float>(height));

    glClearColor(0.93f, 0.94f, 0.96f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);

    const skin_program& skin = skins_[current_];
    glUseProgram(skin.program);
    set_matrices(skin.program, model_matrix(), view, projection);
    const glm::vec3 eye = camera.position();
    glUniform3f(glGetUniformLocation(skin.program, "camera_position"), eye.x, eye.y, eye.z);
    glUniform3f(glGetUniformLocation(skin.program, "albedo"), 0.78f, 0.62f, 0.52f);
    upload_bone_uniforms(skin.bone_uniforms, bone_poses); // stage 2

    glPolygonMode(GL_FRONT_AND_BACK, options.wireframe ? GL_LINE : GL_FILL);
    mesh_.draw();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    if (options.skeleton) draw_skeleton(bone_poses, view, projection);
}

void scene_renderer::draw_skeleton(const std::vector<bone_pose>& bone_poses, const glm::mat4& view,
                                   const glm::mat4& projection) {
    const std::vector<line_vertex> lines = skeleton_lines(model_.bones, bone_poses);
    glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(line_vertex)), lines.data(),
                 GL_STREAM_DRAW);
    glDisable(GL_DEPTH_TEST); // the skeleton is inside the body: draw it on top
    glUseProgram(line_program_);
    set_matrices(line_program_, model_matrix(), view, projection);
    glBindVertexArray(line_vao_);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
    glPointSize(5.f);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(lines.size()));
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

} // namespace fw
