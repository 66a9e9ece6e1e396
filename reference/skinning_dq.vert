#version 330 core
// The reference solution of stage 6 (bonus): dual-quaternion skinning with two bones per vertex.

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

uniform vec4 bone_rotation[64]; // (w, x, y, z)
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in ivec2 in_bone_id;
layout (location = 3) in vec2 in_bone_weight;

out vec3 position;
out vec3 normal;

vec3 rotate(vec4 q, vec3 v)
{
    vec3 u = q.yzw;
    float w = q.x;
    return v + 2.0 * cross(u, cross(u, v) + w * v);
}

// The product of two quaternions (w, x, y, z).
vec4 multiply(vec4 a, vec4 b)
{
    return vec4(a.x * b.x - dot(a.yzw, b.yzw), a.x * b.yzw + b.x * a.yzw + cross(a.yzw, b.yzw));
}

// A bone's unit dual quaternion: the real part is its rotation, the dual part half its translation
// (as a quaternion with w = 0) times the rotation.
void bone_dual_quaternion(int i, out vec4 real, out vec4 dual)
{
    real = bone_rotation[i];
    dual = 0.5 * multiply(vec4(0.0, bone_translation[i]), real);
}

void main()
{
    vec4 real0, dual0, real1, dual1;
    bone_dual_quaternion(in_bone_id.x, real0, dual0);
    bone_dual_quaternion(in_bone_id.y, real1, dual1);

    // q and -q are the same rotation: blend along the shorter way.
    float weight1 = in_bone_weight.y;
    if (dot(real0, real1) < 0.0)
        weight1 = -weight1;
    vec4 real = in_bone_weight.x * real0 + weight1 * real1;
    vec4 dual = in_bone_weight.x * dual0 + weight1 * dual1;
    float length_of_real = length(real);
    real /= length_of_real;
    dual /= length_of_real;

    // The translation of a unit dual quaternion: 2 * dual * conjugate(real).
    vec3 translation = 2.0 * (real.x * dual.yzw - dual.x * real.yzw + cross(real.yzw, dual.yzw));
    // The uniform scale is not part of a dual quaternion: each bone's, weighed, applied first.
    float scale = in_bone_weight.x * bone_scale[in_bone_id.x] + in_bone_weight.y * bone_scale[in_bone_id.y];

    vec3 skinned_position = rotate(real, scale * in_position) + translation;
    vec3 skinned_normal = rotate(real, in_normal);

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
