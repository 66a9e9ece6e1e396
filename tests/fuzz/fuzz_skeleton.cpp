// libFuzzer target: fw::parse_skeleton (skeleton.bin, assets/FORMAT.md) on arbitrary bytes.
// A refusal must be an fw::asset_error naming the file. What loads must keep the format's promises
// (1..max_bones bones, bone 0 the only root, every parent before its child, finite offsets, unit
// rotations) and be exactly the file's values: written back, it gives the same bytes.

#include "fuzz_check.hpp"
#include "model/byte_writer.hpp"
#include "model/load_model.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name = "skeleton.bin";
    std::vector<bone> bones;
    try {
        bones = fw::parse_skeleton(fuzz::bytes(data, size), name);
    } catch (const fw::asset_error& e) {
        FUZZ_CHECK(fuzz::names_file(e.what(), name));
        return 0;
    }

    FUZZ_CHECK(!bones.empty() && bones.size() <= static_cast<std::size_t>(max_bones));
    FUZZ_CHECK(bones[0].parent_id == -1);
    fw::byte_writer written;
    written.u32(static_cast<std::uint32_t>(bones.size()));
    for (std::size_t i = 0; i < bones.size(); ++i) {
        const bone& b = bones[i];
        if (i > 0) FUZZ_CHECK(b.parent_id >= 0 && static_cast<std::size_t>(b.parent_id) < i);
        FUZZ_CHECK(std::isfinite(b.offset.x) && std::isfinite(b.offset.y) && std::isfinite(b.offset.z));
        FUZZ_CHECK(std::abs(glm::length(b.rotation) - 1.f) <= 1e-3f);
        written.i32(b.parent_id);
        written.vec3(b.offset);
        written.quat_wxyz(b.rotation);
    }
    FUZZ_CHECK(written.data() == fuzz::bytes(data, size));
    return 0;
}
