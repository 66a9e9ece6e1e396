#version 330 core
// The grader's own program for stage 2: it declares the three standard arrays and uses every
// element (the index comes from a vertex attribute), so all 64 x 3 uniforms are active.

uniform vec4 bone_rotation[64];
uniform vec3 bone_translation[64];
uniform float bone_scale[64];

layout (location = 2) in ivec2 in_bone_id;

out vec3 position;
out vec3 normal;

void main()
{
    int i = in_bone_id.x;
    position = bone_rotation[i].xyz + bone_translation[i];
    normal = vec3(bone_scale[i], bone_rotation[i].w, 0.0);
    gl_Position = vec4(position, 1.0);
}
