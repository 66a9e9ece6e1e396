#pragma once
// The grader's own way to set and read the three bone arrays, independent of the student's
// stage 2, so that stage 3 is graded with correct uniforms and stage 2 is read back honestly.

#include "stages.hpp"

namespace grader {

bone_uniform_locations grader_bone_uniforms(GLuint program);

// Sets bones [0, count) from `poses` (the rest keep their values). Rotation as (w, x, y, z).
void fill_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& poses);
void fill_bone_uniforms(const bone_uniform_locations& locations, const bone_pose& pose, int count);

// A value no upload produces: every component -7.
bone_pose sentinel_pose();

// Reads bone i back from the program's uniforms.
bone_pose read_bone_uniform(GLuint program, const bone_uniform_locations& locations, int i);

} // namespace grader
