#pragma once
// What a student implements: one function (or two) per stage of the assignment, each callable on its
// own so that the grader can check every stage separately. student/stages.cpp and
// reference/stages.cpp both implement this header; the app (framework/app) composes the functions.
// Stage 3 is not here: it is the vertex shader, shaders/skinning.vert.

#include "gl/gl.hpp"
#include "model/model.hpp"

#include <array>
#include <vector>

// Stage 1. Static pose.
// `pose` holds one transform per bone, relative to the bone's parent. Returns one `bone_pose` per
// bone that maps rest-pose vertices to the posed model: a root copies its transform; any other bone
// is its parent's computed transform multiplied on the left: result[parent] * pose[i].
std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose);

// Stage 2. Bone uniforms.
// The uniform locations of bone_rotation[i], bone_translation[i] and bone_scale[i], i < 64.
struct bone_uniform_locations {
    std::array<GLint, max_bones> rotation;
    std::array<GLint, max_bones> translation;
    std::array<GLint, max_bones> scale;
};
// Looks up the locations in a linked `program` (-1 where the program has no such uniform).
bone_uniform_locations find_bone_uniforms(GLuint program);
// Sets the uniforms of every bone in `bone_poses` on the program in use (glUseProgram was called).
// Rotations go as vec4 (w, x, y, z).
void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses);

// Stage 4. Interpolation between the poses.
struct pose_blend {
    int current = 0; // the pose we come from
    int next = 0;    // the pose we go to: current + 1, wrapping around to 0 after the last
    float t = 0.f;   // how far we are from current to next, in [0, 1)
};
// Which two poses the animation is between at `time` (one pose per time unit), and how far.
pose_blend choose_poses(float time, int pose_count);
// One bone's transform a fraction `t` of the way from `a` to `b`: slerp for rotation, mix for the rest.
bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t);

// Stage 5. Easing: maps the interpolation parameter in [0, 1] to [0, 1], 0 -> 0 and 1 -> 1.
float ease(float t);
