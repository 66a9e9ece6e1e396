// Practice 10: skeletal animation. This is your file: fill in the stages one by one.
// The other file you edit is shaders/skinning.vert (stage 3).
//
// Build and run:   cmake --preset default && cmake --build --preset default
//                  build/default/student/skinning_student
// Check yourself:  see student/README.md (in Russian: student/README.ru.md), "Check yourself".
//
// Until a stage is done its function returns a neutral value, so the program runs from day one:
// the model stands in its rest pose.

#include "stages.hpp"

#include <cmath>
#include <string>

// TODO Stage 1. Static pose.
// `pose` is one of the six fixed poses in `poses`: one transform per bone, given RELATIVE TO THE
// PARENT BONE. Compute one `bone_pose` per bone, the transform of the whole chain:
//   - a root bone (bones[i].parent_id == -1) copies its transform from the pose;
//   - any other bone takes its transform from the pose and multiplies it ON THE LEFT by the
//     already computed transform of its parent:  result[i] = result[parent] * pose[i].
// N.B. bones are topologically sorted: a parent always comes before its children, so one pass
// from 0 to bones.size() - 1 is enough.
// Hint: `bone_pose` already has operator* (framework/math/bone_pose.hpp).
std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    (void)pose;
    return std::vector<bone_pose>(bones.size()); // identity for every bone: the rest pose
}

// TODO Stage 2. Bone uniforms.
// The vertex shader has three uniform arrays of 64 elements:
//   uniform vec4 bone_rotation[64]; uniform vec3 bone_translation[64]; uniform float bone_scale[64];
// Fill the three arrays of locations with glGetUniformLocation. The names can be made with
//   "bone_rotation[" + std::to_string(i) + "]"
bone_uniform_locations find_bone_uniforms(GLuint program) {
    (void)program;
    bone_uniform_locations locations;
    locations.rotation.fill(-1); // -1 is "no such uniform": glUniform* ignores it
    locations.translation.fill(-1);
    locations.scale.fill(-1);
    return locations;
}

// TODO Stage 2. Bone uniforms (continued).
// At render time set the uniforms of every bone from the computed transforms:
// glUniform4f for the rotation, glUniform3f for the translation, glUniform1f for the scale.
// N.B. the quaternion goes in the order (w, x, y, z), the order in which glm::quat keeps it in memory
// too. Either name the components, glUniform4f(location, q.w, q.x, q.y, q.z), or pass its memory,
// glUniform4fv(location, 1, &q[0]) (or glm::value_ptr(q), from <glm/gtc/type_ptr.hpp>).
void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    (void)locations;
    (void)bone_poses;
}

// TODO Stage 4. Interpolation between the poses (choosing the poses).
// Compute the number of the current pose from the time, for example floor(time); the next pose is
// current + 1. There are `pose_count` poses: after the last one the animation starts again from
// pose 0 (wrap around, also for large times). The interpolation parameter is, for example,
//   t = time - floor(time).
pose_blend choose_poses(float time, int pose_count) {
    (void)time;
    (void)pose_count;
    return pose_blend{}; // always pose 0, t = 0
}

// TODO Stage 4. Interpolation between the poses (one bone).
// When computing the transforms of stage 1, do not just take a pose's transform: interpolate the
// two neighbouring poses. N.B. glm::slerp interpolates quaternions, glm::mix scales and translations.
bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    (void)b;
    (void)t;
    return a;
}

// TODO Stage 5. Easing.
// Apply an easing function to the interpolation parameter, for example 3t^2 - 2t^3.
float ease(float t) {
    return t; // no easing yet
}
