// Practice 10 -- my own slerp, cosine easing.
#include "stages.hpp"

#include <cmath>
#include <string>

std::vector<bone_pose> compose_pose(const std::vector<bone>& bones, const pose& pose) {
    std::vector<bone_pose> world;
    world.reserve(bones.size());
    for (std::size_t i = 0; i < bones.size(); ++i) {
        const int p = bones[i].parent_id;
        if (p == -1) {
            world.push_back(pose[i]);
            continue;
        }
        // parent * local, written out by hand
        const bone_pose& par = world[p];
        const bone_pose& loc = pose[i];
        bone_pose w;
        w.rotation = par.rotation * loc.rotation;
        w.scale = par.scale * loc.scale;
        w.translation = par.translation + par.scale * (par.rotation * loc.translation);
        world.push_back(w);
    }
    return world;
}

bone_uniform_locations find_bone_uniforms(GLuint program) {
    bone_uniform_locations l{};
    auto find = [program](const char* name, int i) {
        std::string s = std::string(name) + "[" + std::to_string(i) + "]";
        return glGetUniformLocation(program, s.c_str());
    };
    for (int i = 0; i < max_bones; ++i) {
        l.rotation[i] = find("bone_rotation", i);
        l.translation[i] = find("bone_translation", i);
        l.scale[i] = find("bone_scale", i);
    }
    return l;
}

void upload_bone_uniforms(const bone_uniform_locations& locations, const std::vector<bone_pose>& bone_poses) {
    int i = 0;
    for (const bone_pose& bp : bone_poses) {
        if (i >= max_bones) break;
        const glm::quat& q = bp.rotation;
        glUniform4f(locations.rotation[i], q.w, q.x, q.y, q.z);
        glUniform3f(locations.translation[i], bp.translation[0], bp.translation[1], bp.translation[2]);
        glUniform1f(locations.scale[i], bp.scale);
        ++i;
    }
}

pose_blend choose_poses(float time, int pose_count) {
    pose_blend r;
    float wrapped = std::fmod(time, static_cast<float>(pose_count));
    r.current = static_cast<int>(std::floor(wrapped));
    if (r.current >= pose_count) r.current = pose_count - 1; // paranoia against rounding
    r.next = (r.current + 1) % pose_count;
    r.t = wrapped - std::floor(wrapped);
    return r;
}

static glm::quat my_slerp(glm::quat a, glm::quat b, float t) {
    float d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (d < 0.f) { // take the short way round
        b = -b;
        d = -d;
    }
    if (d > 0.9995f) {
        glm::quat r(a.w + t * (b.w - a.w), a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z));
        return glm::normalize(r);
    }
    float theta = std::acos(d);
    float s = std::sin(theta);
    float wa = std::sin((1.f - t) * theta) / s;
    float wb = std::sin(t * theta) / s;
    return glm::quat(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

bone_pose interpolate(const bone_pose& a, const bone_pose& b, float t) {
    bone_pose r;
    r.rotation = my_slerp(a.rotation, b.rotation, t);
    r.scale = (1.f - t) * a.scale + t * b.scale;
    r.translation = (1.f - t) * a.translation + t * b.translation;
    return r;
}

float ease(float t) {
    // ease-in-out "back": a little anticipation and overshoot looks more lively
    const float c1 = 1.70158f;
    const float c2 = c1 * 1.525f;
    return t < 0.5f ? (std::pow(2.f * t, 2.f) * ((c2 + 1.f) * 2.f * t - c2)) / 2.f
                    : (std::pow(2.f * t - 2.f, 2.f) * ((c2 + 1.f) * (t * 2.f - 2.f) + c2) + 2.f) / 2.f;
}
