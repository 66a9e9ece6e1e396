#include "model/save_model.hpp"

#include "model/asset_format.hpp"

#include <bit>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fw {
namespace {

// Little-endian bytes, whatever the host: the files must be identical on every machine.
class byte_writer {
  public:
    void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void vec3(const glm::vec3& v) { f32(v.x), f32(v.y), f32(v.z); }
    void quat_wxyz(const glm::quat& q) { f32(q.w), f32(q.x), f32(q.y), f32(q.z); }

    void save(const std::filesystem::path& path) const {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
        if (!out) throw std::runtime_error(path.string() + ": cannot write the file");
    }

  private:
    std::string bytes_;
};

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
    mesh_bytes.save(folder / asset_format::mesh_file);

    byte_writer skeleton_bytes;
    skeleton_bytes.u32(static_cast<std::uint32_t>(m.bones.size()));
    for (const bone& b : m.bones) {
        skeleton_bytes.i32(b.parent_id);
        skeleton_bytes.vec3(b.offset);
        skeleton_bytes.quat_wxyz(b.rotation);
    }
    skeleton_bytes.save(folder / asset_format::skeleton_file);

    for (std::size_t i = 0; i < m.poses.size(); ++i) {
        byte_writer pose_bytes;
        for (const bone_pose& p : m.poses[i]) {
            pose_bytes.quat_wxyz(p.rotation);
            pose_bytes.f32(p.scale);
            pose_bytes.vec3(p.translation);
        }
        pose_bytes.save(folder / asset_format::pose_file(static_cast<int>(i)));
    }
}

} // namespace fw
