#version 330 core
// Stage 6 written with mat2x4 dual quaternions: column 0 the real part, column 1 the dual part.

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

vec4 qmul(vec4 a, vec4 b)
{
    return vec4(a.x * b.x - dot(a.yzw, b.yzw), a.x * b.yzw + b.x * a.yzw + cross(a.yzw, b.yzw));
}

vec4 qconj(vec4 q)
{
    return vec4(q.x, -q.yzw);
}

mat2x4 bone_dq(int i)
{
    vec4 r = bone_rotation[i];
    return mat2x4(r, 0.5 * qmul(vec4(0.0, bone_translation[i]), r));
}

vec3 dq_transform(mat2x4 dq, vec3 p)
{
    vec4 r = dq[0];
    vec3 rotated = qmul(qmul(r, vec4(0.0, p)), qconj(r)).yzw;
    return rotated + 2.0 * qmul(dq[1], qconj(r)).yzw;
}

void main()
{
    mat2x4 a = bone_dq(in_bone_id.x);
    mat2x4 b = bone_dq(in_bone_id.y);
    if (dot(a[0], b[0]) < 0.0)
        b = -b;
    mat2x4 blend = in_bone_weight.x * a + in_bone_weight.y * b;
    blend /= length(blend[0]);

    float s = dot(in_bone_weight, vec2(bone_scale[in_bone_id.x], bone_scale[in_bone_id.y]));
    vec3 p = dq_transform(blend, s * in_position);
    vec3 n = qmul(qmul(blend[0], vec4(0.0, in_normal)), qconj(blend[0])).yzw;

    position = vec3(model * vec4(p, 1.0));
    normal = normalize(mat3(model) * n);
    gl_Position = projection * view * vec4(position, 1.0);
}
