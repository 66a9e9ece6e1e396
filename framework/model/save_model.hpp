#pragma once
// Writes a model in the course's 2021 layout (assets/FORMAT.md). Used by the offline generator and
// by tests that need valid files to start from.

#include "model/model.hpp"

#include <filesystem>

namespace fw {

// Writes mesh.bin, skeleton.bin and pose_<i>.bin into `folder` (created if missing).
// Throws std::runtime_error naming the file when it cannot be written.
void save_model(const std::filesystem::path& folder, const model& m);

} // namespace fw
