#pragma once
// Draws one frame of the scene: the skinned figure (with the vertex shader of the student or of the
// reference) and, when asked, the skeleton over it. Used by the window and by headless rendering.

#include "app/camera.hpp"
#include "gl/gpu_mesh.hpp"
#include "model/model.hpp"
#include "stages.hpp"

#include <filesystem>
#include <memory>

namespace fw {

struct draw_options {
    bool skeleton = false;
    bool wireframe = false;
};

class scene_renderer {
  public:
    // Compiles the programs (throws shader_error with the file and line) and uploads the mesh.
    scene_renderer(const model& m, const std::filesystem::path& vertex_shader,
                   const std::filesystem::path& shader_dir);
    ~scene_renderer();
    scene_renderer(const scene_renderer&) = delete;
    scene_renderer& operator=(const scene_renderer&) = delete;

    // Clears and draws into the bound framebuffer, whose size gives the aspect ratio.
    void draw(const std::vector<bone_pose>& bone_poses, const orbit_camera& camera, int width, int height,
              const draw_options& options);

  private:
    void draw_skeleton(const std::vector<bone_pose>& bone_poses, const glm::mat4& view,
                       const glm::mat4& projection);

    const model& model_;
    gpu_mesh mesh_;
    GLuint skin_program_ = 0, line_program_ = 0;
    bone_uniform_locations bone_uniforms_{}; // stage 2: looked up once, after linking
    GLuint line_vao_ = 0, line_buffer_ = 0;
};

} // namespace fw
