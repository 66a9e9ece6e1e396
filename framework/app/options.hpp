#pragma once
// The command line of the two programs (skinning_student, skinning_reference).

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fw {

struct app_options {
    // Headless: --render T1,T2,... writes one PNG per time; --render-poses one per static pose.
    std::vector<float> render_times;
    bool render_poses = false;
    int width = 512, height = 512;             // --size WxH
    std::filesystem::path out_dir = "renders"; // --out DIR

    // Window: --pose K starts on static pose poses[K] (checked against the model once loaded); --frames N
    // exits after N frames;
    // --screenshot FILE saves the last frame.
    std::optional<int> pose;
    std::optional<int> frames;
    std::filesystem::path screenshot;

    bool skeleton = false, wireframe = false; // --skeleton, --wireframe (both modes)
    std::filesystem::path assets;             // --assets DIR
    std::filesystem::path vertex_shader;      // --shader FILE (stage 3's linear blend skinning)
    std::filesystem::path dq_vertex_shader;   // --dq-shader FILE (stage 6's dual quaternions)
    bool dual_quaternions = false;            // --skinning dq (the window's D key switches)
    std::filesystem::path shader_dir;         // the shared shaders (shading.frag, lines.*): set by main
    bool help = false;

    bool headless() const { return !render_times.empty() || render_poses; }
};

struct usage_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Parses argv[1..]; throws usage_error saying which argument is wrong.
app_options parse_options(const std::vector<std::string>& args);

std::string usage(const std::string& program);

} // namespace fw
