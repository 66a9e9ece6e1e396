// The program shared by skinning_student and skinning_reference: they differ only in the stage
// functions they link and in their default vertex shaders (SKINNING_PROGRAM, SKINNING_VERTEX_SHADER,
// SKINNING_DQ_VERTEX_SHADER).

#include "app/headless_run.hpp"
#include "app/options.hpp"
#include "app/window_run.hpp"
#include "model/load_model.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    const std::string program = SKINNING_PROGRAM;
    fw::app_options options;
    try {
        options = fw::parse_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const fw::usage_error& e) {
        std::cerr << program << ": " << e.what() << "\n\n" << fw::usage(program);
        return 2;
    }
    if (options.help) {
        std::cout << fw::usage(program);
        return 0;
    }
    const std::filesystem::path source = SKINNING_SOURCE_DIR;
    if (options.assets.empty()) options.assets = source / "assets" / "human";
    if (options.vertex_shader.empty()) options.vertex_shader = source / SKINNING_VERTEX_SHADER;
    if (options.dq_vertex_shader.empty()) options.dq_vertex_shader = source / SKINNING_DQ_VERTEX_SHADER;
    options.shader_dir = source / "shaders";

    try {
        const model m = fw::load_model(options.assets);
        if (!options.headless()) return fw::run_window(m, options, "Practice 10: " + program);
        for (const auto& file : fw::run_headless(m, options)) std::cout << file.string() << '\n';
        return 0;
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << '\n';
        return 1;
    }
}
