// The figures of the slides that the programs' own flags do not make (slides/CMakeLists.txt runs it):
//   slide_figures ease FILE            the reference's ease() sampled on [0, 1], a table for pgfplots
//   slide_figures rest-pose FILE WxH [MODEL_DIR]
//                                      the rest pose (every bone_pose the identity) with the skeleton,
//                                      of assets/human or of another character (an imported one)
//   slide_figures candy-wrapper FILE WxH
//                                      a tube of two bones, the second twisted by 160 degrees about
//                                      the tube, skinned by linear blend (left) and by dual
//                                      quaternions (right): stage 6's picture of what it fixes
// It links the reference's stages, so the curve is the reference's and the uniforms are uploaded the
// reference's way.

#include "app/camera.hpp"
#include "app/scene_renderer.hpp"
#include "gl/headless_context.hpp"
#include "gl/image_file.hpp"
#include "gl/render_target.hpp"
#include "model/load_model.hpp"
#include "stages.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <initializer_list>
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

std::pair<int, int> parse_size(const std::string& size) {
    int width = 0, height = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16)
        throw std::runtime_error("size '" + size + "' is not WIDTHxHEIGHT");
    return {width, height};
}

void render_rest_pose(const std::filesystem::path& file, const std::string& size,
                      const std::filesystem::path& model_dir) {
    const auto [width, height] = parse_size(size);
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

// A flat tube along x (the model is Z-up, as the course's), from x = -0.8 to 0.8 at the camera's
// height, closed at both ends: bone 0 holds its left half and bone 1 its right, blended over the
// middle 0.6. Flat, so that a twist shows in its outline where the blend keeps the volume.
constexpr float tube_height = 0.85f, tube_half_length = 0.8f;
const glm::vec2 tube_radii{0.2f, 0.1f}; // across (y) and up (z)

model twisted_tube() {
    model m;
    m.bones = {bone{-1, {-tube_half_length, 0.f, tube_height}}, bone{0, {0.f, 0.f, tube_height}}};
    const int rings = 64, sides = 48;
    auto& vertices = m.skin.vertices;
    auto& indices = m.skin.indices;
    const auto weights = [](float x) {
        const float t = glm::clamp((x + 0.3f) / 0.6f, 0.f, 1.f);
        const auto second = static_cast<std::uint8_t>(std::lround(255.f * t * t * (3.f - 2.f * t)));
        return std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(255 - second), second};
    };
    for (int r = 0; r <= rings; ++r) {
        const float x = -tube_half_length + 2.f * tube_half_length * static_cast<float>(r) / rings;
        for (int k = 0; k < sides; ++k) {
            const float a = 2.f * glm::pi<float>() * static_cast<float>(k) / sides;
            const glm::vec3 on(0.f, tube_radii.x * std::cos(a), tube_radii.y * std::sin(a));
            const glm::vec3 n =
                glm::normalize(glm::vec3(0.f, std::cos(a) / tube_radii.x, std::sin(a) / tube_radii.y));
            vertices.push_back({glm::vec3(x, 0.f, tube_height) + on, n, {0, 1}, weights(x)});
        }
    }
    const auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * sides + k % sides); };
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < sides; ++k) // counter-clockwise seen from outside
            indices.insert(indices.end(), {at(r, k), at(r, k + 1), at(r + 1, k + 1), at(r, k),
                                           at(r + 1, k + 1), at(r + 1, k)});
    // The two ends, each a fan of its own vertices facing out along x.
    for (const int end : {0, rings}) {
        const float x = end == 0 ? -tube_half_length : tube_half_length;
        const glm::vec3 out(end == 0 ? -1.f : 1.f, 0.f, 0.f);
        const auto first = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back({glm::vec3(x, 0.f, tube_height), out, {0, 1}, weights(x)});
        for (int k = 0; k < sides; ++k) {
            vertex v = vertices[at(end, k)];
            v.normal = out;
            vertices.push_back(v);
        }
        for (int k = 0; k < sides; ++k) {
            const std::uint32_t a = first + 1 + static_cast<std::uint32_t>(k),
                                b = first + 1 + static_cast<std::uint32_t>((k + 1) % sides);
            indices.insert(indices.end(), end == 0 ? std::initializer_list<std::uint32_t>{first, b, a}
                                                   : std::initializer_list<std::uint32_t>{first, a, b});
        }
    }
    m.poses.push_back(pose(2));
    return m;
}

// The bones' transforms: bone 1 turned by 160 degrees about the tube's axis, through the joint.
std::vector<bone_pose> twist_pose() {
    const glm::quat turn = glm::angleAxis(glm::radians(160.f), glm::vec3(1.f, 0.f, 0.f));
    const glm::vec3 joint(0.f, 0.f, tube_height);
    return {bone_pose{}, bone_pose{turn, 1.f, joint - turn * joint}};
}

void render_candy_wrapper(const std::filesystem::path& file, const std::string& size) {
    const auto [width, height] = parse_size(size);
    const model m = twisted_tube();
    fw::headless_context context;
    fw::scene_renderer renderer(
        m, {source_dir / "reference" / "skinning.vert", source_dir / "reference" / "skinning_dq.vert"}, false,
        source_dir / "shaders");
    fw::render_target target(width / 2, height);
    fw::orbit_camera camera;
    camera.distance = 1.7f, camera.yaw = 0.12f, camera.pitch = 0.4f;
    fw::image both{width / 2 * 2, height,
                   std::vector<std::uint8_t>(static_cast<std::size_t>(width / 2 * 2) * height * 4)};
    for (int half = 0; half < 2; ++half) {
        renderer.use_dual_quaternions(half == 1);
        target.bind();
        renderer.draw(twist_pose(), camera, width / 2, height, fw::draw_options{.skeleton = true});
        const fw::image one = target.read();
        for (int y = 0; y < height; ++y)
            std::copy_n(one.rgba.begin() + static_cast<std::ptrdiff_t>(y) * one.width * 4, one.width * 4,
                        both.rgba.begin() +
                            (static_cast<std::ptrdiff_t>(y) * both.width + half * one.width) * 4);
    }
    fw::write_image(file, both);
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
        } else if (args.size() == 3 && args[0] == "candy-wrapper") {
            render_candy_wrapper(args[1], args[2]);
        } else {
            std::cerr << "usage: slide_figures ease FILE\n"
                         "       slide_figures rest-pose FILE.png WIDTHxHEIGHT [MODEL_DIR]\n"
                         "       slide_figures candy-wrapper FILE.png WIDTHxHEIGHT\n";
            return 2;
        }
    } catch (const std::exception& e) {
        std::cerr << "slide_figures: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
