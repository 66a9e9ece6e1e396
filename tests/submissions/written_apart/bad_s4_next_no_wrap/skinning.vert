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

void main()
{
    vec3 skinned_position = vec3(0.0);
    vec3 skinned_normal = vec3(0.0);
    for (int k = 0; k < 2; k++) {
        int b = in_bone_id[k];
        // rotation as a matrix: rotate each basis vector
        mat3 R = mat3(rotate(bone_rotation[b], vec3(1, 0, 0)),
                      rotate(bone_rotation[b], vec3(0, 1, 0)),
                      rotate(bone_rotation[b], vec3(0, 0, 1)));
        mat3 SR = bone_scale[b] * R;
        skinned_position += in_bone_weight[k] * (SR * in_position + bone_translation[b]);
        skinned_normal += in_bone_weight[k] * (SR * in_normal);
    }

    vec4 world = model * vec4(skinned_position, 1.0);
    position = world.xyz / world.w;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
