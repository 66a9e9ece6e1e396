// The figures of the slides that the programs' own flags do not make (slides/CMakeLists.txt runs it):
//   slide_figures ease FILE            the reference's ease() sampled on [0, 1], a table for pgfplots
//   slide_figures rest-pose FILE WxH [MODEL_DIR]
//                                      the rest pose (every bone_pose the identity) with the skeleton,
//                                      of assets/human or of another character (an imported one)
// It links the reference's stages, so the curve is the reference's and the uniforms are uploaded the
// reference's way.

#include "app/camera.hpp"
#include "app/scene_renderer.hpp"
#include "gl/headless_context.hpp"
#include "gl/image_file.hpp"
#include "gl/render_target.hpp"
#include "model/load_model.hpp"
#include "stages.hpp"

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

namespace {

const std::filesystem::path source_dir = SKINNING_SOURCE_DIR;

void write_ease_table(const std::filesystem::path& file) {
    std::ofstream out(file);
    out << "t eased\n";
    const int samples = 100;
    for (int i = 0; i <= samples; ++i) {
        const float t = static_cast<float>(i) / samples;
        char line[64];
        std::snprintf(line, sizeof line, "%.2f %.6f\n", static_cast<double>(t), static_cast<double>(ease(t)));
        out << line;
    }
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

void render_rest_pose(const std::filesystem::path& file, const std::string& size,
                      const std::filesystem::path& model_dir) {
    int width = 0, height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16)
        throw std::runtime_error("size '" + size + "' is not WIDTHxHEIGHT");
    const model m = fw::load_model(model_dir);
    fw::headless_context context;
    fw::scene_renderer renderer(m, {source_dir / "reference" / "skinning.vert", {}}, false,
                                source_dir / "shaders");
    fw::render_target target(width, height);
    target.bind();
    const std::vector<bone_pose> rest(m.bones.size()); // identity: the model as modelled
    renderer.draw(rest, fw::orbit_camera{}, width, height, fw::draw_options{.skeleton = true});
    fw::write_image(file, target.read());
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.size() == 2 && args[0] == "ease") {
            write_ease_table(args[1]);
        } else if ((args.size() == 3 || args.size() == 4) && args[0] == "rest-pose") {
            render_rest_pose(args[1], args[2],
                             args.size() == 4 ? std::filesystem::path(args[3])
                                              : source_dir / "assets" / "human");
        } else {
            std::cerr << "usage: slide_figures ease FILE\n"
                         "       slide_figures rest-pose FILE.png WIDTHxHEIGHT [MODEL_DIR]\n";
            return 2;
        }
    } catch (const std::exception& e) {
        std::cerr << "slide_figures: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
