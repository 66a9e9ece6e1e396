#pragma once
// Reads a model in the course's 2021 layout (assets/FORMAT.md) and validates every field.
// A bad file is rejected with an asset_error whose message names the file (the path as given),
// what is wrong and where: the record and its byte offset, e.g.
//   "assets/human/mesh.bin: vertex 1234 (byte 34560): bone weights sum to 200 (200 + 0), expected 255"
// The loaded values are exactly the file's values: nothing is normalised or clamped.

#include "model/model.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fw {

// A missing, unreadable, malformed or out-of-range asset file.
struct asset_error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// skeleton.bin: 1 to max_bones bones, topologically sorted, bone 0 the only root.
std::vector<bone> load_skeleton(const std::filesystem::path& file);

// mesh.bin: bone ids are checked against `bone_count` (1 to max_bones, else std::invalid_argument).
mesh load_mesh(const std::filesystem::path& file, int bone_count);

// pose_<i>.bin: must hold exactly `bone_count` (1 to max_bones, else std::invalid_argument) records.
pose load_pose(const std::filesystem::path& file, int bone_count);

// The same checks on a file's bytes already in memory (the fuzz targets use these); `name` stands
// for the file's path in the messages. The functions above read the file and call these.
std::vector<bone> parse_skeleton(std::string_view bytes, const std::string& name);
mesh parse_mesh(std::string_view bytes, const std::string& name, int bone_count);
pose parse_pose(std::string_view bytes, const std::string& name, int bone_count);

// The files of the model in `folder` (names in asset_format.hpp, rules in assets/FORMAT.md): the
// skeleton and the mesh under our name or the course's 2021 one (human.bin, bones.bin), and the
// poses pose_0.bin, pose_1.bin, ... up to the first number missing. Only looks at the names: throws
// asset_error naming the folder when it is not a folder, when it holds both names of one file, or
// when it has no pose_0.bin.
struct model_files {
    std::filesystem::path skeleton, mesh;
    std::vector<std::filesystem::path> poses; // at least one
};
model_files find_model_files(const std::filesystem::path& folder);

// Reads and checks every file that find_model_files names.
model load_model(const std::filesystem::path& folder);

} // namespace fw
