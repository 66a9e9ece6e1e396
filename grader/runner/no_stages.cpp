// Stage functions that all refuse to run, for the children that need none: the runner must load
// some libstages.so, and stage 3 runs the student's shader with the grader's own uniforms, without
// the reference (which the student kit does not have) or the student's C++ (which may not compile).

#include "stages.hpp"

#include <stdexcept>

namespace {
[[noreturn]] void none(const char* function) {
    throw std::logic_error(std::string(function) + " called where the grader runs no stage functions");
}
} // namespace

std::vector<bone_pose> compose_pose(const std::vector<bone>&, const pose&) {
    none("compose_pose");
}
bone_uniform_locations find_bone_uniforms(GLuint) {
    none("find_bone_uniforms");
}
void upload_bone_uniforms(const bone_uniform_locations&, const std::vector<bone_pose>&) {
    none("upload_bone_uniforms");
}
pose_blend choose_poses(float, int) {
    none("choose_poses");
}
bone_pose interpolate(const bone_pose&, const bone_pose&, float) {
    none("interpolate");
}
float ease(float) {
    none("ease");
}
