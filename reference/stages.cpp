// The reference solution: all five stages, behind the same interface as the student's skeleton.

#include "stages.hpp"

#include <cmath>
#include <string>

// Stage 1. Static pose.
std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> result(bones.size());
    for (std::size_t i = 0; i < bones.size(); ++i) {
        const int parent = bones[i].parent_id;
        // Parents come before children, so result[parent] is already final here.
        result[i] = parent < 0 ? pose[i] : result[parent] * pose[i];
    }
    return result;
}

// Stage 2. Bone uniforms.
static GLint uniform_location(GLuint program, const char* array, int index) {
    const std::string name = std::string(array) + "[" + std::to_string(index) + "]";
    return glGetUniformLocation(program, name.c_str());
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations locations;
    for (int i = 0; i < max_bones; ++i) {
        locations.rotation[i] = uniform_location(program, "bone_rotation", i);
        locations.translation[i] = uniform_location(program, "bone_translation", i);
        locations.scale[i] = uniform_location(program, "bone_scale", i);
    }
    return locations;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    for (std::size_t i = 0; i < bone_poses.size() && i < max_bones; ++i) {
        const bone_pose& p = bone_poses[i];
        glUniform4f(locations.rotation[i], p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
        glUniform3f(locations.translation[i], p.translation.x, p.translation.y, p.translation.z);
        glUniform1f(locations.scale[i], p.scale);
    }
}

// Stage 4. Interpolation between the poses.
pose_blend choose_poses(float time, int pose_count) {
    const float whole = std::floor(time);
    // fmod keeps large times exact enough; the second % brings negative times into [0, pose_count).
    int current = static_cast<int>(std::fmod(whole, static_cast<float>(pose_count)));
    current = (current % pose_count + pose_count) % pose_count;
    pose_blend blend;
    blend.current = current;
    blend.next = (current + 1) % pose_count;
    blend.t = time - whole;
    return blend;
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose result;
    // glm::slerp takes the shorter way: it flips b when the dot product is negative.
    result.rotation = glm::slerp(a.rotation, b.rotation, t);
    result.scale = glm::mix(a.scale, b.scale, t);
    result.translation = glm::mix(a.translation, b.translation, t);
    return result;
}

// Stage 5. Easing: smoothstep, 3t^2 - 2t^3.
float ease(float t) {
    return t * t * (3.f - 2.f * t);
}
