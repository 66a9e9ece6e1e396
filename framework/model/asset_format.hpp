#pragma once
// The on-disk layout of a model: the course's 2021 format, little-endian. See assets/FORMAT.md.

#include <cstddef>
#include <string>

namespace asset_format {

inline constexpr std::size_t vertex_record_size =
    28; // f32 position[3], f32 normal[3], u8 bone_id[2], u8 bone_weight[2]
inline constexpr std::size_t index_size = 4;       // u32
inline constexpr std::size_t mesh_header_size = 8; // u32 vertex_count, u32 index_count
inline constexpr std::size_t bone_record_size =
    32; // i32 parent_id, f32 offset[3], f32 rotation[4] (w, x, y, z)
inline constexpr std::size_t skeleton_header_size = 4; // u32 bone_count
inline constexpr std::size_t pose_record_size =
    32; // f32 rotation[4] (w, x, y, z), f32 scale, f32 translation[3]

inline constexpr const char* mesh_file = "mesh.bin";
inline constexpr const char* skeleton_file = "skeleton.bin";
// The course's 2021 starter code named the same two files so; a folder may use either name of each.
inline constexpr const char* mesh_file_2021 = "human.bin";
inline constexpr const char* skeleton_file_2021 = "bones.bin";
// A model has as many poses as there are files pose_0.bin, pose_1.bin, ... numbered on from 0.
inline std::string pose_file(int index) {
    return "pose_" + std::to_string(index) + ".bin";
}

} // namespace asset_format
