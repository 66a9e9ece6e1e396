#include "model/save_model.hpp"

#include "model/asset_format.hpp"
#include "model/byte_writer.hpp"

#include <bit>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fw {
namespace {

void save(const std::filesystem::path& path, const byte_writer& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data().data(), static_cast<std::streamsize>(bytes.data().size()));
    if (!out) throw std::runtime_error(path.string() + ": cannot write the file");
}

} // namespace

void save_model(const std::filesystem::path& folder, const model& m) {
    std::filesystem::create_directories(folder);

    byte_writer mesh_bytes;
    mesh_bytes.u32(static_cast<std::uint32_t>(m.skin.vertices.size()));
    mesh_bytes.u32(static_cast<std::uint32_t>(m.skin.indices.size()));
    for (const vertex& v : m.skin.vertices) {
        mesh_bytes.vec3(v.position);
        mesh_bytes.vec3(v.normal);
        mesh_bytes.u8(v.bone_id[0]), mesh_bytes.u8(v.bone_id[1]);
        mesh_bytes.u8(v.bone_weight[0]), mesh_bytes.u8(v.bone_weight[1]);
    }
    for (std::uint32_t index : m.skin.indices) mesh_bytes.u32(index);
    save(folder / asset_format::mesh_file, mesh_bytes);

    byte_writer skeleton_bytes;
    skeleton_bytes.u32(static_cast<std::uint32_t>(m.bones.size()));
    for (const bone& b : m.bones) {
        skeleton_bytes.i32(b.parent_id);
        skeleton_bytes.vec3(b.offset);
        skeleton_bytes.quat_wxyz(b.rotation);
    }
    save(folder / asset_format::skeleton_file, skeleton_bytes);

    for (std::size_t i = 0; i < m.poses.size(); ++i) {
        byte_writer pose_bytes;
        for (const bone_pose& p : m.poses[i]) {
            pose_bytes.quat_wxyz(p.rotation);
            pose_bytes.f32(p.scale);
            pose_bytes.vec3(p.translation);
        }
        save(folder / asset_format::pose_file(static_cast<int>(i)), pose_bytes);
    }
}

} // namespace fw
