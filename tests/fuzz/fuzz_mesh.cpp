// libFuzzer target: fw::parse_mesh (mesh.bin, assets/FORMAT.md) on arbitrary bytes. The first byte
// is the skeleton's bone count (modulo 66: 0 and 65 are out of range), the rest the file.
// A bad bone count must be refused with std::invalid_argument, and only a bad one; a bad file with
// an fw::asset_error naming the file. What loads must keep the format's promises (whole triangles,
// indices and bone ids in range, weights summing to 255 +- 1, finite positions, finite non-zero
// normals) and be exactly the file's values: written back, it gives the same bytes.

#include "counted_input.hpp"
#include "model/byte_writer.hpp"
#include "model/load_model.hpp"

#include <cmath>

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    int bone_count = 0;
    const auto loaded = fuzz::parse_counted(
        data, size, "mesh.bin",
        [](std::string_view file, const std::string& name, int count) {
            return fw::parse_mesh(file, name, count);
        },
        bone_count);
    if (!loaded) return 0;
    const std::string_view file = fuzz::bytes(data + 1, size - 1); // what loaded, for the round trip
    const mesh& m = *loaded;

    FUZZ_CHECK(!m.vertices.empty());
    FUZZ_CHECK(!m.indices.empty() && m.indices.size() % 3 == 0);
    fw::byte_writer written;
    written.u32(static_cast<std::uint32_t>(m.vertices.size()));
    written.u32(static_cast<std::uint32_t>(m.indices.size()));
    for (const vertex& v : m.vertices) {
        FUZZ_CHECK(finite(v.position) && finite(v.normal));
        FUZZ_CHECK(glm::length(v.normal) >= 1e-6f);
        FUZZ_CHECK(v.bone_id[0] < bone_count && v.bone_id[1] < bone_count);
        const int weight_sum = v.bone_weight[0] + v.bone_weight[1];
        FUZZ_CHECK(weight_sum >= 254 && weight_sum <= 256);
        written.vec3(v.position);
        written.vec3(v.normal);
        written.u8(v.bone_id[0]), written.u8(v.bone_id[1]);
        written.u8(v.bone_weight[0]), written.u8(v.bone_weight[1]);
    }
    for (std::uint32_t index : m.indices) {
        FUZZ_CHECK(index < m.vertices.size());
        written.u32(index);
    }
    FUZZ_CHECK(written.data() == file);
    return 0;
}
