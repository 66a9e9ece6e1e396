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

// Hamilton product, quaternions stored (w, x, y, z)
vec4 qmul(vec4 a, vec4 b)
{
    return vec4(a.x * b.x - dot(a.yzw, b.yzw),
                a.x * b.yzw + b.x * a.yzw + cross(a.yzw, b.yzw));
}

vec3 qrot(vec4 q, vec3 v)
{
    vec4 conj = vec4(q.x, -q.yzw);
    return qmul(qmul(q, vec4(0.0, v)), conj).yzw;
}

void main()
{
    ivec2 id = in_bone_id;
    vec2 w = in_bone_weight;

    vec3 pa = bone_scale[id.x] * qrot(bone_rotation[id.x], in_position) + bone_translation[id.x];
    vec3 pb = bone_scale[id.y] * qrot(bone_rotation[id.y], in_position) + bone_translation[id.y];
    vec3 na = bone_scale[id.x] * qrot(bone_rotation[id.x], in_normal);
    vec3 nb = bone_scale[id.y] * qrot(bone_rotation[id.y], in_normal);

    vec3 skinned_position = w.x * pa + w.y * pb;
    vec3 skinned_normal = w.x * na + w.y * nb;

    position = vec3(model * vec4(skinned_position, 1.0));
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
