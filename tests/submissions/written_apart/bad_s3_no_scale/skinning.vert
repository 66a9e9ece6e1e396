#version 330 core

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

uniform vec4 bone_rotation[64];
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in ivec2 in_bone_id;
layout (location = 3) in vec2 in_bone_weight;

out vec3 position; // world space
out vec3 normal;   // world space

// Rotates v by the unit quaternion q = (w, x, y, z).
vec3 rotate(vec4 q, vec3 v)
{
    vec3 u = q.yzw;
    float w = q.x;
    return v + 2.0 * cross(u, cross(u, v) + w * v);
}

vec3 bone_point(int b, vec3 p)
{
    return rotate(bone_rotation[b], p) + bone_translation[b];
}

vec3 bone_dir(int b, vec3 d)
{
    return bone_scale[b] * rotate(bone_rotation[b], d);
}

void main()
{
    vec3 skinned_position = vec3(0.0);
    vec3 skinned_normal = vec3(0.0);
    for (int k = 0; k < 2; ++k) {
        int b = in_bone_id[k];
        float w = in_bone_weight[k];
        skinned_position += w * bone_point(b, in_position);
        skinned_normal += w * bone_dir(b, in_normal);
    }

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
