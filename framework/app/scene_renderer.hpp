#pragma once
// Draws one frame of the scene: the skinned figure (with the vertex shader of the student or of the
// reference: linear blend skinning, or stage 6's dual quaternions) and, when asked, the skeleton
// over it. Used by the window and by headless rendering.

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

// The two skinning shaders a program can draw with: stage 3's and stage 6's.
struct skinning_shaders {
    std::filesystem::path linear_blend, dual_quaternion;
};

class scene_renderer {
  public:
    // Compiles the programs (throws shader_error with the file and line) and uploads the mesh. The
    // skinning shader not drawn with yet is compiled when it is first chosen.
    scene_renderer(const model& m, const skinning_shaders& shaders, bool dual_quaternions,
                   const std::filesystem::path& shader_dir);
    ~scene_renderer();
    scene_renderer(const scene_renderer&) = delete;
    scene_renderer& operator=(const scene_renderer&) = delete;

    // Switches the skinning; throws shader_error, keeping the current one, when the other's shader
    // does not compile.
    void use_dual_quaternions(bool on);
    bool dual_quaternions() const { return current_ == 1; }

    // Clears and draws into the bound framebuffer, whose size gives the aspect ratio.
    void draw(const std::vector<bone_pose>& bone_poses, const orbit_camera& camera, int width, int height,
              const draw_options& options);

  private:
    void draw_skeleton(const std::vector<bone_pose>& bone_poses, const glm::mat4& view,
                       const glm::mat4& projection);

    const model& model_;
    gpu_mesh mesh_;
    struct skin_program {
        GLuint program = 0;
        bone_uniform_locations bone_uniforms{}; // stage 2: looked up once, after linking
    };
    skinning_shaders shaders_;
    std::filesystem::path shader_dir_;
    skin_program skins_[2]; // linear blend, dual quaternion
    int current_ = 0;
    GLuint line_program_ = 0;
    GLuint line_vao_ = 0, line_buffer_ = 0;
};

} // namespace fw
