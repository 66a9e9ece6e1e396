#pragma once
// The mistake models' questions. Each stage names a mistake by trying the ways of computing its
// answer (the right way and the wrong ways students take) against what the student's code gave.
// The code of those ways computes the stage's answer, so the student kit must not hold it: it lives
// in grader/instructor_only/, which the kit leaves out. The checks ask for the ways' outputs as
// they ask the reference (grading_context::reference): in the instructor's grader the code there
// answers (with_mistake_models), and when the kit is made (`grade --write-golden`) the answers are
// recorded in the golden data beside the reference's, where the kit's grader finds them.
//
// The tasks are numbered after the runner's (runner/protocol.hpp), in the golden data's one list of
// answers. Each request holds only public inputs, so that one grading of the reference asks every
// question a grading of any student asks.

#include "core/task_source.hpp"
#include "model/model.hpp"

#include <cstdint>
#include <memory>

namespace grader {

inline constexpr task composition_ways = static_cast<task>(101); // stage 1: the compose request
inline constexpr task blend_ways = static_cast<task>(102);       // stage 4: the interpolate request
inline constexpr task easing_ways = static_cast<task>(103);      // stage 5: the ease request
inline constexpr task skinning_ways = static_cast<task>(104);    // stage 3: the skinning request's sets
inline constexpr task dq_skinning_ways = static_cast<task>(105); // stage 6: a skinning request

// Stage 1's ways of composing a bone's transform from its parent's, part by part: how many of
// each, in the order stage1_static_pose.cpp names them (0 is the right way).
inline constexpr std::size_t parent_source_count = 4, rotation_way_count = 3, scale_way_count = 3,
                             translation_way_count = 7;
// Stage 4's ways of blending a rotation, and a scale or translation (0 is the right way).
inline constexpr std::size_t rotation_blend_count = 8, mix_blend_count = 7;

// Stage 3's ways of moving a vertex by one bone, in the order stage3_skinning.cpp names them (0 is
// the right way): for points, and for normals one bone at a time, then the normals' ways that
// blend the two bones' matrices first and move the normal by the blend.
inline constexpr std::size_t point_skinning_way_count = 9, normal_skinning_way_count = 8,
                             blended_normal_way_count = 2;

// Stage 6's ways of dual-quaternion skinning, in the order stage6_dual_quaternions.cpp names them (0
// is the right way), each giving a vertex's world position, and its world normal.
inline constexpr std::size_t dq_point_way_count = 12, dq_normal_way_count = 6;

// The known easings stage 5 names, in order.
std::size_t known_easing_count();

// A source that answers the mistake models' tasks itself and passes every other task to
// `reference`. Only the instructor's grader has one: in the student kit (no
// grader/instructor_only/) it throws grader_error, and the kit grades in public mode instead.
std::unique_ptr<task_source> with_mistake_models(const task_source& reference, const model& human);

} // namespace grader
