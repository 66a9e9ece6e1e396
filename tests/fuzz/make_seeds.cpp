// Writes the binary seed corpora of the loader fuzzers into corpus/<target>/ under the folder given:
// a few small files each, valid and nearly valid, from which libFuzzer mutates. Run by hand when
// the format changes (tests/fuzz/README.md); the files are committed. The config seeds are text,
// written by hand.

#include "model/byte_writer.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& bytes) {
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

// `count` bones, each the child of the one before, offsets along z, rotations about z.
std::string skeleton(int count) {
    fw::byte_writer w;
    w.u32(static_cast<std::uint32_t>(count));
    for (int i = 0; i < count; ++i) {
        w.i32(i - 1);
        w.vec3({0.f, 0.f, 0.25f * static_cast<float>(i)});
        w.quat_wxyz(glm::angleAxis(0.1f * static_cast<float>(i), glm::vec3(0.f, 0.f, 1.f)));
    }
    return w.data();
}

// A quad of two triangles over `bones` bones, preceded by the fuzzers' bone count byte.
std::string quad(std::uint8_t bones) {
    fw::byte_writer w;
    w.u8(bones);
    w.u32(4), w.u32(6);
    for (std::uint32_t i = 0; i < 4; ++i) {
        const float f = static_cast<float>(i);
        w.vec3({f, 2.f * f, -f});
        w.vec3({0.f, 0.f, i % 2 == 0 ? 1.f : -1.f});
        w.u8(static_cast<std::uint8_t>(i % bones)), w.u8(static_cast<std::uint8_t>((i + 1) % bones));
        w.u8(static_cast<std::uint8_t>(255 - 50 * i)), w.u8(static_cast<std::uint8_t>(50 * i));
    }
    for (std::uint32_t index : {0u, 1u, 2u, 2u, 3u, 0u}) w.u32(index);
    return w.data();
}

// One triangle with one bone, weights 254 + 0 (the lower tolerance).
std::string triangle() {
    fw::byte_writer w;
    w.u8(1);
    w.u32(3), w.u32(3);
    for (std::uint32_t i = 0; i < 3; ++i) {
        w.vec3({static_cast<float>(i), 0.f, 0.f});
        w.vec3({0.f, 1e-3f, 0.f});
        w.u8(0), w.u8(0), w.u8(254), w.u8(0);
    }
    for (std::uint32_t index : {0u, 1u, 2u}) w.u32(index);
    return w.data();
}

// A pose of `bones` records, preceded by the fuzzers' bone count byte.
std::string pose(std::uint8_t bones) {
    fw::byte_writer w;
    w.u8(bones);
    for (int b = 0; b < bones; ++b) {
        w.quat_wxyz(glm::angleAxis(0.2f * static_cast<float>(b), glm::vec3(1.f, 0.f, 0.f)));
        w.f32(1.f + 0.5f * static_cast<float>(b % 3));
        w.vec3({static_cast<float>(b), -1.f, 0.5f});
    }
    return w.data();
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s tests/fuzz/corpus\n", argv[0]);
        return 2;
    }
    const fs::path corpus = argv[1];
    const fs::path skeletons = corpus / "fuzz_skeleton", meshes = corpus / "fuzz_mesh",
                   poses = corpus / "fuzz_pose";
    write(skeletons / "one_bone.bin", skeleton(1));
    write(skeletons / "three_bones.bin", skeleton(3));
    write(skeletons / "sixty_four_bones.bin", skeleton(64));
    write(skeletons / "truncated.bin", skeleton(3).substr(0, 99));

    write(meshes / "quad_3_bones.bin", quad(3));
    write(meshes / "triangle_1_bone.bin", triangle());
    write(meshes / "truncated.bin", quad(3).substr(0, 100));

    write(poses / "one_bone.bin", pose(1));
    write(poses / "three_bones.bin", pose(3));
    write(poses / "sixty_four_bones.bin", pose(64));
    write(poses / "partial_record.bin", pose(3).substr(0, 1 + 2 * 32 + 20));
    return 0;
}
