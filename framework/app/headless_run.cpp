#include "app/headless_run.hpp"

#include "app/animation.hpp"
#include "app/scene_renderer.hpp"
#include "gl/headless_context.hpp"
#include "gl/image_file.hpp"
#include "gl/render_target.hpp"

#include <cstdio>

namespace fw {

std::string frame_file_name(float time) {
    char name[64];
    std::snprintf(name, sizeof name, "t_%.3f.png", static_cast<double>(time));
    return name;
}

std::vector<std::filesystem::path> run_headless(const model& m, const app_options& options) {
    headless_context context;
    scene_renderer renderer(m, {options.vertex_shader, options.dq_vertex_shader}, options.dual_quaternions,
                            options.shader_dir);
    render_target target(options.width, options.height);
    const orbit_camera camera;
    const draw_options draw{options.skeleton, options.wireframe};
    std::filesystem::create_directories(options.out_dir);

    std::vector<std::filesystem::path> written;
    auto render = [&](const std::vector<bone_pose>& bone_poses, const std::string& name) {
        target.bind();
        renderer.draw(bone_poses, camera, options.width, options.height, draw);
        written.push_back(options.out_dir / name);
        write_image(written.back(), target.read());
    };
    for (float time : options.render_times) render(animate(m, time), frame_file_name(time));
    if (options.render_poses)
        for (int k = 0; k < static_cast<int>(m.poses.size()); ++k)
            render(static_pose(m, k), "pose_" + std::to_string(k) + ".png");
    return written;
}

} // namespace fw
