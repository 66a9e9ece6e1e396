// libFuzzer target: fw::parse_pose (pose_<i>.bin, assets/FORMAT.md) on arbitrary bytes. The first
// byte is the skeleton's bone count (modulo 66: 0 and 65 are out of range), the rest the file.
// A bad bone count must be refused with std::invalid_argument, and only a bad one; a bad file with
// an fw::asset_error naming the file. What loads must keep the format's promises (one record per
// bone, unit rotations, finite positive scales, finite translations) and be exactly the file's
// values: written back, it gives the same bytes.

#include "counted_input.hpp"
#include "model/byte_writer.hpp"
#include "model/load_model.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    int bone_count = 0;
    const auto loaded = fuzz::parse_counted(
        data, size, "pose_0.bin",
        [](std::string_view file, const std::string& name, int count) {
            return fw::parse_pose(file, name, count);
        },
        bone_count);
    if (!loaded) return 0;
    const std::string_view file = fuzz::bytes(data + 1, size - 1); // what loaded, for the round trip
    const pose& p = *loaded;

    FUZZ_CHECK(p.size() == static_cast<std::size_t>(bone_count));
    fw::byte_writer written;
    for (const bone_pose& b : p) {
        FUZZ_CHECK(std::abs(glm::length(b.rotation) - 1.f) <= 1e-3f);
        FUZZ_CHECK(std::isfinite(b.scale) && b.scale > 0.f);
        FUZZ_CHECK(std::isfinite(b.translation.x) && std::isfinite(b.translation.y) &&
                   std::isfinite(b.translation.z));
        written.quat_wxyz(b.rotation);
        written.f32(b.scale);
        written.vec3(b.translation);
    }
    FUZZ_CHECK(written.data() == file);
    return 0;
}
