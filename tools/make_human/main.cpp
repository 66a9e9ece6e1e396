// Writes a generated model into a folder:
//   make_human assets/human                  the standard human
//   make_human --variant assets/short_human  the short human (human::short_plan, body_plan.hpp)

#include "make_human.hpp"

#include "model/save_model.hpp"

#include <exception>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
    const bool variant = argc == 3 && std::string(argv[1]) == "--variant";
    if (argc != 2 + variant || std::string(argv[argc - 1]).rfind("-", 0) == 0) {
        std::cerr << "usage: make_human OUTPUT_FOLDER            the standard human (assets/human)\n"
                     "       make_human --variant OUTPUT_FOLDER  the short human (assets/short_human)\n"
                     "  writes mesh.bin, skeleton.bin and pose_0.bin, pose_1.bin, ... into OUTPUT_FOLDER\n";
        return 2;
    }
    const char* folder = argv[argc - 1];
    try {
        const model m = make_human(variant ? human::short_plan() : human::standard_plan());
        fw::save_model(folder, m);
        std::cout << "make_human: " << m.skin.vertices.size() << " vertices, " << m.skin.indices.size() / 3
                  << " triangles, " << m.bones.size() << " bones, " << m.poses.size() << " poses -> "
                  << folder << "\n";
    } catch (const std::exception& e) {
        std::cerr << "make_human: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
