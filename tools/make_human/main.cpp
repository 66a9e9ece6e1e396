// Writes the generated human into a folder: make_human assets/human

#include "make_human.hpp"

#include "model/save_model.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_human OUTPUT_FOLDER\n"
                     "  writes mesh.bin, skeleton.bin and pose_0.bin .. pose_5.bin into OUTPUT_FOLDER\n";
        return 2;
    }
    try {
        const model m = make_human();
        fw::save_model(argv[1], m);
        std::cout << "make_human: " << m.skin.vertices.size() << " vertices, " << m.skin.indices.size() / 3
                  << " triangles, " << m.bones.size() << " bones, " << m.poses.size() << " poses -> "
                  << argv[1] << "\n";
    } catch (const std::exception& e) {
        std::cerr << "make_human: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
