#version 330 core
// Practice 10, stage 6 (bonus): dual-quaternion skinning. The same inputs as skinning.vert; the
// program uses this shader instead when you press D in the window (or run it with --skinning dq).

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

// A rotation is a quaternion (w, x, y, z), as in skinning.vert.
uniform vec4 bone_rotation[64];
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_normal;
layout (location = 2) in ivec2 in_bone_id;    // the two bones that move this vertex
layout (location = 3) in vec2 in_bone_weight; // their weights, summing to 1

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
    // TODO Stage 6 (bonus). Dual-quaternion skinning.
    // 1. For each of the two bones, its unit dual quaternion: the real part is bone_rotation[i],
    //    the dual part is 0.5 * (0, bone_translation[i]) * bone_rotation[i] (a quaternion product).
    // 2. Blend the two with the weights in in_bone_weight; if the dot product of the two real
    //    parts is negative, negate the second bone's weight (q and -q are the same rotation).
    // 3. Divide both parts by the length of the blended real part.
    // 4. Move the position: rotate by the real part, then add the translation
    //    2 * dual * conjugate(real) (its x, y, z). Scale it first by the two bones' bone_scale,
    //    weighed with in_bone_weight.
    // 5. Move the normal by the rotation only.
    // N.B. the model matrix is still applied, after the skeletal transforms.
    vec3 skinned_position = in_position;
    vec3 skinned_normal = in_normal;

    position = (model * vec4(skinned_position, 1.0)).xyz;
    normal = normalize(mat3(model) * skinned_normal);
    gl_Position = projection * view * vec4(position, 1.0);
}
